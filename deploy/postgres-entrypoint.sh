#!/bin/sh
# First start: a cluster whose peers on compose's private network are trusted (as
# POSTGRES_HOST_AUTH_METHOD=trust does in the registry image). Then postgres in the
# foreground, so `docker stop` shuts it down cleanly.
set -eu
if [ ! -s "$PGDATA/PG_VERSION" ]; then
    initdb -D "$PGDATA" -U postgres --auth=trust --encoding=UTF8 >/dev/null
    echo "host all all 0.0.0.0/0 trust" >> "$PGDATA/pg_hba.conf"
    echo "host all all ::/0 trust" >> "$PGDATA/pg_hba.conf"
fi
exec postgres -D "$PGDATA" -c listen_addresses='*' -c unix_socket_directories=/run/postgresql
