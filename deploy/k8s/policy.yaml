# The rebalancing policy: serves the heuristics and the learned STAR checkpoint, which it
# hot-reloads when the trainer publishes a new version on the shared volume. The first
# start seeds the volume with the checkpoint shipped in the image (models/, trained on the
# built-in grid); the trainer continues from it.
apiVersion: v1
kind: Service
metadata:
  name: policy
  labels:
    app.kubernetes.io/name: policy
    app.kubernetes.io/part-of: star
spec:
  clusterIP: None
  selector:
    app.kubernetes.io/name: policy
  ports:
    - name: grpc
      port: 50053
    - name: metrics
      port: 9464
---
apiVersion: apps/v1
kind: Deployment
metadata:
  name: policy
  labels:
    app.kubernetes.io/name: policy
    app.kubernetes.io/part-of: star
spec:
  replicas: 2
  selector:
    matchLabels:
      app.kubernetes.io/name: policy
  template:
    metadata:
      labels:
        app.kubernetes.io/name: policy
        app.kubernetes.io/part-of: star
      annotations:
        prometheus.io/scrape: "true"
        prometheus.io/port: "9464"
        prometheus.io/path: /metrics
    spec:
      securityContext:
        runAsNonRoot: true
        runAsUser: 10001
        fsGroup: 10001
      initContainers:
        - name: seed-checkpoint
          image: star
          command:
            - sh
            - -c
            - |
              if [ ! -e /checkpoints/star.json ]; then
                cp /srv/star/models/star-grid-8x24.safetensors /checkpoints/star.safetensors
                cp /srv/star/models/star-grid-8x24.json /checkpoints/star.json
              fi
          volumeMounts:
            - name: checkpoints
              mountPath: /checkpoints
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
        - name: policy
          image: star
          args: ["policy", "--listen", "0.0.0.0:50053", "--scenario-from", "/tmp/scenario", "--checkpoint", "/checkpoints/star", "--forecast-addr", "dns:///forecast:50052"]
          envFrom:
            - configMapRef:
                name: star-config
            - secretRef:
                name: star-auth
          ports:
            - name: grpc
              containerPort: 50053
            - name: metrics
              containerPort: 9464
          readinessProbe:
            grpc:
              port: 50053
            periodSeconds: 5
          livenessProbe:
            grpc:
              port: 50053
            initialDelaySeconds: 10
            periodSeconds: 20
          resources:
            requests:
              cpu: 500m
              memory: 512Mi
            limits:
              cpu: "2"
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
---
apiVersion: autoscaling/v2
kind: HorizontalPodAutoscaler
metadata:
  name: policy
  labels:
    app.kubernetes.io/part-of: star
spec:
  scaleTargetRef:
    apiVersion: apps/v1
    kind: Deployment
    name: policy
  minReplicas: 2
  maxReplicas: 8
  metrics:
    - type: Resource
      resource:
        name: cpu
        target:
          type: Utilization
          averageUtilization: 70
