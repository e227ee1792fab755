-- Schema 6 → 7 (issue 23): the line as built. Every dropper (and stitch dropper) may carry its
-- unstretched length as cut, and a case says which statics hang its line ('automatic': the
-- as-built statics when a dropper has a cut length, else the design statics). Cases and
-- catenaries stored before have no cut lengths, so they keep the design statics. Same columns
-- and CHECKs as schema.sql; run by db/catalogue_open.cpp inside the upgrade's transaction.
ALTER TABLE droppers ADD COLUMN cut_length_m REAL CHECK (cut_length_m IS NULL OR (cut_length_m > 0 AND cut_length_m < 20));
ALTER TABLE stitch_droppers ADD COLUMN cut_length_m REAL CHECK (cut_length_m IS NULL OR (cut_length_m > 0 AND cut_length_m < 20));
ALTER TABLE cases ADD COLUMN statics_mode TEXT NOT NULL DEFAULT 'automatic' CHECK (statics_mode IN ('automatic', 'design', 'as_built'));
