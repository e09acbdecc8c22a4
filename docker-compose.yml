# The full simulation in containers: `docker compose up`.
# The dispatcher and policy run as their own services (each builds the same default grid);
# the sim (bridge) drives SUMO and calls them over gRPC, logs transitions to Postgres and
# publishes events to Redis Streams; traces go to the OpenTelemetry collector.
# The services listen on compose's private network (no port is published to the host), so
# they run without a bearer token by default; set STAR_AUTH_TOKEN (same value for every
# service and the sim) and STAR_ALLOW_UNAUTHENTICATED=false to require one.
x-star-auth: &star-auth
  STAR_AUTH_TOKEN: ${STAR_AUTH_TOKEN:-}
  STAR_ALLOW_UNAUTHENTICATED: ${STAR_ALLOW_UNAUTHENTICATED:-true}
services:
  postgres:
    image: postgres:15
    environment:
      POSTGRES_HOST_AUTH_METHOD: trust
    healthcheck:
      test: ["CMD", "pg_isready", "-U", "postgres"]
      interval: 2s
      retries: 30
  redis:
    image: redis:7
    # AOF persistence, fsync on every write: the run's event streams survive a Redis crash whole.
    command: ["redis-server", "--save", "", "--appendonly", "yes", "--appendfsync", "always"]
  otel-collector:
    image: otel/opentelemetry-collector:latest
    command: ["--config=/etc/otel-collector.yaml"]
    volumes:
      - ./deploy/otel-collector.yaml:/etc/otel-collector.yaml:ro
  dispatcher:
    build:
      context: .
      dockerfile: deploy/Dockerfile
    command: ["dispatcher", "--listen", "0.0.0.0:50051", "--scenario-dir", "/tmp/scenario"]
    environment:
      <<: *star-auth
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
  policy:
    build:
      context: .
      dockerfile: deploy/Dockerfile
    command: ["policy", "--listen", "0.0.0.0:50053", "--scenario-dir", "/tmp/scenario"]
    environment:
      <<: *star-auth
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
  sim:
    build:
      context: .
      dockerfile: deploy/Dockerfile
    command:
      ["sim", "--out", "/srv/star/out", "--dispatcher-addr", "http://dispatcher:50051", "--policy-addr", "http://policy:50053"]
    environment:
      <<: *star-auth
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      STAR_DATABASE_URL: postgres://postgres@postgres:5432/postgres
      STAR_REDIS_URL: redis://redis:6379
    volumes:
      - ./out:/srv/star/out
    depends_on:
      dispatcher:
        condition: service_started
      policy:
        condition: service_started
      postgres:
        condition: service_healthy
      redis:
        condition: service_started
      otel-collector:
        condition: service_started
