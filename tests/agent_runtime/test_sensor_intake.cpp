// The backends' shared intake: hostile samples are counted, never merged, never refresh a stream's age.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/robot/sensor_intake.hpp"

using namespace s2d;
using namespace s2d::robot;

namespace {
RobotSensors lowstate(double stamp, float pitch = 0.1f) {
  RobotSensors s;
  s.lowstate_stamp_s = stamp;
  s.imu_rpy_rad = {0.0f, pitch, 0.0f};
  s.foot_force = {30, 30, 30, 30};
  return s;
}
}  // namespace

TEST(SensorIntake, AcceptedSampleIsMergedWithItsReceiveTime) {
  SensorIntake in;
  ASSERT_TRUE(in.offer_lowstate(lowstate(1.0, 0.2f), 5.0));
  const auto s = in.snapshot();
  EXPECT_EQ(s.rx.lowstate_rx_s, 5.0);
  EXPECT_FLOAT_EQ(s.sensors.imu_rpy_rad[1], 0.2f);
  EXPECT_EQ(s.hostile.total(), 0u);
}

TEST(SensorIntake, HostileSamplesAreCountedAndLeaveTheSnapshotAlone) {
  SensorIntake in;
  ASSERT_TRUE(in.offer_lowstate(lowstate(1.0, 0.2f), 5.0));
  EXPECT_FALSE(in.offer_lowstate(lowstate(1.002, std::nanf("")), 5.002));  // NaN
  auto absurd = lowstate(1.004);
  absurd.foot_force[1] = 30000;
  EXPECT_FALSE(in.offer_lowstate(absurd, 5.004));               // absurd foot force
  EXPECT_FALSE(in.offer_lowstate(lowstate(0.5, 0.3f), 5.006));  // out of order
  RobotSensors r;
  r.range_stamp_s = 1.0;
  r.range_front_m = -1.0f;
  EXPECT_FALSE(in.offer_range(r, 5.0));
  const auto s = in.snapshot();
  EXPECT_EQ(s.hostile.per_stream[0], 3u);
  EXPECT_EQ(s.hostile.per_stream[2], 1u);
  EXPECT_EQ(s.rx.lowstate_rx_s, 5.0);  // the stream still looks as old as its last good sample
  EXPECT_FLOAT_EQ(s.sensors.imu_rpy_rad[1], 0.2f);
  EXPECT_EQ(s.rx.range_rx_s, -1.0);
  EXPECT_FALSE(s.hostile.last_reason.empty());
}

TEST(SensorIntake, OversizedOrWrongTypeImagesAreRejected) {
  SensorIntake in;
  EXPECT_FALSE(in.offer_camera(cv::Mat(10, 5000, CV_8UC1), 1.0, 0.0));
  EXPECT_FALSE(in.offer_camera(cv::Mat(480, 640, CV_8UC3), 1.0, 0.0));
  EXPECT_FALSE(in.offer_camera(cv::Mat(), 1.0, 0.0));
  CameraFrame f;
  EXPECT_FALSE(in.wait_camera(0, 1, f));
  EXPECT_TRUE(in.offer_camera(cv::Mat(480, 640, CV_8UC1, cv::Scalar(7)), 2.0, 0.1));
  ASSERT_TRUE(in.wait_camera(0, 1, f));
  EXPECT_EQ(f.seq, 1u);
  EXPECT_EQ(f.gray.at<std::uint8_t>(0, 0), 7);
  EXPECT_FALSE(in.wait_camera(f.seq, 1, f));  // nothing newer
  EXPECT_EQ(in.snapshot().hostile.per_stream[3], 3u);
}
