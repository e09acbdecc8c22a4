-- One row per finished run of a `star eval` sweep: the cells of an Indexed Job (or of
-- `--cell I --of N` anywhere) write here, and `star eval --aggregate` builds the tables
-- from these rows alone.
CREATE TABLE eval_results (
    evaluation TEXT NOT NULL,
    fleet INTEGER NOT NULL,
    policy TEXT NOT NULL,
    seed INTEGER NOT NULL,
    metrics TEXT NOT NULL,
    recorded_at TEXT NOT NULL DEFAULT CURRENT_TIMESTAMP,
    PRIMARY KEY (evaluation, fleet, policy, seed)
);
