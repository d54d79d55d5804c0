#include "agent/loop/lockstep.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "agent/loop/coordinator_results.hpp"
#include "agent/nav/coordinator.hpp"
#include "agent/sim/camera/render_camera.hpp"

namespace s2d::loop {
namespace {

BodyPose body_pose(const sim::SimState& s) {
  return {s.pose.position_m.x, s.pose.position_m.y, s.z_m, s.roll_rad, s.pitch_rad, s.pose.yaw_rad};
}

// Advances the simulator to time t on its own step, collecting its events.
void advance(const SimWorld& w, sim::SimState& s, double t, std::vector<TrialEvent>& events) {
  while (s.t_s < t - 1e-12) {
    const double dt = std::min(sim::kStep_s, t - s.t_s);
    sim::step(w.sim, s, dt);
    if (!s.events.empty()) {
      events.insert(events.end(), s.events.begin(), s.events.end());
      s.events.clear();
    }
  }
}

}  // namespace

TrialRecord run_lockstep_trial(const SimWorld& w, const nav::NavParams& params, const LockstepOptions& o,
                               const std::string& kind) {
  TrialRecord rec;
  rec.kind = kind;
  rec.seed = o.seed;
  sim::SimState s = sim::init_state(w.sim, o.seed);
  sim::Rng loop_rng(o.seed, "loop");

  nav::NavParams p = params;
  if (w.sim.course.platform) p.stair.summit_turn_deg = nav::summit_turn_deg(*w.sim.course.platform);
  nav::CoordinatorState cs;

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

  const double period = 1.0 / p.loop.rate_hz;
  double t = 0.0, prev_t = 0.0;
  double exit_t = -1.0;
  double max_recovery = 0.0;
  bool first = true;
  while (true) {
    // The camera frames due before this iteration: render, run the pipeline, keep the latest.
    while (camera && next_frame_t <= t + 1e-12) {
      advance(w, s, next_frame_t, rec.events);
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
        rec.roi_frames.push_back(std::move(f));
      }
      ++frame_index;
      next_frame_t = frame_index / w.camera.rate_hz;
    }
    advance(w, s, t, rec.events);

    const RobotSensors& sensors = s.sensors;
    nav::NavInputs in{t, &sensors, line_fresh ? &latest_line : nullptr, false};
    line_fresh = false;
    const nav::CoordinatorOutput out = nav::coordinator_step(p, w.sim.course.route, cs, in);
    rec.events.insert(rec.events.end(), out.events.begin(), out.events.end());
    sim::send_command(w.sim, s, out.command);
    max_recovery = std::max(max_recovery, cs.line.max_recovery_latency_s);

    const TelemetrySample ts =
        telemetry_sample(t, cs, out, sensors, out.command, first ? 0.0 : t - prev_t);
    rec.telemetry.push_back(ts);
    rec.truth.push_back(sim::truth(w.sim, s));
    first = false;

    if (cs.upper == UpperState::EXIT && exit_t < 0) exit_t = t;
    if (s.fallen && exit_t < 0) {
      exit_t = t;
      rec.events.push_back({t, "aborted", "the robot fell: trial stopped"});
    }
    if (exit_t >= 0 && t - exit_t >= o.post_roll_s) break;
    if (t >= o.max_duration_s && exit_t < 0) {
      rec.events.push_back({t, "aborted", "maximum trial duration reached"});
      exit_t = t;
      rec.failure_mode = "timeout";
      break;
    }
    prev_t = t;
    const double jitter =
        p.loop.jitter_fraction > 0 ? loop_rng.uniform(-1.0, 1.0) * p.loop.jitter_fraction : 0.0;
    t += period * (1.0 + jitter);
  }
  std::stable_sort(rec.events.begin(), rec.events.end(),
                   [](const TrialEvent& a, const TrialEvent& b) { return a.t_s < b.t_s; });
  rec.finished = cs.finished && !s.fallen;
  rec.failed = cs.failed || s.fallen || rec.failure_mode == "timeout";
  if (s.fallen)
    rec.failure_mode = "fall";
  else if (cs.failed)
    rec.failure_mode = cs.failure_mode;
  rec.duration_s = exit_t >= 0 ? exit_t : t;
  record_coordinator_results(cs, p, rec);
  if (!rec.truth.empty()) {
    // The true position at EXIT (the record runs on for the post-roll).
    std::size_t i = rec.truth.size() - 1;
    while (i > 0 && rec.truth[i].t_s > rec.duration_s + 1e-9) --i;
    judge_line_end(w.sim.course, {rec.truth[i].x_m, rec.truth[i].y_m}, rec);
  }
  rec.lost_line_events = static_cast<int>(std::count_if(
      rec.events.begin(), rec.events.end(), [](const TrialEvent& e) { return e.kind == "lost_line"; }));
  rec.max_recovery_s = max_recovery;
  rec.camera_frames = frame_index;
  return rec;
}

}  // namespace s2d::loop
