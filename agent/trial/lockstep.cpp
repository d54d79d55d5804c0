#include "agent/trial/lockstep.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "agent/trial/coordinator_results.hpp"
#include "agent/trial/trial_run.hpp"
#include "agent/sim/camera/render_camera.hpp"

namespace s2d::trial {
namespace {

BodyPose body_pose(const sim::SimState& s) {
  return {s.pose.position_m.x, s.pose.position_m.y, s.z_m, s.roll_rad, s.pitch_rad, s.pose.yaw_rad};
}

// Advances the simulator to time t on its own step, collecting its events.
template <class Log>
void advance(const SimWorld& w, sim::SimState& s, double t, Log& log) {
  while (s.t_s < t - 1e-12) {
    const double dt = std::min(sim::kStep_s, t - s.t_s);
    sim::step(w.sim, s, dt);
    for (const auto& e : s.events) log(e);
    s.events.clear();
  }
}

}  // namespace

TrialRecord run_lockstep_trial(const SimWorld& w, const nav::NavParams& params, const LockstepOptions& o,
                               TrialKind kind) {
  TrialRun run(kind, o.seed, params, w.sim.course, {o.max_duration_s, o.post_roll_s});
  const nav::NavParams& p = run.params();
  sim::SimState s = sim::init_state(w.sim, o.seed);
  sim::Rng loop_rng(o.seed, "loop");
  auto log = [&](const TrialEvent& e) { run.event(e); };

  const bool camera = o.camera && w.floor != nullptr;
  const auto roi = line_roi_rows(w.camera.height_px, p.line_pipeline);
  std::vector<int> sampled_rows;
  line_sample_rows(w.camera.height_px, p.line_pipeline, sampled_rows);
  cv::Mat image;
  LineWorkspace workspace;
  LineMeasurement latest_line;
  bool line_fresh = false;
  double next_frame_t = 0.0;
  std::int64_t frame_index = 0;
  std::vector<RoiFrame> roi_frames;

  // The clock: simulated time, one imposed period (optionally jittered) per iteration.
  const double period = 1.0 / p.loop.rate_hz;
  double t = 0.0, prev_t = 0.0;
  bool first = true;
  while (true) {
    // The camera frames due before this iteration: render, run the pipeline, keep the latest.
    while (camera && next_frame_t <= t + 1e-12) {
      advance(w, s, next_frame_t, log);
      const std::uint64_t frame_seed = (o.seed << 20) ^ static_cast<std::uint64_t>(frame_index);
      // Only the rows the pipeline reads, unless this frame's ROI is kept as an image.
      const bool keep = o.keep_roi_jpeg && frame_index % std::max(1, o.roi_keep_every) == 0;
      if (keep)
        render_camera(w.camera, *w.floor, body_pose(s), frame_seed, image, roi.first, roi.second);
      else
        render_camera_rows(w.camera, *w.floor, body_pose(s), frame_seed, image, sampled_rows);
      latest_line = detect_line(image, p.line_pipeline, workspace);
      line_fresh = true;
      if (keep) {
        RoiFrame f;
        f.t_s = next_frame_t;
        const cv::Mat crop = image.rowRange(roi.first, roi.second);
        f.width_px = crop.cols;
        f.height_px = crop.rows;
        f.encoding = "jpeg";
        cv::imencode(".jpg", crop, f.bytes, {cv::IMWRITE_JPEG_QUALITY, o.roi_jpeg_quality});
        roi_frames.push_back(std::move(f));
      }
      ++frame_index;
      next_frame_t = frame_index / w.camera.rate_hz;
    }
    advance(w, s, t, log);

    const RobotSensors& sensors = s.sensors;
    nav::NavInputs in{t, &sensors, line_fresh ? &latest_line : nullptr, false};
    line_fresh = false;
    const nav::CoordinatorOutput out = run.decide(in);
    sim::send_command(w.sim, s, out.command);
    run.sample(telemetry_sample(t, run.coordinator(), out, sensors, out.command, first ? 0.0 : t - prev_t),
               sim::truth(w.sim, s));
    first = false;
    if (run.over(t)) break;
    prev_t = t;
    const double jitter =
        p.loop.jitter_fraction > 0 ? loop_rng.uniform(-1.0, 1.0) * p.loop.jitter_fraction : 0.0;
    t += period * (1.0 + jitter);
  }
  TrialRecord rec = run.finish(frame_index);
  rec.roi_frames = std::move(roi_frames);
  return rec;
}

}  // namespace s2d::trial
