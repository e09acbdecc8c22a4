# The full simulation in containers: `docker compose up`.
# Postgres and Redis are the production storage and event bus the services will use;
# traces go to the OpenTelemetry collector.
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
    command: ["redis-server", "--save", "", "--appendonly", "no"]
  otel-collector:
    image: otel/opentelemetry-collector:latest
    command: ["--config=/etc/otel-collector.yaml"]
    volumes:
      - ./deploy/otel-collector.yaml:/etc/otel-collector.yaml:ro
  sim:
    build:
      context: .
      dockerfile: deploy/Dockerfile
    command: ["sim", "--out", "/srv/star/out"]
    environment:
      OTEL_EXPORTER_OTLP_ENDPOINT: http://otel-collector:4317
      DATABASE_URL: postgres://postgres@postgres:5432/postgres
      REDIS_URL: redis://redis:6379
    volumes:
      - ./out:/srv/star/out
    depends_on:
      postgres:
        condition: service_healthy
      redis:
        condition: service_started
      otel-collector:
        condition: service_started
