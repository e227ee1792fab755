-- Schema 7 → 8 (issue 22): a study keeps its own copy of the case it ran (the editor's case
-- as it was, unsaved edits included), so running a study never stores the case itself: the
-- catalogue's case changes only on Save. NULL for the studies stored before (they ran the
-- stored case). Same column as schema.sql; run by db/catalogue_open.cpp inside the upgrade's
-- transaction, which verifies the result.
ALTER TABLE studies ADD COLUMN base_case_json TEXT;
