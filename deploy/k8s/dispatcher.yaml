# The dispatcher: CPU-bound solves, so one replica per core it is given and an autoscaler
# on CPU. The Service is headless: clients resolve every pod's address and balance calls
# across them (one HTTP/2 connection to a ClusterIP would pin every call to one pod).
apiVersion: v1
kind: Service
metadata:
  name: dispatcher
  labels:
    app.kubernetes.io/name: dispatcher
    app.kubernetes.io/part-of: star
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: dispatcher
  ports:
    - name: grpc
      port: 50051
    - name: metrics
      port: 9464
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: dispatcher
  labels:
    app.kubernetes.io/name: dispatcher
    app.kubernetes.io/part-of: star
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: dispatcher
  template:
    metadata:
      labels:
        app.kubernetes.io/name: dispatcher
        app.kubernetes.io/part-of: star
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
      terminationGracePeriodSeconds: 20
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
        - name: dispatcher
          image: star
          args: ["dispatcher", "--listen", "0.0.0.0:50051", "--scenario-from", "/tmp/scenario", "--shutdown-grace-ms", "10000"]
          envFrom:
            - configMapRef:
                name: star-config
            - secretRef:
                name: star-auth
          ports:
            - name: grpc
              containerPort: 50051
            - name: metrics
              containerPort: 9464
          # gRPC health (grpc.health.v1): answered outside the concurrency limit, so a busy
          # dispatcher is not restarted for being busy.
          readinessProbe:
            grpc:
              port: 50051
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50051
            initialDelaySeconds: 10
            periodSeconds: 20
            failureThreshold: 3
          resources:
            requests:
              cpu: "1"
              memory: 256Mi
            limits:
              cpu: "2"
              memory: 1Gi
          volumeMounts:
            - name: scenario
              mountPath: /tmp/scenario
      volumes:
        - name: scenario
          emptyDir: {}
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: dispatcher
  labels:
    app.kubernetes.io/part-of: star
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: dispatcher
  minReplicas: 2
  maxReplicas: 16
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
