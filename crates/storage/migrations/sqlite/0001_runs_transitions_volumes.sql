-- The same schema as migrations/postgres, in SQLite's types (JSON kept as TEXT).
CREATE TABLE runs (
    run_id      TEXT PRIMARY KEY,
    scenario    TEXT NOT NULL,
    policy      TEXT NOT NULL,
    seed        INTEGER NOT NULL,
    parameters  TEXT NOT NULL,
    created_at  TEXT NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ', 'now'))
);

CREATE TABLE transitions (
    run_id      TEXT NOT NULL REFERENCES runs (run_id),
    step        INTEGER NOT NULL,
    state       TEXT NOT NULL,
    actions     TEXT NOT NULL,
    reward      REAL NOT NULL,
    reward_idle REAL NOT NULL,
    reward_service_rate REAL NOT NULL,
    next_state  TEXT NOT NULL,
    PRIMARY KEY (run_id, step)
);

CREATE TABLE region_volumes (
    run_id      TEXT NOT NULL REFERENCES runs (run_id),
    step        INTEGER NOT NULL,
    time_s      REAL NOT NULL,
    volumes     TEXT NOT NULL,
    PRIMARY KEY (run_id, step)
);
