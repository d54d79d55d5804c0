#include "agent/trial/trial_run.hpp"

#include <algorithm>

#include "agent/trial/coordinator_results.hpp"
#include "agent/trial/trial_options.hpp"

namespace s2d::trial {

TrialRun::TrialRun(TrialKind kind, std::uint64_t seed, const nav::NavParams& params, const Course& course,
                   TrialLimits limits, TrialSink* sink)
    : params_(params), course_(course), limits_(limits), sink_(sink ? sink : &null_sink_) {
  if (course.platform) params_.stair.summit_turn_deg = nav::summit_turn_deg(*course.platform);
  rec_.kind = kind;
  rec_.seed = seed;
}

nav::CoordinatorOutput TrialRun::decide(const nav::NavInputs& in) {
  last_t_s_ = in.t_s;
  nav::CoordinatorOutput out = nav::coordinator_step(params_, course_.route, cs_, in);
  for (const auto& e : out.events) event(e);
  max_recovery_s_ = std::max(max_recovery_s_, cs_.line.max_recovery_latency_s);
  return out;
}

void TrialRun::event(TrialEvent e) {
  sink_->event(e);
  rec_.events.push_back(std::move(e));
}

void TrialRun::sample(const TelemetrySample& ts, const std::optional<TruthSample>& truth) {
  rec_.telemetry.push_back(ts);
  sink_->telemetry(ts);
  if (truth) {
    rec_.truth.push_back(*truth);
    sink_->truth(*truth);
    fell_ = fell_ || truth->fall != 0;
  }
}

bool TrialRun::over(double t) {
  if (cs_.upper == UpperState::EXIT && exit_t_s_ < 0) exit_t_s_ = t;
  if (fell_ && exit_t_s_ < 0) {
    exit_t_s_ = t;
    event({t, EventKind::trial_end, "the robot fell: trial stopped", EventMachine::none, 0, 0, EventReason::fall});
  }
  if (exit_t_s_ >= 0 && t - exit_t_s_ >= limits_.post_roll_s) return true;
  if (t >= limits_.max_duration_s && exit_t_s_ < 0) {
    event({t, EventKind::trial_end, "maximum trial duration reached", EventMachine::none, 0, 0,
           EventReason::timeout});
    exit_t_s_ = t;
    timed_out_ = true;
    return true;
  }
  return false;
}

void TrialRun::abort(double t, EventReason cause) {
  abort_ = cause == EventReason::none ? EventReason::supervisor_abort : cause;
  if (exit_t_s_ < 0) exit_t_s_ = t;
}

TrialRecord TrialRun::finish(std::int64_t camera_frames) {
  TrialRecord& r = rec_;
  std::stable_sort(r.events.begin(), r.events.end(),
                   [](const TrialEvent& a, const TrialEvent& b) { return a.t_s < b.t_s; });
  // What ended the trial, most fundamental first: the supervisor, a fall (even one in the post-roll:
  // its consequence), the coordinator's own failure, the clock.
  EventReason failure = EventReason::none;
  if (abort_ != EventReason::none)
    failure = abort_;
  else if (fell_)
    failure = EventReason::fall;
  else if (cs_.failed)
    failure = cs_.failure;
  else if (timed_out_)
    failure = EventReason::timeout;
  r.finished = cs_.finished && !fell_ && abort_ == EventReason::none;
  r.failed = failure != EventReason::none;
  r.failure = failure;
  r.failure_mode = failure_mode_text(failure);
  r.duration_s = exit_t_s_ >= 0 ? exit_t_s_ : last_t_s_;
  record_coordinator_results(cs_, params_, r);
  if (!r.truth.empty()) {
    // The true position at EXIT (the record runs on for the post-roll).
    std::size_t i = r.truth.size() - 1;
    while (i > 0 && r.truth[i].t_s > r.duration_s + 1e-9) --i;
    judge_line_end(course_, {r.truth[i].x_m, r.truth[i].y_m}, r);
  }
  r.lost_line_events = static_cast<int>(std::count_if(
      r.events.begin(), r.events.end(), [](const TrialEvent& e) { return e.kind == EventKind::lost_line; }));
  r.max_recovery_s = max_recovery_s_;
  r.camera_frames = camera_frames;
  return std::move(rec_);
}

}  // namespace s2d::trial
