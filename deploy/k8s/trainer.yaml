# The trainer: learns from the transitions every run logs in Postgres and publishes a new
# STAR checkpoint on the shared volume after each round (`--follow`), which the policy
# pods reload. One replica: checkpoints are written by rename, one writer.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: trainer
  labels:
    app.kubernetes.io/name: trainer
    app.kubernetes.io/part-of: star
spec:
  replicas: 1
  strategy:
    type: Recreate
  selector:
    matchLabels:
      app.kubernetes.io/name: trainer
  template:
    metadata:
      labels:
        app.kubernetes.io/name: trainer
        app.kubernetes.io/part-of: star
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      initContainers:
        # The scenario the runs have (STAR_SCENARIO_ARGS: `star sim`'s scenario flags),
        # written into the pod; the service serves exactly its network and regions.
        - name: scenario
          image: star
          command: ["/bin/sh", "-c", "exec star scenario materialize --out /tmp/scenario $STAR_SCENARIO_ARGS"]
          envFrom:
            - configMapRef:
                name: star-config
          volumeMounts:
            - name: scenario
              mountPath: /tmp/scenario
      containers:
        - name: trainer
          image: star
          args: ["trainer", "policy", "--follow", "--scenario-from", "/tmp/scenario", "--checkpoint", "/checkpoints/star", "--resume", "/checkpoints/star"]
          envFrom:
            - configMapRef:
                name: star-config
          env:
            - name: POSTGRES_PASSWORD
              valueFrom:
                secretKeyRef:
                  name: star-postgres
                  key: POSTGRES_PASSWORD
            - name: STAR_DATABASE_URL
              value: postgres://star:$(POSTGRES_PASSWORD)@postgres:5432/star
          resources:
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 4Gi
          volumeMounts:
            - name: checkpoints
              mountPath: /checkpoints
            - name: scenario
              mountPath: /tmp/scenario
      volumes:
        - name: checkpoints
          persistentVolumeClaim:
            claimName: star-checkpoints
        - name: scenario
          emptyDir: {}
