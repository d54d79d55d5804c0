// Plain records the trial store reads and writes. Times: `_utc_ns` is wall-clock UTC in nanoseconds
// since the Unix epoch (when something happened in the world); `_s` is trial time in seconds (the loop
// driver's clock, the key of every per-iteration row).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace s2d::db {

enum class TrialStatus { running, finished, aborted, interrupted };
const char* to_string(TrialStatus s);
std::optional<TrialStatus> parse_trial_status(std::string_view s);

// Where a trial's data came from: the simulator (ground truth exists) or a real robot's logs.
enum class TrialOrigin { simulation, hardware };
const char* to_string(TrialOrigin o);
std::optional<TrialOrigin> parse_trial_origin(std::string_view s);

// The label sources, side by side (Section 5.4, 7.4).
inline constexpr const char* kLabelSources[] = {"trace_criterion", "trace_pitch_only", "operator",
                                                "blind_coder", "ground_truth"};

// One count per recorded stream.
struct StreamCounts {
  std::int64_t telemetry = 0;  // per-iteration TelemetrySample rows
  std::int64_t truth = 0;      // per-iteration TruthSample rows
  std::int64_t events = 0;     // TrialEvent rows
  std::int64_t frames = 0;     // ROI frames
};

// What a trial is started with, by the recorder or an import.
struct TrialSpec {
  std::string kind;  // stair | corridor | line | e2e
  TrialOrigin origin = TrialOrigin::simulation;
  std::string config_json = "{}";  // the trial's whole configuration document
  std::int64_t seed = 0;           // the simulator's seed (0 for hardware)
  std::string software_version;    // s2d version (or the robot stack's) that ran it
  std::string course_name;         // the course description's name
  std::string campaign;            // campaign name; empty = no campaign
  std::string cell_key;            // the campaign cell, e.g. "rate_hz=20,cadence=settle"
};

struct TrialInfo {
  std::int64_t id = 0;
  std::string kind;
  TrialOrigin origin = TrialOrigin::simulation;
  std::string config_json;
  std::int64_t seed = 0;
  std::string software_version;
  std::string course_name;
  std::int64_t start_utc_ns = 0;           // when recording began
  std::optional<std::int64_t> end_utc_ns;  // when it ended; none while running or if interrupted
  TrialStatus status = TrialStatus::running;
  std::string status_note;                      // why it ended the way it did
  StreamCounts rows;                            // rows committed per stream
  StreamCounts dropped;                         // rows lost to a full recorder queue
  StreamCounts rejected;                        // rows refused by the store (duplicate or NaN time)
  std::vector<std::string> telemetry_columns;   // telemetry columns present (all, unless imported)
  std::optional<std::int64_t> imported_utc_ns;  // when an import wrote this trial
  std::string campaign;                         // empty if none
  std::string cell_key;
};

// A compressed camera region-of-interest image as the camera produced it.
struct RoiFrame {
  double t_s = 0.0;                // trial time of the exposure, s
  int width = 0;                   // pixels
  int height = 0;                  // pixels
  std::string encoding;            // jpeg | png
  std::vector<std::uint8_t> data;  // the encoded bytes
};

struct Label {
  std::int64_t id = 0;
  std::int64_t trial_id = 0;
  std::string source;   // one of kLabelSources
  std::string coder;    // who or what labelled (coder name, criterion version)
  int revision = 1;     // 1 + the number of earlier labels from this source and coder
  std::string outcome;  // one of the trial kind's outcomes
  std::int64_t labelled_utc_ns = 0;
  std::string note;
};

// A video file attached to a trial (a hardware trial's camera recording, for blind coding). Trial
// time = video time + offset_s: the video's first frame shows trial time offset_s.
struct VideoAttachment {
  std::int64_t id = 0;
  std::int64_t trial_id = 0;
  int revision = 1;           // 1 + the number of earlier attachments to this trial
  std::string path;           // as the user gave it
  std::string resolved_path;  // absolute, resolved when attached (what the console opens)
  double offset_s = 0;        // trial time of the video's first frame, s
  std::int64_t n_frames = 0;  // frames OpenCV read when it was attached
  double fps = 0;             // frames per second of the file
  std::int64_t attached_utc_ns = 0;
};

// A time interval of a trial with a kind ("wall_contact", "intervention") and free text; a point
// annotation has t_end_s == t_begin_s. One revision of it: editing or removing adds a revision.
struct Annotation {
  std::int64_t id = 0;        // the annotation: the row id of its first revision, the same in every revision
  std::int64_t trial_id = 0;
  double t_begin_s = 0.0;
  double t_end_s = 0.0;
  std::string kind;
  std::string text;
  std::string author;          // who wrote this revision
  std::int64_t created_utc_ns = 0;  // when this revision was written
  int revision = 1;            // 1, 2, ... per annotation
  bool removed = false;        // this revision removes the annotation
  std::int64_t revision_id = 0;  // the row of this revision
};

struct Campaign {
  std::int64_t id = 0;
  std::string name;
  std::string preset;  // ablation | corridor | e2e | line | paper | ...
  std::int64_t created_utc_ns = 0;
  std::string config_json;
};

struct CampaignMember {
  std::int64_t trial_id = 0;
  std::string cell_key;
};

// A pre-registered prediction: what a campaign's cells will show, written before they run.
struct Prediction {
  std::int64_t id = 0;
  std::string campaign;
  int seq = 0;  // 1, 2, ... within the campaign
  std::int64_t registered_utc_ns = 0;
  std::vector<std::string> cells;  // the cell keys it predicts
  std::string body;                // the prediction, text or JSON
  std::string prev_hash;           // hex SHA-256 of the previous prediction (64 zeros for the first)
  std::string hash;                // hex SHA-256 over prev_hash and this row's content
};

// What the store can prove about one prediction.
struct PredictionCheck {
  Prediction prediction;
  bool hash_ok = false;  // the row's hash recomputes and links to the previous row
  std::optional<std::int64_t> first_trial_start_utc_ns;  // earliest start among its cells' trials
  std::optional<std::int64_t> first_trial_id;
  bool registered_before = false;  // hash_ok and registered strictly before that start (or no trial yet)
};

}  // namespace s2d::db
