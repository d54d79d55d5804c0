// The schema, as the sequence of migrations that builds it. Never edit a released step: add one.
#include <fmt/format.h>

#include "db/schema/schema.hpp"
#include "db/store/store_error.hpp"

namespace s2d::db {
namespace {

// v1: trials, per-iteration telemetry, events, labels; the vocabularies the labels are checked against.
constexpr const char* kV1 = R"sql(
PRAGMA application_id = 1395803220;

CREATE TABLE trial_kinds (
  kind TEXT PRIMARY KEY,
  meaning TEXT NOT NULL
);
INSERT INTO trial_kinds (kind, meaning) VALUES
  ('stair', 'stair detector ablation trial: climb to the top level and stop (Section 5.3)'),
  ('corridor', 'narrow-corridor corner: three-segment maneuver or in-place yaw (Section 6.3)'),
  ('line', 'line-following segment in isolation (Section 6.2)'),
  ('e2e', 'the whole course, line to stair exit (Section 6.1)');

-- Outcomes a label may take, per trial kind. No outcome is ever a default.
CREATE TABLE outcomes (
  kind TEXT NOT NULL REFERENCES trial_kinds(kind),
  outcome TEXT NOT NULL,
  meaning TEXT NOT NULL,
  PRIMARY KEY (kind, outcome)
);
INSERT INTO outcomes (kind, outcome, meaning) VALUES
  ('stair', 'safe', 'stopped on the top level with a stable four-foot stance'),
  ('stair', 'overshoot', 'tipped nose-down over the top level''s far edge (Section 5.4)'),
  ('stair', 'non_arrival', 'arrival declared before the whole footprint reached the top level'),
  ('stair', 'fall', 'lost stable standing pose'),
  ('stair', 'intervention', 'the operator caught or stopped the robot'),
  ('stair', 'unscorable', 'this source cannot decide (for example the view is occluded)'),
  ('corridor', 'success', 'traversed the corner without wall contact'),
  ('corridor', 'contact', 'traversed the corner with wall contact'),
  ('corridor', 'failure', 'did not traverse the corner'),
  ('corridor', 'fall', 'lost stable standing pose'),
  ('corridor', 'intervention', 'the operator caught or stopped the robot'),
  ('corridor', 'unscorable', 'this source cannot decide'),
  ('line', 'success', 'completed the line segment'),
  ('line', 'failure', 'left the line and did not recover'),
  ('line', 'intervention', 'the operator caught or stopped the robot'),
  ('line', 'unscorable', 'this source cannot decide'),
  ('e2e', 'success', 'reached the EXIT state'),
  ('e2e', 'overshoot', 'tipped over the top level''s far edge'),
  ('e2e', 'fall', 'lost stable standing pose'),
  ('e2e', 'intervention', 'the operator caught or stopped the robot'),
  ('e2e', 'abort', 'the trial was aborted (watchdog or operator)'),
  ('e2e', 'failure', 'any other failure to complete the course'),
  ('e2e', 'unscorable', 'this source cannot decide');

CREATE TABLE label_sources (
  source TEXT PRIMARY KEY,
  meaning TEXT NOT NULL
);
INSERT INTO label_sources (source, meaning) VALUES
  ('trace_criterion', 'the overshoot criterion on the trace: pitch past +12 deg and four-foot dwell < 1.0 s'),
  ('trace_pitch_only', 'the pitch-only variant of the trace criterion (robustness check)'),
  ('operator', 'the operator at the trial'),
  ('blind_coder', 'a video coder blind to the trace and the condition'),
  ('ground_truth', 'the simulator''s ground truth');

CREATE TABLE trials (
  id INTEGER PRIMARY KEY,
  kind TEXT NOT NULL REFERENCES trial_kinds(kind),
  origin TEXT NOT NULL CHECK (origin IN ('simulation', 'hardware')),
  config_json TEXT NOT NULL CHECK (json_valid(config_json)),
  seed INTEGER NOT NULL,
  software_version TEXT NOT NULL,
  course_name TEXT NOT NULL,
  start_utc_ns INTEGER NOT NULL,
  end_utc_ns INTEGER,
  status TEXT NOT NULL CHECK (status IN ('running', 'finished', 'aborted', 'interrupted')),
  status_note TEXT NOT NULL DEFAULT '',
  CHECK (end_utc_ns IS NULL OR end_utc_ns >= start_utc_ns)
);

-- One row per control-loop iteration, keyed by trial time (rosbag2-style rows, typed columns).
CREATE TABLE telemetry (
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  t_s REAL NOT NULL,
  upper_state INTEGER CHECK (upper_state BETWEEN 0 AND 6),
  sub_state INTEGER CHECK (sub_state BETWEEN 0 AND 255),
  imu_pitch_deg REAL,
  imu_roll_deg REAL,
  imu_yaw_deg REAL,
  gyro_x_rps REAL,
  gyro_y_rps REAL,
  gyro_z_rps REAL,
  foot_force_fr REAL,
  foot_force_fl REAL,
  foot_force_rr REAL,
  foot_force_rl REAL,
  range_front_m REAL,
  range_left_m REAL,
  range_right_m REAL,
  odom_x_m REAL,
  odom_y_m REAL,
  cmd_vx_mps REAL,
  cmd_vy_mps REAL,
  cmd_vyaw_rps REAL,
  loop_period_s REAL,
  line_offset_m REAL,
  line_slope REAL,
  line_valid INTEGER CHECK (line_valid IN (0, 1)),
  stair_min_pitch_deg REAL,
  stair_margin_deg REAL,
  stair_peak_events INTEGER CHECK (stair_peak_events BETWEEN 0 AND 255),
  PRIMARY KEY (trial_id, t_s)
) WITHOUT ROWID;

CREATE TABLE events (
  id INTEGER PRIMARY KEY,
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  t_s REAL NOT NULL,
  kind TEXT NOT NULL CHECK (kind <> ''),
  detail TEXT NOT NULL
);
CREATE INDEX events_by_trial_time ON events (trial_id, t_s);

-- Labels from several sources side by side. A new label from the same source and coder is a new
-- revision; nothing is ever updated or deleted.
CREATE TABLE labels (
  id INTEGER PRIMARY KEY,
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  source TEXT NOT NULL REFERENCES label_sources(source),
  coder TEXT NOT NULL,
  revision INTEGER NOT NULL CHECK (revision >= 1),
  outcome TEXT NOT NULL,
  labelled_utc_ns INTEGER NOT NULL,
  note TEXT NOT NULL DEFAULT '',
  UNIQUE (trial_id, source, coder, revision)
);
CREATE TRIGGER labels_outcome_valid BEFORE INSERT ON labels
WHEN NOT EXISTS (SELECT 1 FROM outcomes o JOIN trials t ON t.kind = o.kind
                 WHERE t.id = NEW.trial_id AND o.outcome = NEW.outcome)
BEGIN SELECT RAISE(ABORT, 'label outcome is not valid for this trial kind'); END;
CREATE TRIGGER labels_no_update BEFORE UPDATE ON labels
BEGIN SELECT RAISE(ABORT, 'labels are append-only: add a new revision'); END;
CREATE TRIGGER labels_no_delete BEFORE DELETE ON labels
BEGIN SELECT RAISE(ABORT, 'labels are append-only'); END;
)sql";

// v2: ground truth, ROI frames, annotations; per-stream row, drop and reject counters kept with the
// trial; the recording process's identity, so a reopened store can tell a dead writer from a live one.
constexpr const char* kV2 = R"sql(
CREATE TABLE truth (
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  t_s REAL NOT NULL,
  x_m REAL,
  y_m REAL,
  z_m REAL,
  yaw_deg REAL,
  pitch_deg REAL,
  roll_deg REAL,
  vx_mps REAL,
  foot_level_fr INTEGER CHECK (foot_level_fr BETWEEN -1 AND 2),
  foot_level_fl INTEGER CHECK (foot_level_fl BETWEEN -1 AND 2),
  foot_level_rr INTEGER CHECK (foot_level_rr BETWEEN -1 AND 2),
  foot_level_rl INTEGER CHECK (foot_level_rl BETWEEN -1 AND 2),
  on_top INTEGER CHECK (on_top IN (0, 1)),
  contact INTEGER CHECK (contact IN (0, 1)),
  penetration_m REAL,
  fall INTEGER CHECK (fall IN (0, 1)),
  far_edge_m REAL,
  PRIMARY KEY (trial_id, t_s)
) WITHOUT ROWID;

-- Camera ROI frames as the compressed bytes the camera produced.
CREATE TABLE roi_frames (
  id INTEGER PRIMARY KEY,
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  t_s REAL NOT NULL,
  width INTEGER NOT NULL CHECK (width > 0),
  height INTEGER NOT NULL CHECK (height > 0),
  encoding TEXT NOT NULL CHECK (encoding IN ('jpeg', 'png')),
  data BLOB NOT NULL,
  UNIQUE (trial_id, t_s)
);

CREATE TABLE annotations (
  id INTEGER PRIMARY KEY,
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  t_begin_s REAL NOT NULL,
  t_end_s REAL NOT NULL,
  kind TEXT NOT NULL CHECK (kind <> ''),
  text TEXT NOT NULL,
  author TEXT NOT NULL,
  created_utc_ns INTEGER NOT NULL,
  CHECK (t_end_s >= t_begin_s)
);
CREATE INDEX annotations_by_trial_time ON annotations (trial_id, t_begin_s);

ALTER TABLE trials ADD COLUMN n_telemetry INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN n_truth INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN n_events INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN n_frames INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN dropped_telemetry INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN dropped_truth INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN dropped_events INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN dropped_frames INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN rejected_telemetry INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN rejected_truth INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN rejected_events INTEGER NOT NULL DEFAULT 0;
ALTER TABLE trials ADD COLUMN rejected_frames INTEGER NOT NULL DEFAULT 0;
-- NULL: every telemetry column was recorded; else the comma-separated columns an import carried.
ALTER TABLE trials ADD COLUMN telemetry_columns TEXT;
ALTER TABLE trials ADD COLUMN imported_utc_ns INTEGER;
ALTER TABLE trials ADD COLUMN writer_pid INTEGER;
ALTER TABLE trials ADD COLUMN writer_start_ticks INTEGER;
ALTER TABLE trials ADD COLUMN writer_boot_id TEXT;

UPDATE trials SET
  n_telemetry = (SELECT count(*) FROM telemetry WHERE telemetry.trial_id = trials.id),
  n_events = (SELECT count(*) FROM events WHERE events.trial_id = trials.id);
-- A v1 store did not record who was writing, so a trial still running then cannot be checked.
UPDATE trials SET status = 'interrupted',
  status_note = 'running when the store was migrated from schema v1 (writer unknown)'
  WHERE status = 'running';
)sql";

// v3: campaigns, the cell each trial belongs to, and pre-registered predictions in a hash chain.
constexpr const char* kV3 = R"sql(
CREATE TABLE campaigns (
  id INTEGER PRIMARY KEY,
  name TEXT NOT NULL UNIQUE CHECK (name <> ''),
  preset TEXT NOT NULL,
  created_utc_ns INTEGER NOT NULL,
  config_json TEXT NOT NULL DEFAULT '{}' CHECK (json_valid(config_json))
);

CREATE TABLE campaign_trials (
  campaign_id INTEGER NOT NULL REFERENCES campaigns(id),
  trial_id INTEGER NOT NULL UNIQUE REFERENCES trials(id),
  cell_key TEXT NOT NULL CHECK (cell_key <> ''),
  PRIMARY KEY (campaign_id, trial_id)
) WITHOUT ROWID;
CREATE INDEX campaign_trials_by_cell ON campaign_trials (campaign_id, cell_key);
CREATE TRIGGER campaign_trials_fixed BEFORE UPDATE ON campaign_trials
BEGIN SELECT RAISE(ABORT, 'a trial''s campaign cell is fixed once assigned'); END;

-- Predictions are written before the trials they predict and never changed. Each row's hash covers
-- its content and the previous row's hash, so a rewritten row breaks the chain.
CREATE TABLE predictions (
  id INTEGER PRIMARY KEY,
  campaign_id INTEGER NOT NULL REFERENCES campaigns(id),
  seq INTEGER NOT NULL CHECK (seq >= 1),
  registered_utc_ns INTEGER NOT NULL,
  cells_json TEXT NOT NULL CHECK (json_valid(cells_json) AND json_type(cells_json) = 'array'),
  body TEXT NOT NULL,
  prev_hash TEXT NOT NULL,
  hash TEXT NOT NULL UNIQUE,
  UNIQUE (campaign_id, seq)
);
CREATE TRIGGER predictions_no_update BEFORE UPDATE ON predictions
BEGIN SELECT RAISE(ABORT, 'predictions are append-only'); END;
CREATE TRIGGER predictions_no_delete BEFORE DELETE ON predictions
BEGIN SELECT RAISE(ABORT, 'predictions are append-only'); END;
CREATE TRIGGER trials_start_fixed BEFORE UPDATE OF start_utc_ns ON trials
WHEN NEW.start_utc_ns IS NOT OLD.start_utc_ns
BEGIN SELECT RAISE(ABORT, 'a trial''s start time is fixed once recorded'); END;
)sql";

// v4: typed column chunks, the read form of telemetry and truth (db/store/column_chunks.hpp). The rows
// stay the record; trials.chunked_<stream> is how many rows the chunks hold, NULL while none are
// written (a running trial). The migration backfills the chunks of every ended trial (schema.cpp).
constexpr const char* kV4 = R"sql(
CREATE TABLE sample_chunks (
  id INTEGER PRIMARY KEY,
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  stream TEXT NOT NULL CHECK (stream IN ('telemetry', 'truth')),
  first_row INTEGER NOT NULL CHECK (first_row >= 0),
  column_name TEXT NOT NULL,
  first_t_s REAL NOT NULL,
  last_t_s REAL NOT NULL,
  n_rows INTEGER NOT NULL CHECK (n_rows > 0),
  encoding TEXT NOT NULL CHECK (encoding IN ('f64le', 'f32le', 'i16le')),
  data BLOB NOT NULL,
  CHECK (last_t_s >= first_t_s),
  UNIQUE (trial_id, stream, first_row, column_name)
);
ALTER TABLE trials ADD COLUMN chunked_telemetry INTEGER;
ALTER TABLE trials ADD COLUMN chunked_truth INTEGER;
)sql";

// v5: video files attached to trials (a hardware trial's camera recording, for the blind coder).
// Append-only like labels: attaching again is a new revision and the latest revision is the trial's
// video. The path is kept as given and resolved absolute; frame count and rate are what OpenCV read
// when it was attached. Trial time = video time + offset_s.
constexpr const char* kV5 = R"sql(
CREATE TABLE videos (
  id INTEGER PRIMARY KEY,
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  revision INTEGER NOT NULL CHECK (revision >= 1),
  path TEXT NOT NULL CHECK (path <> ''),
  resolved_path TEXT NOT NULL CHECK (substr(resolved_path, 1, 1) = '/'),
  offset_s REAL NOT NULL CHECK (offset_s > -1e12 AND offset_s < 1e12),
  n_frames INTEGER NOT NULL CHECK (n_frames > 0),
  fps REAL NOT NULL CHECK (fps > 0 AND fps < 1e6),
  attached_utc_ns INTEGER NOT NULL,
  UNIQUE (trial_id, revision)
);
CREATE TRIGGER videos_no_update BEFORE UPDATE ON videos
BEGIN SELECT RAISE(ABORT, 'videos are append-only: attach again for a new revision'); END;
CREATE TRIGGER videos_no_delete BEFORE DELETE ON videos
BEGIN SELECT RAISE(ABORT, 'videos are append-only'); END;
)sql";

// Annotation revisions: an annotation is edited or removed by adding a revision, like a label, and
// nothing is updated or deleted. Every existing annotation becomes revision 1 of itself. SQLite cannot
// add a NOT NULL column without a default or a UNIQUE constraint to a table, so the table is rebuilt.
constexpr const char* kAnnotationRevisions = R"sql(
ALTER TABLE annotations RENAME TO annotations_before_revisions;
DROP INDEX annotations_by_trial_time;
-- annotation_key: the id of the annotation's first revision, the same in every later one.
-- removed = 1: this revision takes the annotation away (it stays in the history).
CREATE TABLE annotations (
  id INTEGER PRIMARY KEY,
  annotation_key INTEGER NOT NULL CHECK (annotation_key >= 1),
  revision INTEGER NOT NULL CHECK (revision >= 1),
  trial_id INTEGER NOT NULL REFERENCES trials(id),
  t_begin_s REAL NOT NULL,
  t_end_s REAL NOT NULL,
  kind TEXT NOT NULL CHECK (kind <> ''),
  text TEXT NOT NULL,
  author TEXT NOT NULL,
  created_utc_ns INTEGER NOT NULL,
  removed INTEGER NOT NULL DEFAULT 0 CHECK (removed IN (0, 1)),
  CHECK (t_end_s >= t_begin_s),
  CHECK (revision > 1 OR annotation_key = id),
  UNIQUE (annotation_key, revision)
);
INSERT INTO annotations (id, annotation_key, revision, trial_id, t_begin_s, t_end_s, kind, text, author,
                         created_utc_ns, removed)
  SELECT id, id, 1, trial_id, t_begin_s, t_end_s, kind, text, author, created_utc_ns, 0
  FROM annotations_before_revisions;
DROP TABLE annotations_before_revisions;
CREATE INDEX annotations_by_trial_time ON annotations (trial_id, t_begin_s);
CREATE TRIGGER annotations_no_update BEFORE UPDATE ON annotations
BEGIN SELECT RAISE(ABORT, 'annotations are append-only: add a new revision'); END;
CREATE TRIGGER annotations_no_delete BEFORE DELETE ON annotations
BEGIN SELECT RAISE(ABORT, 'annotations are append-only: remove one by adding a revision with removed = 1'); END;
)sql";

// Where each foot stands in the ground truth (world x, y and terrain height z, m), for the side and
// top views rendered from it. Rows recorded before hold NULL: not recorded. The migration rewrites the
// chunks of every ended trial (schema.cpp), so the chunks keep one array per truth column.
constexpr const char* kFootPositions = R"sql(
ALTER TABLE truth ADD COLUMN foot_x_fr_m REAL;
ALTER TABLE truth ADD COLUMN foot_x_fl_m REAL;
ALTER TABLE truth ADD COLUMN foot_x_rr_m REAL;
ALTER TABLE truth ADD COLUMN foot_x_rl_m REAL;
ALTER TABLE truth ADD COLUMN foot_y_fr_m REAL;
ALTER TABLE truth ADD COLUMN foot_y_fl_m REAL;
ALTER TABLE truth ADD COLUMN foot_y_rr_m REAL;
ALTER TABLE truth ADD COLUMN foot_y_rl_m REAL;
ALTER TABLE truth ADD COLUMN foot_z_fr_m REAL;
ALTER TABLE truth ADD COLUMN foot_z_fl_m REAL;
ALTER TABLE truth ADD COLUMN foot_z_rr_m REAL;
ALTER TABLE truth ADD COLUMN foot_z_rl_m REAL;
)sql";

}  // namespace

const char* migration_sql(int to_version) {
  switch (to_version) {
    case 1:
      return kV1;
    case 2:
      return kV2;
    case 3:
      return kV3;
    case 4:
      return kV4;
    case kVideosVersion:
      return kV5;
    case kAnnotationRevisionsVersion:
      return kAnnotationRevisions;
    case kFootPositionsVersion:
      return kFootPositions;
  }
  throw StoreError(fmt::format("no migration to schema version {}", to_version));
}

}  // namespace s2d::db
