#include "agent/robot/sim/sim_backend.hpp"

#include "agent/robot/clock.hpp"
#include "agent/robot/pacer.hpp"
#include "agent/sim/camera/render_camera.hpp"
#include "agent/sim/robot_model.hpp"

namespace s2d::robot {

SimBackend::SimBackend(SimBackendOptions o) : o_(std::move(o)) {
  if (o_.course_file.empty()) o_.course_file = default_course_file();
  if (o_.robot_file.empty()) o_.robot_file = sim::default_robot_file();
  if (!(o_.time_scale > 0.0 && o_.time_scale <= 100.0))
    throw std::invalid_argument("sim backend: time scale must be in (0, 100]");
  world_ = &world_for(o_.idle_course);
  state_ = sim::init_state(world_->sim, seed_);
  start_threads();
}

SimBackend::~SimBackend() {
  stop_threads();
}

const trial::SimWorld& SimBackend::world_for(TrialKind kind) {
  auto& w = worlds_[kind];
  if (!w) w = std::make_unique<trial::SimWorld>(trial::load_sim_world(o_.course_file, to_string(kind), o_.robot_file));
  return *w;
}

void SimBackend::prepare_trial(const TrialSetup& setup) {
  stop_threads();
  world_ = &world_for(setup.kind);  // throws ConfigError if the course file lacks it: nothing was changed yet
  seed_ = setup.seed;
  camera_rows_ = setup.line_pipeline ? line_roi_rows(world_->camera.height_px, *setup.line_pipeline)
                                     : std::pair{0, world_->camera.height_px};
  {
    std::lock_guard lk(sim_m_);
    state_ = sim::init_state(world_->sim, seed_);
    events_.clear();
  }
  intake_.reset();
  start_threads();
  // Return with the streams flowing again, so a trial never starts on a blank snapshot.
  for (int i = 0; i < 500 && intake_.snapshot().rx.lowstate_rx_s < 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
}

void SimBackend::send(const SportCommand& c) {
  std::lock_guard lk(sim_m_);
  sim::send_command(world_->sim, state_, c);
}

bool SimBackend::has_camera() const {
  return world_ && world_->floor != nullptr;
}

std::optional<TruthSample> SimBackend::truth() const {
  std::lock_guard lk(sim_m_);
  return sim::truth(world_->sim, state_);
}

std::vector<TrialEvent> SimBackend::take_events() {
  std::lock_guard lk(sim_m_);
  return std::exchange(events_, {});
}

void SimBackend::start_threads() {
  running_ = true;
  frame_index_ = 0;
  frame_pending_ = false;
  step_thread_ = std::thread([this] { step_thread(); });
  if (has_camera()) render_thread_ = std::thread([this] { render_thread(); });
}

void SimBackend::stop_threads() {
  running_ = false;
  frame_cv_.notify_all();
  if (step_thread_.joinable()) step_thread_.join();
  if (render_thread_.joinable()) render_thread_.join();
}

void SimBackend::step_thread() {
  using namespace std::chrono;
  Pacer pacer(duration_cast<SteadyClock::duration>(duration<double>(sim::kStep_s / o_.time_scale)), kSimResyncAfter,
              SteadyClock::now());
  double last_low = -1, last_sport = -1, last_range = -1;
  const bool camera = has_camera();
  const double frame_period = camera ? world_->camera.frame_period_s() : 0.0;
  while (running_) {
    pacer.wait();  // behind by more than kSimResyncAfter (overloaded): re-based, not stepped in a burst
    RobotSensors sensors;
    bool frame_due = false;
    BodyPose pose;
    double frame_t = 0;
    {
      std::lock_guard lk(sim_m_);
      sim::step(world_->sim, state_, sim::kStep_s);
      if (!state_.events.empty()) {
        events_.insert(events_.end(), state_.events.begin(), state_.events.end());
        state_.events.clear();
      }
      sensors = state_.sensors;
      if (camera && state_.t_s + 1e-12 >= frame_index_ * frame_period) {
        frame_due = true;
        frame_t = state_.t_s;
        pose = {state_.pose.position_m.x, state_.pose.position_m.y, state_.z_m,
                state_.roll_rad,          state_.pitch_rad,         state_.pose.yaw_rad};
        ++frame_index_;
      }
    }
    const double now = steady_now_s();
    if (sensors.lowstate_stamp_s != last_low) {
      last_low = sensors.lowstate_stamp_s;
      intake_.offer_lowstate(sensors, now);
    }
    if (sensors.sport_stamp_s != last_sport) {
      last_sport = sensors.sport_stamp_s;
      intake_.offer_sportstate(sensors, now);
    }
    if (sensors.range_stamp_s != last_range) {
      last_range = sensors.range_stamp_s;
      intake_.offer_range(sensors, now);
    }
    if (frame_due) {
      {
        std::lock_guard lk(frame_m_);
        frame_pending_ = true;  // a frame still rendering is superseded: the camera drops it
        frame_pose_ = pose;
        frame_t_s_ = frame_t;
      }
      frame_cv_.notify_one();
    }
  }
}

void SimBackend::render_thread() {
  std::uint64_t n = 0;
  while (true) {
    BodyPose pose;
    double t = 0;
    {
      std::unique_lock lk(frame_m_);
      frame_cv_.wait(lk, [&] { return frame_pending_ || !running_; });
      if (!running_) return;
      frame_pending_ = false;
      pose = frame_pose_;
      t = frame_t_s_;
    }
    cv::Mat image(world_->camera.height_px, world_->camera.width_px, CV_8UC1, cv::Scalar(0));
    const std::uint64_t frame_seed = (seed_ << 20) ^ n++;
    const auto [r0, r1] =
        camera_rows_.second > camera_rows_.first ? camera_rows_ : std::pair{0, world_->camera.height_px};
    render_camera(world_->camera, *world_->floor, pose, frame_seed, image, r0, r1);
    intake_.offer_camera(std::move(image), steady_now_s(), t);
  }
}

}  // namespace s2d::robot
