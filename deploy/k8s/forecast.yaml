# The STGCN forecaster: follows every run's region volumes on Redis and answers Predict;
# hot-reloads the checkpoint the trainer publishes on the shared volume (until one exists
# it answers with the last observed volumes, and says so in its model version).
apiVersion: v1
kind: Service
metadata:
  name: forecast
  labels:
    app.kubernetes.io/name: forecast
    app.kubernetes.io/part-of: star
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: forecast
  ports:
    - name: grpc
      port: 50052
    - name: metrics
      port: 9464
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: forecast
  labels:
    app.kubernetes.io/name: forecast
    app.kubernetes.io/part-of: star
spec:
  replicas: 1
  selector:
    matchLabels:
      app.kubernetes.io/name: forecast
  template:
    metadata:
      labels:
        app.kubernetes.io/name: forecast
        app.kubernetes.io/part-of: star
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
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
        - name: forecast
          image: star
          args: ["forecast", "--listen", "0.0.0.0:50052", "--scenario-from", "/tmp/scenario", "--checkpoint", "/checkpoints/stgcn", "--checkpoint-optional"]
          envFrom:
            - configMapRef:
                name: star-config
            - secretRef:
                name: star-auth
          ports:
            - name: grpc
              containerPort: 50052
            - name: metrics
              containerPort: 9464
          readinessProbe:
            grpc:
              port: 50052
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50052
            initialDelaySeconds: 10
            periodSeconds: 20
          resources:
            requests:
              cpu: 500m
              memory: 512Mi
            limits:
              cpu: "1"
              memory: 2Gi
          volumeMounts:
            - name: checkpoints
              mountPath: /checkpoints
              readOnly: true
            - name: scenario
              mountPath: /tmp/scenario
      volumes:
        - name: checkpoints
          persistentVolumeClaim:
            claimName: star-checkpoints
        - name: scenario
          emptyDir: {}
