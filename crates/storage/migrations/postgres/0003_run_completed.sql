-- When the run finished with every transition, volume row and event delivered (NULL: it
-- stopped early, or is still running). Trainers can tell a whole run from a broken one.
ALTER TABLE runs ADD COLUMN completed_at TIMESTAMPTZ;
