# The full simulation in containers. Build the images first (no registry needed: Debian
# packages and this checkout only), then start it:
#
#   scripts/docker-images.sh      # debian base if missing, star (release, torch), postgres, redis
#   docker compose up             # or docker-compose up
#
# It starts Postgres and Redis; the dispatcher, the forecaster (the shipped STGCN), the policy (the
# shipped STAR checkpoint, hot-reloaded from the trainer's volume); the trainer (learning
# from the sim's transitions in Postgres, publishing checkpoints); the trace store (OTLP in,
# span trees at http://127.0.0.1:16686); and the sim, which drives SUMO and calls the
# dispatcher and the policy over gRPC (the policy asks the forecaster for ĥ_t, which follows
# the run's volumes on Redis), STAR_RUNS times (seeds STAR_FIRST_SEED..), writing each run
# under ./out/compose/sim-SEED/, then exits while the services stay up. Once the trainer
# has learned from a finished run (`docker compose logs trainer`), the next run meets its
# checkpoint, hot-reloaded by the policy:
#
#   STAR_FIRST_SEED=2 docker compose run --rm sim
#
# `docker compose down -v` removes every container and volume.
#
# What runs is set by environment variables (or an .env file beside this one):
#   STAR_FLEET (10), STAR_POLICY (star), STAR_BEGIN_S / STAR_END_S (08:00–08:30),
#   STAR_RUNS (1), STAR_FIRST_SEED (1), STAR_TRAINER_GRADIENT_STEPS (500),
#   STAR_TRACES_PORT (16686), and the scenario:
#   STAR_SCENARIO_ARGS  `star sim` scenario flags (default: the built-in 8×24 grid), e.g.
#                       "--grid 6x12 --requests-per-hour 120", or "--scenario
#                       lower-manhattan-weekday --split test" (with STAR_DATA_DIR). The
#                       one-shot `scenario` service materializes them (`star scenario
#                       materialize`) into a volume that the dispatcher, forecaster, policy
#                       and trainer serve from, so every service has the sim's network and
#                       regions.
#   STAR_DATA_DIR       host folder holding lower-manhattan/ (e.g. ../shared/data), mounted
#                       read-only for the named scenarios (default: deploy/data, empty).
#   STAR_POLICY_MODEL   the shipped STAR checkpoint the policy starts from (models/; default
#                       star-grid-8x24; star-lower-manhattan-weekday for that scenario). A
#                       checkpoint of another network or regions is refused at start.
#   STAR_FORECAST_MODEL the shipped STGCN the forecaster serves (default stgcn-grid-8x24;
#                       "none": no checkpoint, the forecaster answers with the last volumes).
# The services listen on compose's private network (no gRPC port is published to the
# host), so they run without a bearer token by default; set STAR_AUTH_TOKEN (one value for
# every service and the sim) and STAR_ALLOW_UNAUTHENTICATED=false to require one.
x-star-env: &star-env
  STAR_AUTH_TOKEN: ${STAR_AUTH_TOKEN:-}
  STAR_ALLOW_UNAUTHENTICATED: ${STAR_ALLOW_UNAUTHENTICATED:-true}
  OTEL_EXPORTER_OTLP_ENDPOINT: http://traces:4317
  STAR_CACHE_DIR: /srv/star/cache
  STAR_DATA_DIR: /srv/star/data
  # Plain logs (`docker compose logs`), no terminal colours.
  NO_COLOR: "1"
x-star-image: &star-image
  image: star:latest
  build:
    context: .
    dockerfile: deploy/Dockerfile
    network: host
# Every service that needs the scenario serves the one the `scenario` service wrote.
x-scenario-volumes: &scenario-volumes
  - scenario:/srv/star/scenario
  - models:/srv/star/shared-models
x-grpc-health: &grpc-health
  interval: 2s
  timeout: 3s
  retries: 90
services:
  postgres:
    image: star-postgres:15
    build:
      context: .
      dockerfile: deploy/postgres.Dockerfile
      network: host
    volumes:
      - postgres-data:/var/lib/star-postgres
    healthcheck:
      test: ["CMD", "pg_isready", "-h", "127.0.0.1", "-U", "postgres"]
      interval: 2s
      retries: 30
  redis:
    image: star-redis:7
    build:
      context: .
      dockerfile: deploy/redis.Dockerfile
      network: host
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 2s
      retries: 30
  traces:
    <<: *star-image
    command:
      ["traces", "--otlp-listen", "0.0.0.0:4317", "--http-listen", "0.0.0.0:16686",
       "--spans-out", "/srv/star/out/traces/spans.jsonl"]
    environment:
      <<: *star-env
    ports:
      - "127.0.0.1:${STAR_TRACES_PORT:-16686}:16686"
    volumes:
      - ./out/compose:/srv/star/out
    healthcheck:
      <<: *grpc-health
      test: ["CMD", "star", "health", "--target", "http://127.0.0.1:4317"]
  # One-shot: the network, regions and the pickups they come from, as the sim's flags give
  # them (the same STAR_SCENARIO_ARGS and window), into the `scenario` volume.
  scenario:
    <<: *star-image
    entrypoint: ["/bin/sh", "-c"]
    command:
      - >-
        exec star scenario materialize --out /srv/star/scenario
        --begin ${STAR_BEGIN_S:-28800} --end ${STAR_END_S:-30600} ${STAR_SCENARIO_ARGS:-}
    environment:
      <<: *star-env
    volumes:
      - scenario:/srv/star/scenario
      - ${STAR_DATA_DIR:-./deploy/data}:/srv/star/data:ro
      - scenario-cache:/srv/star/cache
  dispatcher:
    <<: *star-image
    command: ["dispatcher", "--listen", "0.0.0.0:50051", "--scenario-from", "/srv/star/scenario"]
    environment:
      <<: *star-env
    volumes:
      - scenario:/srv/star/scenario
    healthcheck:
      <<: *grpc-health
      test: ["CMD", "star", "health", "--target", "http://127.0.0.1:50051"]
    depends_on:
      scenario:
        condition: service_completed_successfully
      traces:
        condition: service_healthy
  forecast:
    <<: *star-image
    # A shipped STGCN (STAR_FORECAST_MODEL, reloaded when the file changes); it follows
    # every run's region volumes on Redis.
    entrypoint: ["/bin/sh", "-c"]
    command:
      - >-
        if [ "$$STAR_FORECAST_MODEL" = none ]; then set --; else set -- --checkpoint "/srv/star/models/$$STAR_FORECAST_MODEL"; fi;
        exec star forecast --listen 0.0.0.0:50052 --scenario-from /srv/star/scenario
        --redis-url redis://redis:6379 "$$@"
    environment:
      <<: *star-env
      STAR_FORECAST_MODEL: ${STAR_FORECAST_MODEL:-stgcn-grid-8x24}
    volumes: *scenario-volumes
    healthcheck:
      <<: *grpc-health
      test: ["CMD", "star", "health", "--target", "http://127.0.0.1:50052"]
    depends_on:
      redis:
        condition: service_healthy
      traces:
        condition: service_healthy
      scenario:
        condition: service_completed_successfully
  trainer:
    <<: *star-image
    # Seeds the shared volume with the shipped checkpoint (once), then learns from every
    # finished run in Postgres and publishes a new version after each round.
    entrypoint: ["/bin/sh", "-c"]
    command:
      - >-
        [ -f /srv/star/shared-models/star.json ] ||
        { cp "/srv/star/models/$$STAR_POLICY_MODEL.safetensors" /srv/star/shared-models/star.safetensors &&
          cp "/srv/star/models/$$STAR_POLICY_MODEL.json" /srv/star/shared-models/star.json; } &&
        exec star trainer policy --follow --poll-ms 2000
        --database-url postgres://postgres@postgres:5432/postgres --scenario-from /srv/star/scenario
        --resume /srv/star/shared-models/star --checkpoint /srv/star/shared-models/star
        --gradient-steps ${STAR_TRAINER_GRADIENT_STEPS:-500}
    environment:
      <<: *star-env
      STAR_POLICY_MODEL: ${STAR_POLICY_MODEL:-star-grid-8x24}
    volumes: *scenario-volumes
    healthcheck:
      test: ["CMD", "test", "-f", "/srv/star/shared-models/star.json"]
      interval: 1s
      retries: 60
    depends_on:
      postgres:
        condition: service_healthy
      scenario:
        condition: service_completed_successfully
  policy:
    <<: *star-image
    command:
      ["policy", "--listen", "0.0.0.0:50053", "--scenario-from", "/srv/star/scenario",
       "--checkpoint", "/srv/star/shared-models/star", "--forecast-addr", "http://forecast:50052"]
    environment:
      <<: *star-env
    volumes: *scenario-volumes
    healthcheck:
      <<: *grpc-health
      test: ["CMD", "star", "health", "--target", "http://127.0.0.1:50053"]
    depends_on:
      trainer:
        condition: service_healthy
      forecast:
        condition: service_healthy
  sim:
    <<: *star-image
    entrypoint: ["/bin/sh", "-c"]
    command:
      - >-
        for seed in $$(seq ${STAR_FIRST_SEED:-1} $$((${STAR_FIRST_SEED:-1} + ${STAR_RUNS:-1} - 1))); do
        star sim --out /srv/star/out/sim-$$seed --seed $$seed
        --fleet ${STAR_FLEET:-10} --policy ${STAR_POLICY:-star}
        --begin ${STAR_BEGIN_S:-28800} --end ${STAR_END_S:-30600} ${STAR_SCENARIO_ARGS:-}
        --dispatcher-addr http://dispatcher:50051 --policy-addr http://policy:50053 || exit 1;
        done
    environment:
      <<: *star-env
      STAR_DATABASE_URL: postgres://postgres@postgres:5432/postgres
      STAR_REDIS_URL: redis://redis:6379
      # `--policy star` takes its regions from the checkpoint the policy service started from.
      STAR_POLICY_CHECKPOINT: /srv/star/models/${STAR_POLICY_MODEL:-star-grid-8x24}
      # The bridge says when the policy's model version changes (a reloaded checkpoint).
      RUST_LOG: warn,star_sumo_bridge=info
    volumes:
      - ./out/compose:/srv/star/out
      - ${STAR_DATA_DIR:-./deploy/data}:/srv/star/data:ro
      - scenario-cache:/srv/star/cache
    depends_on:
      dispatcher:
        condition: service_healthy
      policy:
        condition: service_healthy
      postgres:
        condition: service_healthy
      redis:
        condition: service_healthy
  # A `star eval` sweep as several containers sharing the Postgres container, as the
  # Kubernetes Indexed Job runs it (profile "eval"): one cell per container, then the tables
  # from the database.
  #   docker compose --profile eval run --rm -e JOB_COMPLETION_INDEX=0 eval-cell   # … to STAR_EVAL_CELLS − 1
  #   docker compose --profile eval run --rm eval-aggregate    # out/compose/eval/table3.md, paired.md, …
  eval-cell:
    <<: *star-image
    profiles: ["eval"]
    entrypoint: ["/bin/sh", "-c"]
    command: ["exec star eval $$STAR_EVAL_ARGS --of $$STAR_EVAL_CELLS --checkpoints /srv/star/models-by-kind"]
    environment: &eval-env
      <<: *star-env
      STAR_EVAL_ARGS: ${STAR_EVAL_ARGS:---policies none,gr,star --fleets 5 --seeds 2 --begin 28800 --end 29700 --out /srv/star/out/eval}
      STAR_EVAL_CELLS: ${STAR_EVAL_CELLS:-2}
      STAR_DATABASE_URL: postgres://postgres@postgres:5432/postgres
    volumes:
      - ./out/compose:/srv/star/out
    depends_on:
      postgres:
        condition: service_healthy
  eval-aggregate:
    <<: *star-image
    profiles: ["eval"]
    entrypoint: ["/bin/sh", "-c"]
    command: ["exec star eval $$STAR_EVAL_ARGS --aggregate"]
    environment: *eval-env
    volumes:
      - ./out/compose:/srv/star/out
    depends_on:
      postgres:
        condition: service_healthy
volumes:
  postgres-data:
  redis-data:
  models:
  scenario:
  # Named scenarios' generated demand (the scenario service and the sim share it).
  scenario-cache:
