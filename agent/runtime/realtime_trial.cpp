#include "agent/runtime/realtime_trial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "agent/loop/coordinator_results.hpp"
#include "agent/nav/coordinator.hpp"
#include "agent/robot/clock.hpp"
#include "agent/safety/supervisor.hpp"

namespace s2d::runtime {
namespace {

// The failure_mode tag of a supervisor abort (the full reason travels in the event's detail).
std::string abort_tag(const std::string& reason) {
  if (reason.rfind("e-stop", 0) == 0) return "estop";
  if (reason.rfind("stopped by", 0) == 0) return "stopped";
  if (reason.rfind("heartbeat lost", 0) == 0) return "heartbeat_lost";
  if (reason.rfind("stale sensor", 0) == 0) return "stale_sensor";
  return "aborted";
}


}  // namespace

RealtimeTrial::RealtimeTrial(robot::RobotBackend& backend, RealtimeTrialConfig config, RuntimeSink& sink,
                             ControlInputs& controls)
    : backend_(backend), cfg_(std::move(config)), sink_(sink), controls_(controls) {
  if (!(cfg_.params.loop.rate_hz > 0)) throw std::invalid_argument("loop rate must be > 0");
  record_.kind = cfg_.kind;
  record_.seed = cfg_.seed;
}

RealtimeTrial::~RealtimeTrial() {
  if (loop_thread_.joinable()) {
    controls_.stop_by = "agent shutdown";
    controls_.stop = true;
  }
  join();
}

void RealtimeTrial::start() {
  trial_t0_s_ = robot::steady_now_s();
  const bool camera = cfg_.camera && backend_.has_camera();
  if (camera) {
    camera_running_ = true;
    camera_thread_ = std::thread([this] { camera_loop(); });
  }
  loop_thread_ = std::thread([this] { control_loop(); });
}

void RealtimeTrial::join() {
  if (loop_thread_.joinable()) loop_thread_.join();
  camera_running_ = false;
  if (camera_thread_.joinable()) camera_thread_.join();
}

LoopWindow RealtimeTrial::take_window() {
  std::lock_guard lk(window_m_);
  LoopWindow w = window_;
  const double now = robot::steady_now_s();
  w.seconds = window_start_s_ < 0 ? 0.0 : now - window_start_s_;
  window_ = LoopWindow{};
  window_start_s_ = now;
  return w;
}

void RealtimeTrial::camera_loop() {
  const auto& lp = cfg_.params.line_pipeline;
  LineWorkspace ws;
  robot::CameraFrame frame;
  std::uint64_t last_seq = 0;
  std::uint32_t roi_seq = 0;
  std::vector<std::uint8_t> jpeg;
  while (camera_running_) {
    if (!backend_.wait_camera(last_seq, 50, frame)) continue;
    last_seq = frame.seq;
    LineMeasurement m;
    try {
      m = detect_line(frame.gray, lp, ws);
    } catch (const std::exception&) {
      continue;  // the intake only passes 8-bit grey images of sane size; nothing else to do
    }
    {
      std::lock_guard lk(line_m_);
      line_latest_ = m;
      ++line_seq_;
    }
    ++frames_done_;
    if (!cfg_.publish_roi) continue;
    const auto [r0, r1] = line_roi_rows(frame.gray.rows, lp);
    const cv::Mat crop = frame.gray.rowRange(r0, r1);
    jpeg.clear();
    cv::imencode(".jpg", crop, jpeg, {cv::IMWRITE_JPEG_QUALITY, cfg_.roi_jpeg_quality});
    msg::RoiImageWire w;
    w.trial_uid = cfg_.trial_uid;
    w.seq = roi_seq++;
    w.stamp_ns = 0;  // the sink stamps it when it publishes
    w.t_s = frame.rx_s - trial_t0_s_;
    w.width_px = crop.cols;
    w.height_px = crop.rows;
    w.encoding = "jpeg";
    w.data.swap(jpeg);
    sink_.roi(w);
    jpeg.swap(w.data);
  }
}

void RealtimeTrial::control_loop() {
  using namespace std::chrono;
  nav::NavParams p = cfg_.params;
  if (cfg_.course.platform) p.stair.summit_turn_deg = nav::summit_turn_deg(*cfg_.course.platform);
  nav::CoordinatorState cs;
  safety::SupervisorState sup;
  const auto period = duration_cast<robot::SteadyClock::duration>(duration<double>(1.0 / p.loop.rate_hz));
  const double t0 = trial_t0_s_;
  record_.telemetry.reserve(static_cast<std::size_t>(std::min(cfg_.max_duration_s, 600.0) * p.loop.rate_hz) +
                            16);

  LineMeasurement line;
  std::uint64_t line_seen = 0;
  double prev_s = -1.0, exit_t = -1.0, max_recovery = 0.0;
  std::uint32_t seq = 0;
  std::uint64_t notes = 0;
  auto next = robot::SteadyClock::now();
  std::string failure;

  auto emit = [&](TrialEvent e) {
    sink_.event(e);
    record_.events.push_back(std::move(e));
  };

  while (true) {
    const auto now_tp = robot::SteadyClock::now();
    const double now_s = robot::to_agent_s(now_tp);
    const double t = now_s - t0;
    const double period_s = prev_s < 0 ? 0.0 : now_s - prev_s;
    prev_s = now_s;

    const robot::SensorSnapshot snap = backend_.snapshot();
    bool line_fresh = false;
    {
      std::lock_guard lk(line_m_);
      if (line_seq_ != line_seen) {
        line_seen = line_seq_;
        line = line_latest_;
        line_fresh = true;
      }
    }
    for (auto& e : backend_.take_events()) {
      e.t_s = t;  // the simulator's clock is not the trial's
      emit(std::move(e));
    }

    const nav::NavInputs in{t, &snap.sensors, line_fresh ? &line : nullptr, false};
    const nav::CoordinatorOutput out = nav::coordinator_step(p, cfg_.course.route, cs, in);
    for (const auto& e : out.events) emit(e);
    max_recovery = std::max(max_recovery, cs.line.max_recovery_latency_s);

    safety::SupervisorInputs si;
    si.now_s = now_s;
    si.lowstate_rx_s = snap.rx.lowstate_rx_s;
    si.heartbeat_rx_s = controls_.heartbeat_rx_s.load();
    si.estop_latched = controls_.estop.load();
    si.stop_requested = controls_.stop.load();
    if (si.stop_requested) si.stop_by = controls_.stop_by;
    si.desired = out.command;
    const safety::SupervisorOutput so = safety::supervise(cfg_.safety, sup, si);
    if (so.send) backend_.send(*so.send);
    if (so.note && (notes++ < 5 || notes % 100 == 0))
      emit({t, "info", fmt::format("command checked: {} ({} so far)", *so.note, notes)});

    const TelemetrySample ts = loop::telemetry_sample(t, cs, out, snap.sensors, sup.in_force, period_s);
    record_.telemetry.push_back(ts);
    sink_.telemetry({cfg_.trial_uid, seq++, 0, ts});
    if (auto truth = backend_.truth()) {
      truth->t_s = t;
      record_.truth.push_back(*truth);
      sink_.truth({0, *truth});
      if (truth->fall && exit_t < 0) {
        exit_t = t;
        failure = "fall";
        emit({t, "info", "the robot fell: trial ended"});
      }
    }
    upper_state_ = static_cast<std::uint8_t>(cs.upper);
    {
      std::lock_guard lk(window_m_);
      if (window_start_s_ < 0) window_start_s_ = now_s;
      ++window_.iterations;
      window_.max_period_s = std::max(window_.max_period_s, period_s);
    }

    if (so.abort) {
      abort_reason_ = *so.abort;
      failure = abort_tag(*so.abort);
      if (exit_t < 0) exit_t = t;
      break;
    }
    if (cs.upper == UpperState::EXIT && exit_t < 0) exit_t = t;
    if (exit_t >= 0 && t - exit_t >= cfg_.post_roll_s) break;
    if (t >= cfg_.max_duration_s && exit_t < 0) {
      emit({t, "info", "maximum trial duration reached"});
      exit_t = t;
      failure = "timeout";
      break;
    }
    next += period;
    // An overrun never makes later iterations bunch up: the schedule restarts from now.
    const auto after = robot::SteadyClock::now();
    if (next < after - period) next = after;
    std::this_thread::sleep_until(next);
  }
  backend_.send(SportCommand{});  // the trial is over: the robot holds
  // No camera frame after the trial's end: the summary's camera_frames then counts every ROI sent.
  // (join() finds the camera thread already joined: it joins this loop thread first.)
  camera_running_ = false;
  if (camera_thread_.joinable()) camera_thread_.join();

  loop::TrialRecord& r = record_;
  std::stable_sort(r.events.begin(), r.events.end(),
                   [](const TrialEvent& a, const TrialEvent& b) { return a.t_s < b.t_s; });
  const bool fell = failure == "fall";
  r.finished = cs.finished && !fell && abort_reason_.empty();
  r.failed = cs.failed || !failure.empty();
  r.failure_mode = !failure.empty() ? failure : (cs.failed ? cs.failure_mode : "");
  r.duration_s = exit_t >= 0 ? exit_t : (r.telemetry.empty() ? 0.0 : r.telemetry.back().t_s);
  loop::record_coordinator_results(cs, p, r);
  if (!r.truth.empty()) {
    // The true position at EXIT (the record runs on for the post-roll), as the lockstep driver does.
    std::size_t i = r.truth.size() - 1;
    while (i > 0 && r.truth[i].t_s > r.duration_s + 1e-9) --i;
    loop::judge_line_end(cfg_.course, {r.truth[i].x_m, r.truth[i].y_m}, r);
  }
  r.lost_line_events = static_cast<int>(std::count_if(
      r.events.begin(), r.events.end(), [](const TrialEvent& e) { return e.kind == "lost_line"; }));
  r.max_recovery_s = max_recovery;
  r.camera_frames = static_cast<std::int64_t>(frames_done_.load());
  done_ = true;
}

}  // namespace s2d::runtime
