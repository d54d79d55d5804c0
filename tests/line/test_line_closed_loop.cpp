// The camera, the line pipeline and the controller together, closing the loop through a kinematic
// stand-in for the robot (unicycle with a first-order velocity response): a tape loop with 90 deg
// corners, a 3 cm gap and a baffle, the camera at 15 Hz and the loop at 100 Hz as in the lockstep
// simulation. The course here has long legs; see README for the shipped e2e course's 0.54 m zigzag.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "agent/nav/line/line_follow.hpp"
#include "agent/sim/camera/render_camera.hpp"
#include "tests/camera/camera_fixture.hpp"

namespace s2d {
namespace {

Course tape_loop() {
  Course c;
  c.name = "tape_loop";
  c.floor = {5.0, 4.0, 0.5};
  Track t;
  t.width_m = 0.10;
  t.points_m = {{1.0, 0.7}, {4.0, 0.7}, {4.0, 3.3}, {1.0, 3.3}, {1.0, 1.3}};
  t.arclength_m = {0.0};
  for (std::size_t i = 1; i < t.points_m.size(); ++i)
    t.arclength_m.push_back(t.arclength_m.back() + norm(t.points_m[i] - t.points_m[i - 1]));
  t.gaps = {{"gap_3cm", 1.5, 1.53, 0.0}};
  t.baffles = {{"baffle", 4.5, 4.9, 0.36}};
  t.begin_m = 0.0;
  t.end_m = t.length_m();
  c.track = t;
  return c;
}

struct LoopResult {
  double finish_t_s = -1.0;      // time the robot reached the goal arc length, or -1
  double max_deviation_m = 0.0;  // farthest from the tape centre line
  std::vector<TrialEvent> events;
  std::vector<double> event_s_m;  // the robot's arc length at each event
  LineFollowState state;
  std::vector<double> x_m;  // trajectory, for the determinism check
};

LoopResult run_loop(const Course& course, const FloorTexture& tex) {
  const CameraModel cam = testing::default_camera();
  const LinePipelineParams lp;
  const LineFollowParams fp;
  const Track& t = *course.track;
  const double goal_s = t.length_m() - 0.9;  // stop while the tape's end is still beyond the view
  BodyPose pose{t.points_m[0].x + 0.1, t.points_m[0].y, testing::kBodyHeight_m, 0.0, 0.0, t.heading_at(0.0)};
  std::vector<int> rows;
  line_sample_rows(cam.height_px, lp, rows);
  LineWorkspace ws;
  cv::Mat frame;
  LoopResult r;
  double vx = 0.0, vyaw = 0.0, progress = 0.1;
  int frame_index = 0;
  constexpr double kDt = 0.01, kLag_s = 0.1;
  for (int i = 0; i < 6000 && r.finish_t_s < 0; ++i) {
    const double time = i * kDt;
    LineMeasurement m;
    const bool fresh = time + 1e-9 >= frame_index / cam.rate_hz;
    if (fresh) {
      render_camera_rows(cam, tex, pose, 1000 + frame_index, frame, rows);
      m = detect_line(frame, lp, ws);
      ++frame_index;
    }
    LineFollowOutput out = line_follow_step(fp, r.state, fresh ? &m : nullptr, time);
    for (const auto& e : out.events) {
      r.events.push_back(e);
      r.event_s_m.push_back(progress);
    }
    vx += (out.vx_mps - vx) * kDt / kLag_s;
    vyaw += (out.vyaw_rps - vyaw) * kDt / kLag_s;
    pose.x_m += vx * std::cos(pose.yaw_rad) * kDt;
    pose.y_m += vx * std::sin(pose.yaw_rad) * kDt;
    pose.yaw_rad += vyaw * kDt;
    r.x_m.push_back(pose.x_m);
    // Progress along the tape: the nearest point in a window ahead of the last, so cutting a corner
    // never counts as skipping to another leg.
    double best = 1e9;
    const Vec2 at{pose.x_m, pose.y_m};
    for (double s = std::max(0.0, progress - 0.1); s <= progress + 0.3; s += 0.002) {
      const double d = norm(t.point_at(s) - at);
      if (d < best) {
        best = d;
        progress = s;
      }
    }
    r.max_deviation_m = std::max(r.max_deviation_m, best);
    if (progress >= goal_s) r.finish_t_s = time;
  }
  return r;
}

TEST(LineClosedLoop, FollowsCornersBridgesTheGapAndRecoversAfterTheBaffle) {
  const Course course = tape_loop();
  const FloorTexture tex(course);
  const LoopResult r = run_loop(course, tex);
  const Track& t = *course.track;
  ASSERT_GT(r.finish_t_s, 0.0) << "did not reach the end of the loop";
  // Corners are cut (a look-ahead follower always does) but the tape never leaves the robot's reach.
  EXPECT_LT(r.max_deviation_m, 0.35);
  // At constant forward speed the time follows the distance (corners cut make it a little shorter).
  const double distance = t.length_m() - 0.9 - 0.1;
  EXPECT_GT(r.finish_t_s, 0.8 * distance / LineFollowParams{}.forward_speed_mps);
  EXPECT_LT(r.finish_t_s, 1.2 * distance / LineFollowParams{}.forward_speed_mps);
  // The baffle hides the tape: one dropout, begun while the camera (0.5-0.8 m ahead) looked at the
  // board, recovered within the timeout. The 3 cm gap never costs the line.
  const auto& baffle = t.baffles.front();
  int lost = 0;
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    if (r.events[i].kind != "lost_line") continue;
    ++lost;
    EXPECT_GT(r.event_s_m[i], baffle.from_m - 1.0) << r.events[i].detail;
    EXPECT_LT(r.event_s_m[i], baffle.to_m) << r.events[i].detail;
  }
  EXPECT_EQ(lost, 1);
  EXPECT_EQ(r.state.recoveries, lost);
  EXPECT_EQ(r.state.timeouts, 0);
  EXPECT_GT(r.state.max_recovery_latency_s, 0.0);
  EXPECT_LT(r.state.max_recovery_latency_s, LineFollowParams{}.lost_line_timeout_s);
}

TEST(LineClosedLoop, SameSeedsSameRun) {
  const Course course = tape_loop();
  const FloorTexture tex(course);
  const LoopResult a = run_loop(course, tex), b = run_loop(course, tex);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.finish_t_s, b.finish_t_s);
}

}  // namespace
}  // namespace s2d
