# PostgreSQL 15 from Debian's packages (no registry image needed): the store the sim logs
# transitions to and the trainer learns from. Data under /var/lib/star-postgres (a volume).
FROM debian:bookworm-slim
RUN apt-get update -qq \
    && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends postgresql-15 \
    && rm -rf /var/lib/apt/lists/* \
    && mkdir -p /var/lib/star-postgres /run/postgresql \
    && chown postgres:postgres /var/lib/star-postgres /run/postgresql
COPY deploy/postgres-entrypoint.sh /usr/local/bin/postgres-entrypoint.sh
USER postgres
ENV PATH=/usr/lib/postgresql/15/bin:$PATH PGDATA=/var/lib/star-postgres/data
VOLUME /var/lib/star-postgres
EXPOSE 5432
ENTRYPOINT ["/usr/local/bin/postgres-entrypoint.sh"]
