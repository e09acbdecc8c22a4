# Checkpoints the trainer publishes and the policy and forecast services hot-reload: one
# volume mounted by all three (ReadWriteMany: NFS, CephFS, EFS, Azure Files, …).
apiVersion: v1
kind: PersistentVolumeClaim
metadata:
  name: star-checkpoints
  labels:
    app.kubernetes.io/part-of: star
spec:
  accessModes: ["ReadWriteMany"]
  resources:
    requests:
      storage: 2Gi
