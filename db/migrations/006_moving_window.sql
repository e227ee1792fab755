-- Schema 5 → 6 (issue 16): a case's moving window for long lines (core/dynamics/moving_window.hpp,
-- SolverSettings::movingWindow): on or off, the lengths kept ahead of the leading and behind the
-- last pantograph (0 = the wave rule's length) and the wave rule's attenuation ε. Every case
-- stored before keeps the full model (off). Same columns and CHECKs as schema.sql; run by
-- db/catalogue_open.cpp inside the upgrade's transaction, which verifies the result.
ALTER TABLE cases ADD COLUMN moving_window INTEGER NOT NULL DEFAULT 0 CHECK (moving_window IN (0, 1));
ALTER TABLE cases ADD COLUMN moving_window_ahead_m REAL NOT NULL DEFAULT 0 CHECK (moving_window_ahead_m >= 0 AND moving_window_ahead_m < 1e6);
ALTER TABLE cases ADD COLUMN moving_window_behind_m REAL NOT NULL DEFAULT 0 CHECK (moving_window_behind_m >= 0 AND moving_window_behind_m < 1e6);
ALTER TABLE cases ADD COLUMN moving_window_attenuation REAL NOT NULL DEFAULT 0.05 CHECK (moving_window_attenuation > 0 AND moving_window_attenuation < 1);
