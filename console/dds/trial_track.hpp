// Internal to console/dds: one trial being recorded from DDS — its store recorder, the cursors that
// decide what is out of order, its truth clock and when it was last heard of. The checks are plain
// functions of the track and the sample.
#pragma once
#include <chrono>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "console/dds/dds_recorder.hpp"
#include "console/dds/truth_clock.hpp"
#include "db/recorder.hpp"
#include "s2d.h"
#include "shared/trace/trace.hpp"

namespace s2d::console {

using SteadyTime = std::chrono::steady_clock::time_point;

// Why a sample was refused (none = record it).
enum class Refusal { none, non_finite_time, out_of_order, oversized_image, malformed_image };
void count_refusal(HostileCounts& c, Refusal r);

struct PendingTruth {
  std::int64_t stamp_ns = 0;  // simulator wall clock
  TruthSample sample;         // t_s filled once the trial's clock is known
};

// The order of one stream within a trial, by the sender's seq: a new sample, a late one (the network
// delivered a later one first: still recorded) or a repeat / a step back in time (hostile).
struct SeqCursor {
  static constexpr std::int64_t kWindow = 4096;  // how far back a late sample is still recognised
  std::int64_t last_seq = -1;                    // highest seq recorded (-1: none yet)
  double last_t_s = -std::numeric_limits<double>::infinity();  // its trial time, s
  std::int64_t missing = 0;  // seqs below last_seq not received (lost, or not yet)
  std::int64_t late = 0;     // samples recorded after a later one
  std::vector<bool> seen = std::vector<bool>(kWindow, false);  // by seq % kWindow, within the window
};
enum class SeqVerdict { next, late, repeat };
SeqVerdict classify(const SeqCursor& c, std::int64_t seq, double t_s);
void accept(SeqCursor& c, SeqVerdict v, std::int64_t seq, double t_s);  // v is next or late

struct TrialTrack {
  TrialRecording info;
  std::unique_ptr<db::Recorder> store;
  SeqCursor telemetry_order;  // iterations by seq
  SeqCursor frame_order;      // ROI frames by seq
  double last_truth_t_s = -std::numeric_limits<double>::infinity();
  TruthClock clock;                         // trial time of truth stamps
  std::vector<PendingTruth> pending_truth;  // truth that came before the first telemetry
  SteadyTime last_heard;                    // last telemetry, event or status naming this trial
  double silence_s = 1.5;                   // quiet this long -> interrupted, s
  std::optional<SteadyTime> close_at;       // finished/aborted seen: close at this time
  db::TrialStatus close_status = db::TrialStatus::finished;
  std::string close_note;
};

// `order` is set to how the sample stands in its stream when the refusal is none.
Refusal check_telemetry(const TrialTrack& t, const s2d_msg_Telemetry& m, SeqVerdict& order);
Refusal check_frame(const TrialTrack& t, const s2d_msg_RoiImage& m, const DdsRecorderOptions& o,
                    SeqVerdict& order);
bool finite_time(double t_s, std::int64_t stamp_ns);

// The silence after which a trial counts as interrupted: the option, or three loop periods when the
// configured loop rate (config "rate_hz") is slow.
double trial_silence_s(const std::string& config_json, double option_s);

}  // namespace s2d::console
