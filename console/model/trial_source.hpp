// Where the plotted trial comes from. RecordedSource reads a finished (or interrupted) trial from
// the store on a loader thread; LiveSource (live_source.hpp) is fed by the DDS recorder with the
// same TrialData, so the panels do not care which one they draw.
#pragma once
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "console/model/stream_columns.hpp"
#include "console/model/trial_context.hpp"
#include "console/plot/runs.hpp"
#include "db/store/records.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::console {

// A decoded ROI image (RGBA8, row-major), with the index of the frame it came from.
// The line pipeline (agent/nav/line) run on a decoded ROI frame with the trial's own parameters, in
// the frame's pixels (row 0 = the frame's top): the fit u = lookahead_u_px + slope * (v -
// lookahead_v_px) over the rows the pipeline reads.
struct RoiLine {
  bool valid = false;         // the pipeline accepted the fit
  std::string status;         // its LineStatus, e.g. "ok", "too_few_rows"
  double lookahead_u_px = 0;  // tape column at the look-ahead row
  double lookahead_v_px = 0;  // the look-ahead row
  double slope = 0;           // du/dv, px/px
  int roi_first_row = 0;      // rows [first, last) of the frame the fit spans
  int roi_last_row = 0;
  double offset = 0;          // normalised offset at the look-ahead row (+ left), as the agent saw it
  double u_at(double v_px) const { return lookahead_u_px + slope * (v_px - lookahead_v_px); }
};

struct RoiImage {
  std::size_t index = 0;
  double t_s = 0;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;
  RoiLine line;  // detected on this frame
};

// Everything the panels draw for one trial. Streams publish rows as they load; the small parts
// (events, frame times, dwell intervals) are published whole behind their flag.
struct TrialData {
  db::TrialInfo info;
  std::vector<db::Label> labels;  // current labels (latest revision per source and coder)
  TrialContext context;
  StreamColumns telemetry;
  StreamColumns truth;
  std::vector<TrialEvent> events;          // valid once events_ready
  std::vector<double> frame_t_s;           // ROI frame times, valid once frames_ready
  std::vector<plot::Interval> four_foot;   // all four foot forces above contact, valid once dwell_ready
  std::atomic<bool> events_ready{false};
  std::atomic<bool> frames_ready{false};
  std::atomic<bool> dwell_ready{false};
  std::atomic<bool> complete{false};       // every stream loaded (or failed: see error)
  std::string error;                       // set before complete when loading failed
  // measured while loading, ms since the source was opened
  double telemetry_ms = 0, complete_ms = 0;

  // First and last telemetry time loaded (0, 0 if none).
  double t_first() const;
  double t_last() const;
};

class TrialSource {
 public:
  virtual ~TrialSource() = default;
  virtual const TrialData& data() const = 0;
  bool complete() const { return data().complete.load(std::memory_order_acquire); }
  virtual void wait() const = 0;  // until complete
  // The latest ROI frame at or before t (zero-order hold), decoded; nullptr if none.
  virtual const RoiImage* frame_at(double t_s) = 0;
  // Once per frame on the UI thread, before drawing: a live source moves what arrived since the last
  // frame (events, frame times) into data(); a recorded one has nothing to do.
  virtual void poll() {}
  // True while the trial is still running on an agent (a LiveSource before its trial closed).
  virtual bool live() const { return false; }
};

// Decodes an encoded ROI frame and runs the line pipeline on it with the trial's parameters;
// nullopt if the bytes do not decode.
std::optional<RoiImage> decode_roi_frame(const std::vector<std::uint8_t>& bytes, std::size_t index, double t_s,
                                         const TrialContext& context);

// Opens trial `id` of the store at `db_path` read-only; throws ConfigError if the store or the trial
// does not exist. Reading continues on a thread; the destructor stops and joins it.
std::unique_ptr<TrialSource> open_recorded(const std::string& db_path, std::int64_t trial_id);

}  // namespace s2d::console
