-- One row per simulation run (or operator deployment); never updated by another run.
CREATE TABLE runs (
    run_id      TEXT PRIMARY KEY,
    scenario    TEXT NOT NULL,
    policy      TEXT NOT NULL,
    seed        BIGINT NOT NULL,
    parameters  JSONB NOT NULL,
    created_at  TIMESTAMPTZ NOT NULL DEFAULT now()
);

-- (s_{t-1}, a_{t-1}, r_t, s_t) per decision step: what the trainer replays.
CREATE TABLE transitions (
    run_id      TEXT NOT NULL REFERENCES runs (run_id),
    step        BIGINT NOT NULL,
    state       JSONB NOT NULL,
    actions     JSONB NOT NULL,
    reward      DOUBLE PRECISION NOT NULL,
    reward_idle DOUBLE PRECISION NOT NULL,
    reward_service_rate DOUBLE PRECISION NOT NULL,
    next_state  JSONB NOT NULL,
    PRIMARY KEY (run_id, step)
);

-- Observed vehicle counts per region per step (h_t): the forecaster's training data.
CREATE TABLE region_volumes (
    run_id      TEXT NOT NULL REFERENCES runs (run_id),
    step        BIGINT NOT NULL,
    time_s      DOUBLE PRECISION NOT NULL,
    volumes     JSONB NOT NULL,
    PRIMARY KEY (run_id, step)
);
