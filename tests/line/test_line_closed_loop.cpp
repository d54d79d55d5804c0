// The camera, the line pipeline and the controller together, closing the loop through a kinematic
// stand-in for the robot (unicycle with a first-order velocity response; its yaw and position are the
// controller's IMU and odometry): a tape loop with long legs, a 3 cm gap and a baffle on a straight, and
// the shipped course's own track with its 0.35-0.54 m zigzag legs, the camera at 15 Hz and the loop at
// 100 Hz. The simulated Go2 itself runs in test_line_trial.cpp.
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

// The pipeline's floor model for the test camera on a body at the fixture's height.
LinePipelineParams calibrated_pipeline(const CameraModel& cam) {
  LinePipelineParams lp;
  lp.camera_height_m = testing::kBodyHeight_m + cam.position_m[2];
  lp.camera_ahead_m = cam.position_m[0];
  lp.camera_pitch_down_deg = cam.pitch_down_deg;
  lp.camera_hfov_deg = cam.hfov_deg;
  return lp;
}

struct LoopResult {
  double finish_t_s = -1.0;      // time the robot reached the goal arc length, or -1
  double max_deviation_m = 0.0;  // farthest from the tape centre line once on it
  double progress_m = 0.0;       // arc length reached
  std::vector<TrialEvent> events;
  std::vector<double> event_s_m;  // the robot's arc length at each event
  LineFollowState state;
  std::vector<double> x_m;  // trajectory, for the determinism check
};

// From `start` until the robot's arc length reaches goal_s (or the follower gives up).
LoopResult run_loop(const Course& course, const FloorTexture& tex, const BodyPose& start, double goal_s) {
  const CameraModel cam = testing::default_camera();
  const LinePipelineParams lp = calibrated_pipeline(cam);
  const LineFollowParams fp;
  const Track& t = *course.track;
  BodyPose pose = start;
  std::vector<int> rows;
  line_sample_rows(cam.height_px, lp, rows);
  LineWorkspace ws;
  cv::Mat frame;
  LoopResult r;
  double vx = 0.0, vyaw = 0.0, progress = t.project({pose.x_m, pose.y_m});
  int frame_index = 0;
  constexpr double kDt = 0.01, kLag_s = 0.1;
  for (int i = 0; i < 9000 && r.finish_t_s < 0; ++i) {
    const double time = i * kDt;
    LineMeasurement m;
    const bool fresh = time + 1e-9 >= frame_index / cam.rate_hz;
    if (fresh) {
      render_camera_rows(cam, tex, pose, 1000 + frame_index, frame, rows);
      m = detect_line(frame, lp, ws);
      ++frame_index;
    }
    const LineFollowMotion motion{pose.yaw_rad, pose.x_m, pose.y_m};
    LineFollowOutput out = line_follow_step(fp, r.state, fresh ? &m : nullptr, motion, time);
    for (const auto& e : out.events) {
      r.events.push_back(e);
      r.event_s_m.push_back(progress);
    }
    if (out.mode == LineFollowMode::lost) break;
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
    if (progress > t.begin_m + 0.05) r.max_deviation_m = std::max(r.max_deviation_m, best);
    if (progress >= goal_s) r.finish_t_s = time;
  }
  r.progress_m = progress;
  return r;
}

int corners_before(const Track& t, double s_m) {
  int n = 0;
  for (std::size_t i = 1; i + 1 < t.points_m.size(); ++i) n += t.arclength_m[i] < s_m;
  return n;
}

LoopResult run_tape_loop(const Course& course, const FloorTexture& tex) {
  const Track& t = *course.track;
  const BodyPose start{t.points_m[0].x + 0.1, t.points_m[0].y, testing::kBodyHeight_m, 0.0, 0.0,
                       t.heading_at(0.0)};
  return run_loop(course, tex, start, t.length_m() - 0.9);  // stop while the tape's end is still in view
}

TEST(LineClosedLoop, TakesTheCornersBridgesTheGapAndRecoversAfterTheBaffle) {
  const Course course = tape_loop();
  const FloorTexture tex(course);
  const LoopResult r = run_tape_loop(course, tex);
  const Track& t = *course.track;
  ASSERT_GT(r.finish_t_s, 0.0) << "did not reach the end of the loop; stopped at s = " << r.progress_m;
  // The corners are taken on the tape, not cut.
  EXPECT_LT(r.max_deviation_m, 0.10);
  EXPECT_EQ(r.state.corners_taken, corners_before(t, t.length_m() - 0.9));
  // At constant forward speed the time follows the distance, plus a little for each near-pivot turn.
  const double distance = t.length_m() - 0.9 - 0.1;
  const double walk_s = distance / LineFollowParams{}.forward_speed_mps;
  EXPECT_GT(r.finish_t_s, walk_s);
  EXPECT_LT(r.finish_t_s, walk_s + 2.0 * r.state.corners_taken);
  // The baffle hides the tape: one dropout, begun while the camera (0.5-0.8 m ahead) looked at the
  // board, recovered within the timeout. The 3 cm gap never costs the line.
  const auto& baffle = t.baffles.front();
  int lost = 0;
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    if (r.events[i].kind != EventKind::lost_line) continue;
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

// The shipped line course: 11 heading changes before its end, the zigzag's 0.54 m legs shorter than the
// camera's blind zone, the first 0.35 m leg running into the first corner.
TEST(LineClosedLoop, FollowsTheShippedCourseToItsEnd) {
  const Course course = load_course(default_course_file(), "line");
  const FloorTexture tex(course);
  const Track& t = *course.track;
  const Pose2& s = course.start.pose;
  const BodyPose start{s.position_m.x, s.position_m.y, testing::kBodyHeight_m, 0.0, 0.0, s.yaw_rad};
  // The tape's end leaves the view ~0.5 m before the robot reaches it: the goal is just short of that.
  const double goal_s = t.end_m - 0.6;
  const LoopResult r = run_loop(course, tex, start, goal_s);
  ASSERT_GT(r.finish_t_s, 0.0) << "stopped at s = " << r.progress_m;
  EXPECT_EQ(r.state.corners_taken, corners_before(t, goal_s));
  EXPECT_GE(r.state.corners_taken, 10);
  // The turn-in distance allows for the Go2's braking from full speed; this stand-in brakes sooner, so
  // it pivots a few centimetres before each corner.
  EXPECT_LT(r.max_deviation_m, 0.15);
  EXPECT_EQ(r.state.timeouts, 0);
  EXPECT_EQ(r.state.recoveries, r.state.lost_line_events);  // every dropout recovered
}

TEST(LineClosedLoop, SameSeedsSameRun) {
  const Course course = tape_loop();
  const FloorTexture tex(course);
  const LoopResult a = run_tape_loop(course, tex), b = run_tape_loop(course, tex);
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.finish_t_s, b.finish_t_s);
}

}  // namespace
}  // namespace s2d
