#include "agent/sim_dds/sim_node.hpp"

#include <fmt/format.h>
#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>
#include "agent/robot/pacer.hpp"
#include "agent/sim/sim.hpp"
#include "agent/sim_dds/camera_service.hpp"
#include "agent/sim_dds/faults.hpp"
#include "ros2_types.h"
#include "s2d.h"

#include "shared/core/json_reader.hpp"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"
#include "shared/go2/go2_api.hpp"
#include "unitree_go.h"

namespace s2d::sim_dds {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kTruthEverySteps = 10;  // 2 ms steps: rt/s2d/sim/truth at 50 Hz

BodyPose body_pose(const sim::SimState& s) {
  return {s.pose.position_m.x, s.pose.position_m.y, s.z_m, s.roll_rad, s.pitch_rad, s.pose.yaw_rad};
}

s2d_msg_SimTruth to_sim_truth(TruthSample t, double sim_t_s) {
  t.t_s = sim_t_s;
  return msg::to_msg(msg::TruthWire{dds::wall_clock_ns(), t});
}

// A topic's writer with its freeze buffer: the last sample published before the freeze.
template <class T>
struct Stream {
  dds::Writer<T> writer;
  SimTopic topic;
  T frozen{};
  bool have_frozen = false;
  std::uint64_t published = 0;

  // Publishes `fresh` (or the frozen copy), unless the topic is dropped now.
  void publish(const SimDdsOptions& o, double t_s, const T& fresh) {
    const T* out = &fresh;
    if (is_frozen(o, topic, t_s) && have_frozen) {
      out = &frozen;
    } else {
      frozen = fresh;  // shallow: only the range header's static frame id is a pointer
      have_frozen = true;
    }
    if (is_dropped(o, topic, t_s)) return;
    if (writer.write(*out)) ++published;
  }
};

class SimNode {
 public:
  SimNode(const SimDdsOptions& o)
      : o_(o),
        model_(sim::load_sim_model(o.course_file, to_string(o.course), o.robot_file)),
        pp_(o.domain),
        lowstate_{
            {pp_, unitree_go_msg_dds__LowState__desc, dds::topics::kLowState, dds::topics::robot_state_qos()},
            SimTopic::lowstate},
        sport_{{pp_, unitree_go_msg_dds__SportModeState__desc, dds::topics::kSportModeState,
                dds::topics::robot_state_qos()},
               SimTopic::sportmodestate},
        range_{{pp_, geometry_msgs_msg_dds__PointStamped__desc, dds::topics::kRangeInfo,
                dds::topics::robot_state_qos()},
               SimTopic::range_info},
        truth_{{pp_, s2d_msg_SimTruth_desc, dds::topics::kSimTruth, dds::topics::sim_truth_qos()},
               SimTopic::truth},
        sport_requests_(pp_, unitree_api_msg_dds__Request__desc, dds::topics::kSportRequest,
                        dds::topics::sport_request_qos()),
        sport_responses_(pp_, unitree_api_msg_dds__Response__desc, dds::topics::kSportResponse,
                         dds::topics::sport_request_qos()),
        video_requests_(pp_, unitree_api_msg_dds__Request__desc, dds::topics::kVideoRequest,
                        dds::topics::sport_request_qos()),
        video_responses_(pp_, unitree_api_msg_dds__Response__desc, dds::topics::kVideoResponse,
                         dds::topics::sport_request_qos()) {
    if (o.sportstate_hz > 0) model_.robot.odometry.rate_hz = o.sportstate_hz;
    // The camera as agent/trial/sim_world.cpp builds it; the floor is drawn even without a track.
    const auto robot_json = load_json_file(o.robot_file);
    camera_model_ = parse_camera_model(JsonObject(robot_json, o.robot_file, "").object("camera"));
    camera_ = std::make_unique<CameraService>(
        camera_model_, std::make_shared<const FloorTexture>(model_.course), video_responses_);
    state_ = sim::init_state(model_, o.seed);
  }

  SimRunStats run(const std::atomic<bool>& stop) {
    const double dt = sim::kStep_s;
    const Clock::time_point wall_start = Clock::now();
    // Step k is due k * dt / scale of wall time after the start (re-based after an overload).
    robot::Pacer pacer(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(dt / o_.time_scale)),
                       robot::kSimResyncAfter, wall_start);
    std::int64_t k = 0;
    double last_sport_stamp = -1.0, last_range_stamp = -1.0;
    std::fprintf(stdout, "s2d-sim: ready on domain %d, course %s, seed %llu, time scale %g\n", o_.domain,
                 to_string(o_.course), static_cast<unsigned long long>(o_.seed), o_.time_scale);
    std::fflush(stdout);
    while (!stop.load(std::memory_order_relaxed)) {
      if (o_.duration_s >= 0 && state_.t_s >= o_.duration_s - 1e-9) break;
      serve_sport_requests();
      serve_video_requests();
      sim::step(model_, state_, dt);
      state_.events.clear();  // contact/fall events have no DDS topic; the truth stream carries them
      ++k;
      publish(k, last_sport_stamp, last_range_stamp);

      pacer.wait();
    }
    stats_.late_resyncs = pacer.resyncs();
    stats_.sim_t_s = state_.t_s;
    stats_.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
    stats_.lowstate = lowstate_.published;
    stats_.sportmodestate = sport_.published;
    stats_.range_info = range_.published;
    stats_.truth = truth_.published;
    stats_.video_requests = video_frames_;
    return stats_;
  }

 private:
  void serve_sport_requests() {
    sport_requests_.take([&](const unitree_api_msg_dds__Request_& wire, const dds_sample_info_t&) {
      ++stats_.sport_requests;
      const go2::Request req = go2::from_wire(wire);
      const go2::SportRequestParse p = go2::parse_sport_request(req.api_id, req.parameter);
      if (p.ok) {
        sim::send_command(model_, state_, p.command);
      } else {
        ++stats_.sport_rejected;
      }
      if (req.noreply) return;
      const go2::Response resp =
          go2::make_response(req, p.ok ? go2::status_code::kOk : p.code, p.ok ? std::string("{}") : p.error);
      unitree_api_msg_dds__Response_ out;
      go2::to_wire(resp, out);
      sport_responses_.write(out);
    });
  }

  void serve_video_requests() {
    video_requests_.take([&](const unitree_api_msg_dds__Request_& wire, const dds_sample_info_t&) {
      const go2::Request req = go2::from_wire(wire);
      if (req.api_id != go2::videohub_api::kGetImageSample) {
        if (req.noreply) return;
        camera_->submit_reply(
            go2::make_response(req, go2::status_code::kApiNotImplemented,
                               fmt::format("videohub api_id {} not implemented", req.api_id)));
        return;
      }
      // Frame seeds as the lockstep loop draws them: same seed, same frame index, same image.
      const std::uint64_t frame_seed = (o_.seed << 20) ^ video_frames_;
      ++video_frames_;
      camera_->submit(req, body_pose(state_), frame_seed);
    });
  }

  void publish(std::int64_t k, double& last_sport_stamp, double& last_range_stamp) {
    const RobotSensors& s = state_.sensors;
    const double t = state_.t_s;
    {
      unitree_go_msg_dds__LowState_ m;
      go2::fill_low_state(s, static_cast<std::uint32_t>(std::llround(t * 1000.0)), m);
      lowstate_.publish(o_, t, m);
    }
    if (s.sport_stamp_s != last_sport_stamp) {
      last_sport_stamp = s.sport_stamp_s;
      unitree_go_msg_dds__SportModeState_ m;
      go2::fill_sport_mode_state(s, sport_status(state_), dds::wall_clock_ns(), m);
      sport_.publish(o_, t, m);
    }
    if (s.range_stamp_s != last_range_stamp) {
      last_range_stamp = s.range_stamp_s;
      geometry_msgs_msg_dds__PointStamped_ m;
      go2::fill_range_info(s, dds::wall_clock_ns(), m);
      if (ranges_are_nan(o_, t)) m.point.x = m.point.y = m.point.z = std::numeric_limits<double>::quiet_NaN();
      range_.publish(o_, t, m);
    }
    if (k % kTruthEverySteps == 0) truth_.publish(o_, t, to_sim_truth(sim::truth(model_, state_), t));
  }

  SimDdsOptions o_;
  sim::SimModel model_;
  CameraModel camera_model_;
  sim::SimState state_;
  dds::Participant pp_;
  Stream<unitree_go_msg_dds__LowState_> lowstate_;
  Stream<unitree_go_msg_dds__SportModeState_> sport_;
  Stream<geometry_msgs_msg_dds__PointStamped_> range_;
  Stream<s2d_msg_SimTruth> truth_;
  dds::Reader<unitree_api_msg_dds__Request_> sport_requests_;
  dds::Writer<unitree_api_msg_dds__Response_> sport_responses_;
  dds::Reader<unitree_api_msg_dds__Request_> video_requests_;
  dds::Writer<unitree_api_msg_dds__Response_> video_responses_;
  std::unique_ptr<CameraService> camera_;  // after video_responses_: destroyed (joined) before it
  std::uint64_t video_frames_ = 0;
  SimRunStats stats_;
};

}  // namespace

go2::SportStatus sport_status(const sim::SimState& s) {
  go2::SportStatus st;
  st.body_height_m = static_cast<float>(s.z_m);
  switch (s.mode) {
    case sim::SportMode::damping:
    case sim::SportMode::fallen:
      st.error_code = go2::state_machine::kDamping;
      st.mode = go2::sport_mode_code::kDamping;
      break;
    case sim::SportMode::locked_stand:
      st.error_code = go2::state_machine::kStandingLock;
      st.mode = go2::sport_mode_code::kJointLock;
      break;
    case sim::SportMode::balance_stand:
      st.error_code = go2::state_machine::kBalanceStand;
      st.mode = go2::sport_mode_code::kBalanceStand;
      break;
    case sim::SportMode::locomotion:
      st.error_code = go2::state_machine::kRegularWalk;
      st.mode = go2::sport_mode_code::kLocomotion;
      st.gait_type = 1;  // trot
      break;
  }
  return st;
}

SimRunStats run_sim_dds(const SimDdsOptions& o, const std::atomic<bool>& stop) {
  SimNode node(o);
  return node.run(stop);
}

}  // namespace s2d::sim_dds
