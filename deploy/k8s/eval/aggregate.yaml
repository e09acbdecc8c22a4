# Applied by hand once every cell has finished (kubectl apply -f): builds the sweep's
# tables from Postgres (naming the runs that have no result yet, if any); the tables are in
# its log.
apiVersion: batch/v1
kind: Job
metadata:
  name: star-eval-aggregate
  namespace: star
  labels:
    app.kubernetes.io/name: star-eval
    app.kubernetes.io/part-of: star
spec:
  backoffLimit: 0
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
        - name: aggregate
          image: star:0.1.0
          command: ["sh", "-c", "exec star eval $STAR_EVAL_ARGS --aggregate"]
          envFrom:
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
            requests:
              cpu: 250m
              memory: 256Mi
            limits:
              memory: 1Gi
