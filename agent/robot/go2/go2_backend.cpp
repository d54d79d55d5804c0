#include "agent/robot/go2/go2_backend.hpp"

#include <fmt/format.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <thread>

#include "agent/robot/clock.hpp"
#include "agent/robot/sensor_intake.hpp"
#include "ros2_types.h"
#include "s2d.h"
#include "shared/dds/topics.hpp"
#include "shared/go2/go2_api.hpp"
#include "shared/go2/go2_state.hpp"
#include "shared/msg/s2d_convert.hpp"
#include "unitree_api.h"
#include "unitree_go.h"

namespace s2d::robot {
namespace {

namespace t = dds::topics;
using safety::Stream;

// The publisher's stamp when it set one, else the receive time (a robot that leaves stamps at 0 still
// gives fresh, ordered stamps).
double stamp_or(double publisher_s, double rx_s) {
  return publisher_s > 0 ? publisher_s : rx_s;
}

class Go2Backend final : public RobotBackend {
 public:
  explicit Go2Backend(const Go2BackendOptions& o)
      : o_(o),
        pp_(o.domain),
        low_(pp_, unitree_go_msg_dds__LowState__desc, t::kLowState, t::robot_state_qos()),
        sport_(pp_, unitree_go_msg_dds__SportModeState__desc, t::kSportModeState, t::robot_state_qos()),
        range_(pp_, geometry_msgs_msg_dds__PointStamped__desc, t::kRangeInfo, t::robot_state_qos()),
        sport_resp_(pp_, unitree_api_msg_dds__Response__desc, t::kSportResponse, dds::best_effort(32)),
        video_resp_(pp_, unitree_api_msg_dds__Response__desc, t::kVideoResponse, dds::best_effort(4)),
        truth_(pp_, s2d_msg_SimTruth_desc, t::kSimTruth, t::sim_truth_qos()),
        sport_req_(pp_, unitree_api_msg_dds__Request__desc, t::kSportRequest, t::sport_request_qos()),
        video_req_(pp_, unitree_api_msg_dds__Request__desc, t::kVideoRequest, t::sport_request_qos()),
        next_id_(static_cast<std::int64_t>(SteadyClock::now().time_since_epoch().count())) {
    running_ = true;
    reader_thread_ = std::thread([this] { read_loop(); });
    camera_thread_ = std::thread([this] { o_.camera.empty() ? videohub_loop() : capture_loop(); });
  }

  ~Go2Backend() override {
    running_ = false;
    video_cv_.notify_all();
    if (reader_thread_.joinable()) reader_thread_.join();
    if (camera_thread_.joinable()) camera_thread_.join();
  }

  std::string name() const override { return "go2"; }
  void prepare_trial(const TrialSetup&) override {}  // a real robot is where it is
  SensorSnapshot snapshot() const override { return intake_.snapshot(); }
  bool has_camera() const override { return true; }
  bool wait_camera(std::uint64_t after_seq, int timeout_ms, CameraFrame& out) override {
    return intake_.wait_camera(after_seq, timeout_ms, out);
  }
  std::uint64_t command_errors() const override { return command_errors_; }

  void send(const SportCommand& c) override {
    go2::Request req;
    try {
      req = go2::sport_request(next_id_++, c);
    } catch (const std::invalid_argument&) {
      return;  // never put a non-finite velocity on the wire (the supervisor already replaced it)
    }
    unitree_api_msg_dds__Request_ m{};
    go2::to_wire(req, m);
    sport_req_.write(m);
  }

  std::optional<TruthSample> truth() const override {
    std::lock_guard lk(truth_m_);
    if (truth_rx_s_ < 0 || steady_now_s() - truth_rx_s_ > 0.5) return std::nullopt;
    return truth_latest_;
  }

 private:
  void read_loop() {
    dds::Entity ws(dds::check(dds_create_waitset(pp_.get()), "dds_create_waitset"));
    std::vector<dds::Entity> conds;
    for (dds_entity_t r :
         {low_.get(), sport_.get(), range_.get(), sport_resp_.get(), video_resp_.get(), truth_.get()}) {
      conds.emplace_back(dds::check(dds_create_readcondition(r, DDS_ANY_STATE), "dds_create_readcondition"));
      dds::check(dds_waitset_attach(ws.get(), conds.back().get(), 0), "dds_waitset_attach");
    }
    dds_attach_t xs[8];
    while (running_) {
      dds_waitset_wait(ws.get(), xs, 8, DDS_MSECS(20));
      take_all();
    }
    for (auto& c : conds) dds_waitset_detach(ws.get(), c.get());
  }

  void take_all() {
    low_.take([&](const unitree_go_msg_dds__LowState_& m, const dds_sample_info_t&) {
      const double rx = steady_now_s();
      if (auto p = go2::low_state_problem(m); !p.empty()) return intake_.count_hostile(Stream::lowstate, p);
      RobotSensors s;
      go2::read_low_state(m, stamp_or(m.tick * 1e-3, rx), s);
      s.t_s = rx;
      intake_.offer_lowstate(s, rx);
    });
    sport_.take([&](const unitree_go_msg_dds__SportModeState_& m, const dds_sample_info_t&) {
      const double rx = steady_now_s();
      if (auto p = go2::sport_mode_state_problem(m); !p.empty())
        return intake_.count_hostile(Stream::sportstate, p);
      RobotSensors s;
      go2::read_sport_mode_state(m, stamp_or(go2::time_spec_s(m.stamp), rx), s);
      intake_.offer_sportstate(s, rx);
    });
    range_.take([&](const geometry_msgs_msg_dds__PointStamped_& m, const dds_sample_info_t&) {
      const double rx = steady_now_s();
      if (auto p = go2::range_info_problem(m); !p.empty()) return intake_.count_hostile(Stream::range, p);
      RobotSensors s;
      const double stamp = m.header.stamp.sec + m.header.stamp.nanosec * 1e-9;
      go2::read_range_info(m, stamp_or(stamp, rx), s);
      intake_.offer_range(s, rx);
    });
    sport_resp_.take([&](const unitree_api_msg_dds__Response_& m, const dds_sample_info_t&) {
      if (m.header.status.code != go2::status_code::kOk) ++command_errors_;
    });
    video_resp_.take([&](const unitree_api_msg_dds__Response_& m, const dds_sample_info_t&) {
      if (m.header.identity.api_id != go2::videohub_api::kGetImageSample) return;
      std::lock_guard lk(video_m_);
      if (m.header.identity.id != video_wanted_id_) return;  // an answer to someone else, or too late
      if (m.header.status.code != go2::status_code::kOk) {
        video_error_ = fmt::format("videohub status {}", m.header.status.code);
      } else if (auto why =
                     safety::check_image_bytes(intake_.limits(), static_cast<long>(m.binary._length))) {
        video_error_ = *why;
      } else {
        video_jpeg_.assign(m.binary._buffer, m.binary._buffer + m.binary._length);
        video_error_.clear();
      }
      video_have_ = true;
      video_cv_.notify_all();
    });
    truth_.take([&](const s2d_msg_SimTruth& m, const dds_sample_info_t&) {
      try {
        const auto w = msg::from_msg(m);
        std::lock_guard lk(truth_m_);
        truth_latest_ = w.sample;
        truth_rx_s_ = steady_now_s();
      } catch (const msg::WireError&) {
      }
    });
  }

  void offer_jpeg(const std::vector<std::uint8_t>& jpeg, double rx) {
    cv::Mat gray = cv::imdecode(jpeg, cv::IMREAD_GRAYSCALE);
    if (gray.empty()) return intake_.count_hostile(Stream::camera, "camera image does not decode as JPEG");
    intake_.offer_camera(std::move(gray), rx, -1.0);
  }

  // One GetImageSample request at a time at the camera rate; a late reply is dropped.
  void videohub_loop() {
    const auto period = std::chrono::duration_cast<SteadyClock::duration>(
        std::chrono::duration<double>(1.0 / o_.camera_rate_hz));
    auto next = SteadyClock::now();
    while (running_) {
      const std::int64_t id = next_id_++;
      {
        std::lock_guard lk(video_m_);
        video_wanted_id_ = id;
        video_have_ = false;
      }
      const go2::Request req = go2::videohub_image_request(id);
      unitree_api_msg_dds__Request_ m{};
      go2::to_wire(req, m);
      video_req_.write(m);
      std::vector<std::uint8_t> jpeg;
      bool ok = false;
      {
        std::unique_lock lk(video_m_);
        if (video_cv_.wait_for(lk, std::chrono::milliseconds(o_.videohub_timeout_ms),
                               [&] { return video_have_ || !running_; }) &&
            video_have_) {
          if (video_error_.empty()) {
            jpeg.swap(video_jpeg_);
            ok = true;
          } else {
            intake_.count_hostile(Stream::camera, video_error_);
          }
        }
      }
      if (ok) offer_jpeg(jpeg, steady_now_s());
      next += period;
      if (next < SteadyClock::now()) next = SteadyClock::now();
      std::this_thread::sleep_until(next);
    }
  }

  void capture_loop() {
    cv::VideoCapture cap;
    const bool numeric = !o_.camera.empty() && o_.camera.find_first_not_of("0123456789") == std::string::npos;
    if (numeric)
      cap.open(std::stoi(o_.camera));
    else
      cap.open(o_.camera, o_.camera.find('!') != std::string::npos ? cv::CAP_GSTREAMER : cv::CAP_ANY);
    if (!cap.isOpened()) {
      const std::string why = fmt::format("--camera {}: cannot open (no camera images this run)", o_.camera);
      intake_.count_hostile(Stream::camera, why);
      fmt::print(stderr, "s2d-agent: {}\n", why);
      return;
    }
    cv::Mat frame, gray;
    while (running_) {
      if (!cap.read(frame) || frame.empty()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      if (frame.channels() == 1)
        gray = frame.clone();
      else
        cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
      intake_.offer_camera(std::move(gray), steady_now_s(), -1.0);
      gray = cv::Mat();
    }
  }

  Go2BackendOptions o_;
  dds::Participant pp_;
  dds::Reader<unitree_go_msg_dds__LowState_> low_;
  dds::Reader<unitree_go_msg_dds__SportModeState_> sport_;
  dds::Reader<geometry_msgs_msg_dds__PointStamped_> range_;
  dds::Reader<unitree_api_msg_dds__Response_> sport_resp_;
  dds::Reader<unitree_api_msg_dds__Response_> video_resp_;
  dds::Reader<s2d_msg_SimTruth> truth_;
  dds::Writer<unitree_api_msg_dds__Request_> sport_req_;
  dds::Writer<unitree_api_msg_dds__Request_> video_req_;
  std::atomic<std::int64_t> next_id_;
  SensorIntake intake_;
  std::atomic<bool> running_{false};
  std::thread reader_thread_, camera_thread_;
  std::atomic<std::uint64_t> command_errors_{0};

  std::mutex video_m_;
  std::condition_variable video_cv_;
  std::int64_t video_wanted_id_ = 0;
  bool video_have_ = false;
  std::vector<std::uint8_t> video_jpeg_;
  std::string video_error_;

  mutable std::mutex truth_m_;
  TruthSample truth_latest_;
  double truth_rx_s_ = -1.0;
};

}  // namespace

std::unique_ptr<RobotBackend> make_go2_backend(const Go2BackendOptions& o) {
  return std::make_unique<Go2Backend>(o);
}

}  // namespace s2d::robot
