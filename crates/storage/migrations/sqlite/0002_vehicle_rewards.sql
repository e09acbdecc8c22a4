-- Each vehicle's own part of the step's reward (DeepPool learns from it); JSON list of
-- {vehicle, total, idle, pickups}, vehicles with neither idling nor pickups left out.
ALTER TABLE transitions ADD COLUMN vehicle_rewards TEXT NOT NULL DEFAULT '[]';
