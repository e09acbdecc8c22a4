# One image for every `star` subcommand. SUMO comes from PyPI (eclipse-sumo), like the
# bootstrap does natively; no system protoc is needed (protox compiles the protos).
FROM rust:1.95-bookworm AS build
# HiGHS (the dispatcher's MILP solver) is built from source: cmake, and libclang for bindgen.
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends cmake libclang-dev && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . .
RUN cargo build --release --locked -p star-cli --bin star

FROM debian:bookworm-slim
RUN apt-get update -qq \
    && apt-get install -y -qq --no-install-recommends python3 python3-venv ca-certificates \
    && rm -rf /var/lib/apt/lists/* \
    && python3 -m venv /opt/sumo \
    && /opt/sumo/bin/pip install -q eclipse-sumo==1.28.0
ENV SUMO_HOME=/opt/sumo/lib/python3.11/site-packages/sumo
COPY --from=build /src/target/release/star /usr/local/bin/star
# The shipped checkpoints (models/), and the same under the names `star eval --checkpoints`
# looks for (DIR/KIND): what the Kubernetes eval Job and the policy's first start use.
COPY models /srv/star/models
RUN mkdir -p /srv/star/models-by-kind \
    && ln -s ../models/star-grid-8x24.safetensors /srv/star/models-by-kind/star.safetensors \
    && ln -s ../models/star-grid-8x24.json /srv/star/models-by-kind/star.json \
    && useradd --uid 10001 --create-home star \
    && chown -R star /srv/star
USER 10001
WORKDIR /srv/star
ENTRYPOINT ["star"]
