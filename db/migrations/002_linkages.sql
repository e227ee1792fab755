-- Schema 1 → 2: four-bar linkages, and the linkage a pantograph was derived from.
CREATE TABLE linkages (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (length(name) > 0),
  definition TEXT NOT NULL,
  provenance TEXT NOT NULL DEFAULT '',
  notes TEXT NOT NULL DEFAULT ''
);
ALTER TABLE pantographs ADD COLUMN linkage_id INTEGER REFERENCES linkages(id) ON DELETE RESTRICT;
ALTER TABLE pantographs ADD COLUMN linkage_height_m REAL;
