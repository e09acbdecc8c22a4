# What every STAR process reads from its environment (each key is a `star` option's env
# variable). Secrets are not here: `star-auth` (STAR_AUTH_TOKEN, the bearer token every
# service requires beyond loopback) and `star-postgres` (POSTGRES_PASSWORD) are created by
# the operator (README "Kubernetes"). To export traces, add
# OTEL_EXPORTER_OTLP_ENDPOINT: http://COLLECTOR:4317.
# STAR_SCENARIO_ARGS is what the runs are started with (`star sim` scenario flags: empty for
# the built-in grid, e.g. "--grid 6x12", "--net /data/my.net.xml --requests /data/r.xml
# --begin 28800 --end 39600"); each service's init container materializes it (`star scenario
# materialize`). Files it names (and the named scenarios' STAR_DATA_DIR) must be mounted.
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
  STAR_SCENARIO_ARGS: ""
