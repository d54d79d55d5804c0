// Hostile samples: NaN, absurd foot forces, out-of-order stamps and oversized images are rejected.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/safety/sample_checks.hpp"

using namespace s2d;
using namespace s2d::safety;

namespace {
RobotSensors plausible() {
  RobotSensors s;
  s.lowstate_stamp_s = 1.0;
  s.imu_rpy_rad = {0.01f, -0.2f, 1.0f};
  s.gyro_rps = {0.1f, 0.0f, -0.3f};
  s.foot_force = {30, 31, 29, 30};
  s.sport_stamp_s = 1.0;
  s.odom_position_m = {1.0f, 2.0f, 0.3f};
  s.odom_velocity_mps = {0.3f, 0.0f, 0.0f};
  s.range_stamp_s = 1.0;
  s.range_front_m = 1.2f;
  s.range_left_m = 0.3f;
  s.range_right_m = 2.0f;
  return s;
}
const SampleLimits kLimits;
}  // namespace

TEST(SampleChecks, PlausibleSamplesPass) {
  const auto s = plausible();
  EXPECT_FALSE(check_lowstate(kLimits, s, 0.998));
  EXPECT_FALSE(check_sportstate(kLimits, s, 0.98));
  EXPECT_FALSE(check_range(kLimits, s, 0.9));
  EXPECT_FALSE(check_lowstate(kLimits, s, -1.0));  // the first sample has no predecessor
}

TEST(SampleChecks, NanInAnyLowstateFieldIsRejected) {
  auto s = plausible();
  s.imu_rpy_rad[1] = std::nanf("");
  EXPECT_TRUE(check_lowstate(kLimits, s, 0.5));
  s = plausible();
  s.gyro_rps[2] = INFINITY;
  EXPECT_TRUE(check_lowstate(kLimits, s, 0.5));
  s = plausible();
  s.lowstate_stamp_s = std::nan("");
  EXPECT_TRUE(check_lowstate(kLimits, s, 0.5));
}

TEST(SampleChecks, AbsurdFootForceIsRejected) {
  auto s = plausible();
  s.foot_force[2] = 32767;  // int16 max: no foot reads that
  const auto why = check_lowstate(kLimits, s, 0.5);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("foot_force[2]"), std::string::npos);
  s.foot_force[2] = -5000;
  EXPECT_TRUE(check_lowstate(kLimits, s, 0.5));
}

TEST(SampleChecks, OutOfOrderStampIsRejectedPerStream) {
  const auto s = plausible();
  EXPECT_TRUE(check_lowstate(kLimits, s, 1.002));
  EXPECT_TRUE(check_sportstate(kLimits, s, 1.5));
  const auto why = check_range(kLimits, s, 1.1);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("out of order"), std::string::npos);
}

TEST(SampleChecks, NanOrNegativeRangeIsRejected) {
  auto s = plausible();
  s.range_left_m = std::nanf("");
  EXPECT_TRUE(check_range(kLimits, s, 0.5));
  s = plausible();
  s.range_front_m = -0.1f;
  EXPECT_TRUE(check_range(kLimits, s, 0.5));
  s = plausible();
  s.odom_position_m[0] = std::nanf("");
  EXPECT_TRUE(check_sportstate(kLimits, s, 0.5));
}

TEST(SampleChecks, OversizedOrEmptyImagesAreRejected) {
  EXPECT_FALSE(check_image_bytes(kLimits, 30000));
  EXPECT_TRUE(check_image_bytes(kLimits, kLimits.max_image_bytes + 1));
  EXPECT_TRUE(check_image_bytes(kLimits, 0));
  EXPECT_FALSE(check_image_size(kLimits, 640, 480));
  EXPECT_TRUE(check_image_size(kLimits, 100000, 480));
  EXPECT_TRUE(check_image_size(kLimits, 640, 0));
}
