apiVersion: v1
kind: ConfigMap
metadata:
  name: star-eval
  labels:
    app.kubernetes.io/part-of: star
data:
  # Every cell and the aggregation take the same sweep; --cell comes from the pod's index.
  STAR_EVAL_ARGS: >-
    --policies none,gr,ha,star --fleets 10,100 --seeds 10
    --begin 28800 --end 30600 --evaluation sweep-1 --out /tmp/eval
  STAR_EVAL_CELLS: "8"
---
apiVersion: batch/v1
kind: Job
metadata:
  name: star-eval-cells
  labels:
    app.kubernetes.io/name: star-eval
    app.kubernetes.io/part-of: star
spec:
  completionMode: Indexed
  completions: 8
  parallelism: 8
  backoffLimitPerIndex: 2
  maxFailedIndexes: 0
  template:
    metadata:
      labels:
        app.kubernetes.io/name: star-eval
        app.kubernetes.io/part-of: star
    spec:
      restartPolicy: Never
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      containers:
        - name: cell
          image: star
          # JOB_COMPLETION_INDEX (set by Kubernetes) is `star eval --cell`.
          command: ["sh", "-c", "exec star eval $STAR_EVAL_ARGS --of $STAR_EVAL_CELLS --checkpoints /srv/star/models-by-kind"]
          envFrom:
            - configMapRef:
                name: star-config
            - configMapRef:
                name: star-eval
          env:
            - name: POSTGRES_PASSWORD
              valueFrom:
                secretKeyRef:
                  name: star-postgres
                  key: POSTGRES_PASSWORD
            - name: STAR_DATABASE_URL
              value: postgres://star:$(POSTGRES_PASSWORD)@postgres:5432/star
          resources:
            # One SUMO process and the in-process services: about one core each.
            requests:
              cpu: "1"
              memory: 1Gi
            limits:
              cpu: "2"
              memory: 4Gi
