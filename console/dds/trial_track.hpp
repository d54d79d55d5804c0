// Internal to console/dds: one trial being recorded from DDS — its store recorder, the cursors that
// decide what is out of order, its truth clock and when it was last heard of — and the samples held
// for a trial whose `started` has not been taken yet. The checks and the recording of a sample into
// a trial are plain functions of the track and the sample.
#pragma once
#include <chrono>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "console/dds/dds_recorder.hpp"
#include "console/dds/truth_clock.hpp"
#include "db/recording/recorder.hpp"
#include "s2d.h"
#include "shared/msg/s2d_convert.hpp"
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
  RecorderTap* tap = nullptr;  // the live view's copy of what the store is given
};

// A trial event copied out of the DDS loan.
struct EventMsg {
  std::uint64_t trial_uid = 0;
  std::int64_t stamp_ns = 0;  // sender's wall clock, ns
  double t_s = 0.0;           // trial time, s
  std::string kind;
  std::string detail;
  std::string json;  // started: configuration; finished/aborted: summary
};

// The agent's status copied out of the DDS loan.
struct StatusMsg {
  std::uint64_t trial_uid = 0;  // the trial it runs (0: none)
  std::string version;
  std::string backend;
  std::string trial_kind;
};

bool is_end(const std::string& event_kind);  // finished | aborted

// Copies out of the loan, or nullopt with the reason counted (non-finite time, invalid field).
std::optional<EventMsg> copy_event(const s2d_msg_TrialEvent& m, HostileCounts& refused);
std::optional<StatusMsg> copy_status(const s2d_msg_AgentStatus& m, HostileCounts& refused);

// The store's description of the trial a `started` opens (kind, seed, course, configuration), or
// nullopt with `why` when its JSON names no kind. `simulation` says a truth publisher or the agent's
// sim backend was seen (the JSON's "backend": "sim" says so too).
std::optional<db::TrialSpec> trial_spec(const EventMsg& started, bool simulation,
                                        const std::string& agent_version, std::string& why);

// The event a trial joined mid-way opens with (its `started` is gone from the agent's history): its
// configuration is only the kind the agent's status names.
EventMsg joined_mid_trial(std::uint64_t uid, const std::string& kind, double t_s);

// An event of an open trial into its store; an end (summary appended to the detail) arms the close
// after grace_s.
void record_event(TrialTrack& t, const EventMsg& e, SteadyTime now, double grace_s);

// Whether a trial is to be closed now: its end's grace is over, the agent has been silent too long,
// or every writer of the agent is gone.
struct CloseReason {
  db::TrialStatus status = db::TrialStatus::interrupted;
  std::string note;
};
std::optional<CloseReason> close_reason(const TrialTrack& t, SteadyTime now, bool writers_gone);

// Checks that need no trial (made when the sample is taken, before it is copied or held).
Refusal check_telemetry(const s2d_msg_Telemetry& m);
Refusal check_frame(const s2d_msg_RoiImage& m, const DdsRecorderOptions& o);
bool finite_time(double t_s, std::int64_t stamp_ns);

// Into the trial's store, after the order check (a repeat is counted in st.hostile.out_of_order).
// Telemetry also advances the truth clock and records the truth that waited for it.
void record_telemetry(TrialTrack& t, const msg::TelemetryWire& w, DdsRecorderStats& st);
void record_frame(TrialTrack& t, msg::RoiImageWire w, DdsRecorderStats& st);
void record_truth(TrialTrack& t, PendingTruth p, DdsRecorderStats& st);

// The silence after which a trial counts as interrupted: the option, or three loop periods when the
// configured loop rate (config "rate_hz") is slow.
double trial_silence_s(const std::string& config_json, double option_s);

// A stream sample copied out of its DDS loan (the loaned sample itself is returned at once).
using StreamSample = std::variant<msg::TelemetryWire, msg::RoiImageWire>;

// Stream samples of trials whose `started` has not been taken yet, per trial uid, in arrival order,
// and truth (no trial uid) taken while no trial is open. Events travel on a reliable topic and the
// streams best-effort, so nothing orders the two: a trial's first iterations can come before its
// `started`. Bounded by DdsRecorderOptions (hold_s, max_held_per_trial, max_held_bytes),
// kMaxHeldTrials uids at once and kMaxHeldTruth truth samples.
class SampleHold {
 public:
  static constexpr std::size_t kMaxHeldTrials = 16;
  static constexpr std::size_t kMaxHeldTruth = 512;  // hold_s bounds it first at 50 Hz
  SampleHold(double hold_s, std::size_t max_per_trial, std::size_t max_bytes);

  struct Dropped {
    std::int64_t streams = 0;  // telemetry and ROI samples
    std::int64_t truth = 0;
  };
  // False if holding it would pass a bound (the sample is not held).
  bool hold(std::uint64_t uid, StreamSample s, SteadyTime now);
  // False if the truth hold was full: its oldest sample made room and is dropped.
  bool hold_truth(PendingTruth p, SteadyTime now);
  // The uid's samples (or the truth) in arrival order, those taken within hold_s of `now`;
  // `expired` counts the older ones, dropped.
  std::vector<StreamSample> release(std::uint64_t uid, SteadyTime now, std::int64_t& expired);
  std::vector<PendingTruth> release_truth(SteadyTime now, std::int64_t& expired);
  Dropped expire(SteadyTime now);  // drops every sample taken more than hold_s before `now`
  Dropped clear();                 // drops all
  std::vector<std::uint64_t> uids() const;
  // Trial time of the uid's first held sample (0 if none).
  double first_t_s(std::uint64_t uid) const;

 private:
  struct Held {
    SteadyTime taken;   // when it was taken from DDS
    std::size_t bytes;  // image bytes (0 for telemetry)
    StreamSample sample;
  };
  SteadyTime::duration hold_;
  std::size_t max_per_trial_;
  std::size_t max_bytes_;
  std::size_t bytes_ = 0;  // image bytes held, all uids
  std::map<std::uint64_t, std::deque<Held>> by_uid_;
  std::deque<std::pair<SteadyTime, PendingTruth>> truth_;
};

}  // namespace s2d::console
