-- The same as migrations/postgres/0005_step_events.sql (JSON kept as TEXT).
CREATE TABLE step_events (
    run_id      TEXT NOT NULL REFERENCES runs (run_id),
    step        INTEGER NOT NULL,
    events      TEXT NOT NULL,
    PRIMARY KEY (run_id, step)
);
