// The trial runner (trial_run.hpp) in lockstep with the simulator: its clock is simulated time, one
// imposed loop period per iteration (optionally jittered); the camera pipeline runs at the camera's
// frame times and hands its latest result to the next iteration, and the simulator steps in between
// on its own 2 ms clock; the sink keeps only the record. Everything is a function of the world, the parameters and the
// seed: the same inputs give the same record, bit for bit.
#pragma once
#include <cstdint>

#include "agent/trial/sim_world.hpp"
#include "agent/trial/trial_record.hpp"
#include "agent/nav/nav_params.hpp"

namespace s2d::trial {

struct LockstepOptions {
  std::uint64_t seed = 1;
  double max_duration_s = 120.0;  // the trial is stopped (failure "timeout") after this
  double post_roll_s = 1.0;       // keep simulating after EXIT to record the consequences
  bool camera = true;             // run the camera pipeline (needed whenever the route follows a line)
  bool keep_roi_jpeg = false;     // keep JPEG-compressed ROI frames in the record
  int roi_jpeg_quality = 70;
  int roi_keep_every = 1;         // keep every n-th camera frame (1 = all); the pipeline still sees all
};

TrialRecord run_lockstep_trial(const SimWorld& world, const nav::NavParams& params, const LockstepOptions& options,
                               TrialKind kind);

}  // namespace s2d::trial
