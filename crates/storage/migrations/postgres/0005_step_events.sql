-- A run's bus events, one row per decision step (the step's events in publishing order):
-- what the dashboard replays a logged run from.
CREATE TABLE step_events (
    run_id      TEXT NOT NULL REFERENCES runs (run_id),
    step        BIGINT NOT NULL,
    events      JSONB NOT NULL,
    PRIMARY KEY (run_id, step)
);
