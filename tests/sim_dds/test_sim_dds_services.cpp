// s2d-sim's sport and videohub services over real Cyclone on loopback, s2d-sim as a child process.
// Domain ids 110-114 belong to this file (one per test).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>

#include "agent/sim/camera/camera_model.hpp"
#include "shared/core/json_reader.hpp"
#include "shared/dds/topics.hpp"
#include "shared/go2/go2_api.hpp"
#include "tests/sim_dds/dds_probe.hpp"
#include "tests/sim_dds/sim_process.hpp"
#include "unitree_api.h"
#include "unitree_go.h"

using namespace s2d;
using namespace std::chrono_literals;
using s2d::test::poll_for;
using s2d::test::SimProcess;
using s2d::test::wait_first_sample;

namespace {

// A client of one Unitree RPC service (request writer + response reader), as the SDK has it.
struct RpcClient {
  RpcClient(const dds::Participant& pp, const char* request_topic, const char* response_topic)
      : requests(pp, unitree_api_msg_dds__Request__desc, request_topic, dds::topics::sport_request_qos()),
        responses(pp, unitree_api_msg_dds__Response__desc, response_topic, dds::best_effort(64)) {}

  // Both directions matched: a request sent now is not lost to discovery.
  bool wait_matched(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (requests.matched_readers() > 0 && responses.matched_writers() > 0) return true;
      std::this_thread::sleep_for(10ms);
    }
    return false;
  }
  void send(const go2::Request& r) {
    unitree_api_msg_dds__Request_ w;
    go2::to_wire(r, w);
    ASSERT_TRUE(requests.write(w));
  }
  // The response with this request id, if one arrives within the timeout.
  std::optional<go2::Response> response_to(std::int64_t id, std::chrono::milliseconds timeout) {
    std::optional<go2::Response> got;
    poll_for(responses, timeout, [&](const unitree_api_msg_dds__Response_& w) {
      if (w.header.identity.id == id) got = go2::from_wire(w);
      return !got;
    });
    return got;
  }

  dds::Writer<unitree_api_msg_dds__Request_> requests;
  dds::Reader<unitree_api_msg_dds__Response_> responses;
};

struct Odometry {
  float x = NAN, y = NAN;
  std::uint32_t error_code = 0;
  std::uint8_t mode = 0;
};

Odometry latest(dds::Reader<unitree_go_msg_dds__SportModeState_>& r, std::chrono::milliseconds over) {
  Odometry o;
  poll_for(r, over, [&](const unitree_go_msg_dds__SportModeState_& s) {
    o = {s.position[0], s.position[1], s.error_code, s.mode};
    return true;
  });
  return o;
}

}  // namespace

TEST(SimDdsServices, MoveWalksAndStopMoveStops) {
  dds::Participant pp(110);
  RpcClient sport(pp, dds::topics::kSportRequest, dds::topics::kSportResponse);
  dds::Reader<unitree_go_msg_dds__SportModeState_> state(pp, unitree_go_msg_dds__SportModeState__desc,
                                                         dds::topics::kSportModeState, dds::best_effort(64));
  SimProcess sim({"--domain", "110", "--course", "line", "--duration-s", "60"});
  ASSERT_TRUE(wait_first_sample(state, 10s)) << sim.stderr_text();
  ASSERT_TRUE(sport.wait_matched(5s));

  const Odometry start = latest(state, 200ms);
  ASSERT_TRUE(std::isfinite(start.x));
  EXPECT_EQ(start.error_code, 1013u) << "balance stand";

  // Move at 0.4 m/s, re-sent at 5 Hz (the robot holds a Move for 1 s), for 1.6 s.
  std::int64_t id = 1000;
  for (int i = 0; i < 8; ++i) {
    sport.send(go2::sport_request(++id, {SportCommandKind::move, 0.4, 0.0, 0.0}));
    std::this_thread::sleep_for(200ms);
  }
  const Odometry moving = latest(state, 100ms);
  EXPECT_EQ(moving.error_code, 1015u) << "walking";
  EXPECT_EQ(moving.mode, 3) << "locomotion";
  const double walked = std::hypot(moving.x - start.x, moving.y - start.y);
  std::cout << "walked " << walked << " m in ~1.7 s of Move(0.4)\n";
  EXPECT_GT(walked, 0.2);
  EXPECT_FALSE(sport.response_to(1001, 100ms)) << "Move is noreply";

  const go2::Request stop = go2::sport_request(5555, {SportCommandKind::stop_move, 0, 0, 0});
  sport.send(stop);
  const auto resp = sport.response_to(5555, 3s);
  ASSERT_TRUE(resp);
  EXPECT_EQ(resp->api_id, 1003);
  EXPECT_EQ(resp->code, 0);
  // Once it has come to rest it stays put.
  std::this_thread::sleep_for(1000ms);
  const Odometry rest1 = latest(state, 100ms);
  std::this_thread::sleep_for(500ms);
  const Odometry rest2 = latest(state, 100ms);
  EXPECT_EQ(rest2.error_code, 1013u);
  EXPECT_LT(std::hypot(rest2.x - rest1.x, rest2.y - rest1.y), 0.02);
}

TEST(SimDdsServices, ResponsesEchoIdentityAndRejectWhatTheyCannotServe) {
  dds::Participant pp(111);
  RpcClient sport(pp, dds::topics::kSportRequest, dds::topics::kSportResponse);
  SimProcess sim({"--domain", "111", "--course", "stair", "--duration-s", "60"});
  ASSERT_TRUE(sport.wait_matched(10s)) << sim.stderr_text();

  go2::Request stand = go2::sport_request(987654321012LL, {SportCommandKind::stand_up, 0, 0, 0});
  sport.send(stand);
  auto r = sport.response_to(987654321012LL, 3s);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->api_id, 1004);
  EXPECT_EQ(r->code, 0);

  go2::Request hello;  // Hello (1016): a real Go2 api the simulator does not serve
  hello.id = 42;
  hello.api_id = 1016;
  hello.parameter = "{}";
  sport.send(hello);
  r = sport.response_to(42, 3s);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->api_id, 1016);
  EXPECT_NE(r->code, 0);

  go2::Request bad;  // a Move written by a client that let NaN through, asking for a reply
  bad.id = 43;
  bad.api_id = 1008;
  bad.parameter = R"({"x": NaN, "y": 0, "z": 0})";
  sport.send(bad);
  r = sport.response_to(43, 3s);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->code, go2::status_code::kBadParameter);
  EXPECT_NE(r->data.find("JSON"), std::string::npos) << r->data;

  go2::Request hostile;  // oversized garbage: rejected, and the service keeps serving
  hostile.id = 46;
  hostile.api_id = 1008;
  hostile.parameter = std::string(100000, '{');
  hostile.binary.assign(256 * 1024, 0xab);
  sport.send(hostile);
  r = sport.response_to(46, 3s);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->code, go2::status_code::kBadParameter);

  go2::Request quiet = hello;  // noreply: no answer even when it fails
  quiet.id = 44;
  quiet.noreply = true;
  sport.send(quiet);
  go2::Request damp = go2::sport_request(45, {SportCommandKind::damp, 0, 0, 0});
  sport.send(damp);
  // Replies come in request order: once 45's reply is here, 44's would have been too.
  std::optional<go2::Response> r44;
  std::optional<go2::Response> r45;
  poll_for(sport.responses, 3000ms, [&](const unitree_api_msg_dds__Response_& w) {
    if (w.header.identity.id == 44) r44 = go2::from_wire(w);
    if (w.header.identity.id == 45) r45 = go2::from_wire(w);
    return !r45;
  });
  ASSERT_TRUE(r45);
  EXPECT_EQ(r45->api_id, 1001);
  EXPECT_FALSE(r44);
}

TEST(SimDdsServices, VideohubReturnsADecodableJpegOfTheCameraSize) {
  const std::string robot_file = std::string(S2D_ASSETS_DIR) + "/robot.json";
  const auto j = load_json_file(robot_file);
  const CameraModel cam = parse_camera_model(JsonObject(j, robot_file, "").object("camera"));

  dds::Participant pp(112);
  RpcClient video(pp, dds::topics::kVideoRequest, dds::topics::kVideoResponse);
  SimProcess sim({"--domain", "112", "--course", "line", "--duration-s", "60"});
  ASSERT_TRUE(video.wait_matched(10s)) << sim.stderr_text();
  video.send(go2::videohub_image_request(77));
  const auto r = video.response_to(77, 5s);
  ASSERT_TRUE(r) << sim.stderr_text();
  EXPECT_EQ(r->api_id, 1001);
  EXPECT_EQ(r->code, 0);
  ASSERT_GT(r->binary.size(), 1000u);
  EXPECT_EQ(r->binary[0], 0xff);  // JPEG SOI
  EXPECT_EQ(r->binary[1], 0xd8);
  const cv::Mat img = cv::imdecode(r->binary, cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, cam.width_px);
  EXPECT_EQ(img.rows, cam.height_px);
  // The line course: the floor is lit tiles with the dark tape somewhere in view, not a blank frame.
  double lo, hi;
  cv::minMaxLoc(img, &lo, &hi);
  EXPECT_GT(hi - lo, 100.0);

  go2::Request other = go2::videohub_image_request(78);
  other.api_id = 1002;  // not GetImageSample
  video.send(other);
  const auto r2 = video.response_to(78, 5s);
  ASSERT_TRUE(r2);
  EXPECT_EQ(r2->code, go2::status_code::kApiNotImplemented);
  EXPECT_TRUE(r2->binary.empty());
  std::cout << "videohub JPEG: " << r->binary.size() << " bytes, " << img.cols << "x" << img.rows << "\n";
}
