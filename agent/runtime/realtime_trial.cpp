#include "agent/runtime/realtime_trial.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>

#include "agent/trial/coordinator_results.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/trial/trial_run.hpp"
#include "agent/robot/clock.hpp"
#include "agent/robot/pacer.hpp"
#include "agent/runtime/safety_watch.hpp"
#include "agent/safety/supervisor.hpp"

namespace s2d::runtime {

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

namespace {

// The trial's outputs to the runtime sink, as wire messages.
class WireTrialSink final : public trial::TrialSink {
 public:
  WireTrialSink(RuntimeSink& sink, std::uint64_t trial_uid) : sink_(sink), uid_(trial_uid) {}
  void event(const TrialEvent& e) override { sink_.event(e); }
  void telemetry(const TelemetrySample& ts) override { sink_.telemetry({uid_, seq_++, 0, ts}); }
  void truth(const TruthSample& t) override { sink_.truth({0, t}); }

 private:
  RuntimeSink& sink_;
  std::uint64_t uid_;
  std::uint32_t seq_ = 0;
};

}  // namespace

void RealtimeTrial::control_loop() {
  using namespace std::chrono;
  WireTrialSink sink(sink_, cfg_.trial_uid);
  trial::TrialRun run(cfg_.kind, cfg_.seed, cfg_.params, cfg_.course, {cfg_.max_duration_s, cfg_.post_roll_s},
                     &sink);
  const nav::NavParams& p = run.params();
  run.reserve(static_cast<std::size_t>(std::min(cfg_.max_duration_s, 600.0) * p.loop.rate_hz) + 16);
  safety::SupervisorState sup;
  const double t0 = trial_t0_s_;

  LineMeasurement line;
  std::uint64_t line_seen = 0;
  double prev_s = -1.0;
  std::uint64_t notes = 0;
  // The clock: steady time, each iteration held to the imposed period; an overrun restarts the
  // schedule from now (resync after one period) rather than bunching the next iterations.
  const auto period = duration_cast<robot::SteadyClock::duration>(duration<double>(1.0 / p.loop.rate_hz));
  robot::Pacer pacer(period, period, robot::SteadyClock::now());
  // The abort rule at the robot stream's pace, not the loop's: it sends StopMove itself the moment a
  // limit passes; this loop ends the trial with its reason on waking (the pause ends at the trip).
  SafetyWatch watch(backend_, cfg_.safety, controls_);
  watch.start();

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
      run.event(std::move(e));
    }

    const nav::NavInputs in{t, &snap.sensors, line_fresh ? &line : nullptr, false};
    const nav::CoordinatorOutput out = run.decide(in);

    safety::SupervisorInputs si;
    si.now_s = now_s;
    si.lowstate_rx_s = snap.rx.lowstate_rx_s;
    si.heartbeat_rx_s = controls_.heartbeat_rx_s.load();
    si.estop_latched = controls_.estop.load();
    si.stop_requested = controls_.stop.load();
    if (si.stop_requested) si.stop_by = controls_.stop_by;
    si.desired = out.command;
    safety::SupervisorOutput so;
    if (const auto trip = watch.tripped()) {  // StopMove is out already
      sup.holding = true;
      sup.abort_reason = trip->text;
      sup.in_force = SportCommand{};
      so.abort = trip->text;
      so.abort_cause = trip->cause;
    } else {
      so = safety::supervise(cfg_.safety, sup, si);
      if (so.send) watch.send(*so.send);
    }
    if (so.note && (notes++ < 5 || notes % 100 == 0))
      run.event({t, EventKind::info, fmt::format("command checked: {} ({} so far)", *so.note, notes)});

    std::optional<TruthSample> truth = backend_.truth();
    if (truth) truth->t_s = t;
    run.sample(trial::telemetry_sample(t, run.coordinator(), out, snap.sensors, sup.in_force, period_s), truth);
    upper_state_ = static_cast<std::uint8_t>(run.coordinator().upper);
    {
      std::lock_guard lk(window_m_);
      if (window_start_s_ < 0) window_start_s_ = now_s;
      ++window_.iterations;
      window_.max_period_s = std::max(window_.max_period_s, period_s);
    }

    if (so.abort) {
      abort_reason_ = *so.abort;
      run.abort(t, so.abort_cause);
      break;
    }
    if (run.over(t)) break;
    watch.wait_until(pacer.next(robot::SteadyClock::now()));
  }
  watch.stop();
  backend_.send(SportCommand{});  // the trial is over: the robot holds
  // No camera frame after the trial's end: the summary's camera_frames then counts every ROI sent.
  // (join() finds the camera thread already joined: it joins this loop thread first.)
  camera_running_ = false;
  if (camera_thread_.joinable()) camera_thread_.join();
  record_ = run.finish(static_cast<std::int64_t>(frames_done_.load()));
  done_ = true;
}

}  // namespace s2d::runtime
