// One trial, whatever clock drives it. The lockstep driver (simulated time, the simulator stepped
// in between iterations) and the real-time trial (steady clock held by a Pacer, a robot backend, the
// safety supervisor) differ only in their clock and their sink; everything a trial is made of lives
// here, once: the course's summit turn, the coordinator's step, the event log, the end conditions
// (EXIT + post-roll, a fall, the maximum duration, a supervisor abort) and the record's finalisation
// (events in time order, the failure, the true position at EXIT, lost-line count).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "agent/trial/trial_record.hpp"
#include "agent/nav/coordinator.hpp"
#include "agent/nav/nav_params.hpp"
#include "shared/course/course.hpp"

namespace s2d::trial {

// Where a trial's outputs go as they happen. Lockstep keeps only the record (NullTrialSink); real
// time sends them on (DDS). Called on the loop's thread; implementations must not block.
class TrialSink {
 public:
  virtual ~TrialSink() = default;
  virtual void event(const TrialEvent&) {}
  virtual void telemetry(const TelemetrySample&) {}
  virtual void truth(const TruthSample&) {}
};
class NullTrialSink final : public TrialSink {};

struct TrialLimits {
  double max_duration_s = 120.0;  // then the trial ends, failure "timeout"
  double post_roll_s = 1.0;       // keep running after EXIT (or a fall) to record the consequences
};

class TrialRun {
 public:
  // `sink` must outlive the run (null: the record only).
  TrialRun(TrialKind kind, std::uint64_t seed, const nav::NavParams& params, const Course& course,
           TrialLimits limits, TrialSink* sink = nullptr);

  // The parameters the trial runs with: the given ones with the course's summit turn.
  const nav::NavParams& params() const { return params_; }
  const nav::CoordinatorState& coordinator() const { return cs_; }

  // Room for this many iterations in the record (real time: no reallocation inside the loop).
  void reserve(std::size_t iterations) { rec_.telemetry.reserve(iterations); }

  // One iteration's decision at in.t_s; its events are logged.
  nav::CoordinatorOutput decide(const nav::NavInputs& in);
  // Logs (and sends) one event: the simulator's, the supervisor's, the runner's.
  void event(TrialEvent e);
  // The iteration's telemetry and, in simulation, its ground truth (a fall is read from it).
  void sample(const TelemetrySample& ts, const std::optional<TruthSample>& truth);
  // After the iteration's sample: whether the trial is over (EXIT or a fall, then the post-roll; or
  // the maximum duration).
  bool over(double t_s);
  // The supervisor ended the trial at t_s (cause: estop | stopped | heartbeat_lost | stale_sensor).
  void abort(double t_s, EventReason cause);

  // The finished record (call once, after the last iteration).
  TrialRecord finish(std::int64_t camera_frames);
  const TrialRecord& record() const { return rec_; }

 private:
  nav::NavParams params_;
  const Course& course_;
  TrialLimits limits_;
  TrialSink* sink_;
  NullTrialSink null_sink_;
  nav::CoordinatorState cs_;
  TrialRecord rec_;
  double last_t_s_ = 0.0;
  double exit_t_s_ = -1.0;      // EXIT, a fall or the end of the run
  bool fell_ = false;           // a truth sample showed the robot fallen (sticky: to the post-roll's end)
  bool timed_out_ = false;
  EventReason abort_ = EventReason::none;
  double max_recovery_s_ = 0.0;
};

}  // namespace s2d::trial
