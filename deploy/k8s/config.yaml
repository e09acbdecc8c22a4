# What every STAR process reads from its environment (each key is a `star` option's env
# variable). Secrets are not here: `star-auth` (STAR_AUTH_TOKEN, the bearer token every
# service requires beyond loopback) and `star-postgres` (POSTGRES_PASSWORD) are created by
# the operator (README "Kubernetes"). To export traces, add
# OTEL_EXPORTER_OTLP_ENDPOINT: http://COLLECTOR:4317.
apiVersion: v1
kind: ConfigMap
metadata:
  name: star-config
  labels:
    app.kubernetes.io/part-of: star
data:
  STAR_LOG_FORMAT: json
  STAR_REQUEST_TIMEOUT_MS: "5000"
  STAR_METRICS_LISTEN: 0.0.0.0:9464
  STAR_REDIS_URL: redis://redis:6379
