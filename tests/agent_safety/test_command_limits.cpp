// Command limits: NaN/inf rejected (StopMove instead), values clamped to the sport API's Move limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "agent/safety/command_limits.hpp"

using namespace s2d;
using namespace s2d::safety;

namespace {
SportCommand move(double vx, double vy, double vyaw) {
  return {SportCommandKind::move, vx, vy, vyaw};
}
}  // namespace

TEST(CommandLimits, InRangeMovePassesUnchanged) {
  const auto r = check_command(move(0.3, -0.2, 1.5));
  EXPECT_FALSE(r.rejected);
  EXPECT_FALSE(r.clamped);
  EXPECT_EQ(r.command.kind, SportCommandKind::move);
  EXPECT_DOUBLE_EQ(r.command.vx_mps, 0.3);
  EXPECT_DOUBLE_EQ(r.command.vy_mps, -0.2);
  EXPECT_DOUBLE_EQ(r.command.vyaw_rps, 1.5);
}

TEST(CommandLimits, EachAxisClampedToItsApiLimit) {
  auto r = check_command(move(5.0, 2.0, -9.0));
  EXPECT_TRUE(r.clamped);
  EXPECT_DOUBLE_EQ(r.command.vx_mps, 3.8);
  EXPECT_DOUBLE_EQ(r.command.vy_mps, 1.0);
  EXPECT_DOUBLE_EQ(r.command.vyaw_rps, -4.0);
  EXPECT_NE(r.reason.find("vx"), std::string::npos);
  r = check_command(move(-3.0, -1.5, 4.5));
  EXPECT_DOUBLE_EQ(r.command.vx_mps, -2.5);
  EXPECT_DOUBLE_EQ(r.command.vy_mps, -1.0);
  EXPECT_DOUBLE_EQ(r.command.vyaw_rps, 4.0);
}

TEST(CommandLimits, NonFiniteValueTurnsTheCommandIntoStopMove) {
  for (double bad :
       {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
    for (int axis = 0; axis < 3; ++axis) {
      SportCommand c = move(0.2, 0.0, 0.0);
      (axis == 0 ? c.vx_mps : axis == 1 ? c.vy_mps : c.vyaw_rps) = bad;
      const auto r = check_command(c);
      EXPECT_TRUE(r.rejected);
      EXPECT_EQ(r.command.kind, SportCommandKind::stop_move);
      EXPECT_EQ(r.command.vx_mps, 0.0);
      EXPECT_FALSE(r.reason.empty());
    }
  }
}

TEST(CommandLimits, NonMoveCommandsCarryNoVelocity) {
  const auto r = check_command({SportCommandKind::stand_up, 1.0, 1.0, 1.0});
  EXPECT_EQ(r.command.kind, SportCommandKind::stand_up);
  EXPECT_EQ(r.command.vx_mps, 0.0);
  EXPECT_EQ(r.command.vyaw_rps, 0.0);
}
