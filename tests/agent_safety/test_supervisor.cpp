// The per-iteration supervisor on hand-made input sequences.
#include <gtest/gtest.h>

#include <cmath>

#include "agent/safety/supervisor.hpp"

using namespace s2d;
using namespace s2d::safety;

namespace {
const SafetyParams kParams;

// Healthy inputs at time t: fresh lowstate and heartbeat, the coordinator asking for `desired`.
SupervisorInputs healthy(double t, SportCommand desired) {
  SupervisorInputs in;
  in.now_s = t;
  in.lowstate_rx_s = t - 0.002;
  in.heartbeat_rx_s = t - 0.05;
  in.desired = desired;
  return in;
}
const SportCommand kMove{SportCommandKind::move, 0.3, 0.0, 0.1};
}  // namespace

TEST(Supervisor, StaleLowstateStopsAndAbortsWithTheReason) {
  SupervisorState s;
  auto out = supervise(kParams, s, healthy(1.0, kMove));
  ASSERT_TRUE(out.send);
  EXPECT_EQ(out.send->kind, SportCommandKind::move);
  auto in = healthy(1.2, kMove);
  in.lowstate_rx_s = 1.2 - 0.099;  // just inside the limit
  EXPECT_FALSE(supervise(kParams, s, in).abort);
  in = healthy(1.3, kMove);
  in.lowstate_rx_s = 1.3 - 0.101;
  out = supervise(kParams, s, in);
  ASSERT_TRUE(out.abort);
  EXPECT_NE(out.abort->find("stale sensor stream"), std::string::npos);
  ASSERT_TRUE(out.send);
  EXPECT_EQ(out.send->kind, SportCommandKind::stop_move);
  // Holding: the abort is reported once; Move never goes out again even if the stream recovers.
  out = supervise(kParams, s, healthy(1.31, kMove));
  EXPECT_FALSE(out.abort);
  EXPECT_TRUE(!out.send || out.send->kind == SportCommandKind::stop_move);
  EXPECT_EQ(s.in_force.kind, SportCommandKind::stop_move);
}

TEST(Supervisor, LostHeartbeatStopsTheTrialAndHolds) {
  SupervisorState s;
  supervise(kParams, s, healthy(1.0, kMove));
  auto in = healthy(2.0, kMove);
  in.heartbeat_rx_s = 1.49;  // 510 ms of silence
  const auto out = supervise(kParams, s, in);
  ASSERT_TRUE(out.abort);
  EXPECT_NE(out.abort->find("heartbeat lost"), std::string::npos);
  ASSERT_TRUE(out.send);
  EXPECT_EQ(out.send->kind, SportCommandKind::stop_move);
  // StopMove is repeated while holding.
  int stops = 0;
  for (double t = 2.01; t < 4.0; t += 0.01) {
    auto o = supervise(kParams, s, healthy(t, kMove));
    if (o.send) {
      EXPECT_EQ(o.send->kind, SportCommandKind::stop_move);
      ++stops;
    }
  }
  EXPECT_GE(stops, 3);
}

TEST(Supervisor, EstopAndStopAbortImmediately) {
  SupervisorState s;
  supervise(kParams, s, healthy(1.0, kMove));
  auto in = healthy(1.01, kMove);
  in.estop_latched = true;
  auto out = supervise(kParams, s, in);
  ASSERT_TRUE(out.abort);
  EXPECT_EQ(*out.abort, "e-stop");
  EXPECT_EQ(out.send->kind, SportCommandKind::stop_move);

  SupervisorState s2;
  in = healthy(1.0, kMove);
  in.stop_requested = true;
  in.stop_by = "A";
  out = supervise(kParams, s2, in);
  ASSERT_TRUE(out.abort);
  EXPECT_NE(out.abort->find("console A"), std::string::npos);
}

TEST(Supervisor, UnchangedMoveIsResentAtLeastTwiceASecond) {
  SupervisorState s;
  std::vector<double> sent_at;
  for (int i = 0; i <= 500 * 3; ++i) {  // 3 s at 500 Hz
    const double t = 1.0 + i * 0.002;
    const auto out = supervise(kParams, s, healthy(t, kMove));
    if (out.send) sent_at.push_back(t);
  }
  ASSERT_GE(sent_at.size(), 7u);
  for (std::size_t i = 1; i < sent_at.size(); ++i) EXPECT_LE(sent_at[i] - sent_at[i - 1], 0.5);
  // ... and not flooded: an unchanged Move is not sent every iteration.
  EXPECT_LT(sent_at.size(), 100u);
}

TEST(Supervisor, ChangedMoveIsRateLimitedButNotLost) {
  SupervisorState s;
  int sent = 0;
  double last_vx = 0;
  for (int i = 0; i < 500; ++i) {  // 1 s at 500 Hz, a new command every iteration
    SportCommand c{SportCommandKind::move, 0.1 + i * 0.001, 0.0, 0.0};
    const auto out = supervise(kParams, s, healthy(1.0 + i * 0.002, c));
    if (out.send) {
      ++sent;
      last_vx = out.send->vx_mps;
    }
  }
  EXPECT_GE(sent, 90);  // ~100 Hz
  EXPECT_LE(sent, 110);
  EXPECT_NEAR(last_vx, 0.1 + 499 * 0.001, 0.006);  // the latest command goes out within 10 ms
}

TEST(Supervisor, KindChangeGoesOutAtOnce) {
  SupervisorState s;
  supervise(kParams, s, healthy(1.0, kMove));
  const auto out = supervise(kParams, s, healthy(1.001, SportCommand{}));
  ASSERT_TRUE(out.send);
  EXPECT_EQ(out.send->kind, SportCommandKind::stop_move);
}

TEST(Supervisor, CommandsAreClampedAndNanRejected) {
  SupervisorState s;
  auto out = supervise(kParams, s, healthy(1.0, {SportCommandKind::move, 9.0, 0.0, -7.0}));
  ASSERT_TRUE(out.send);
  EXPECT_DOUBLE_EQ(out.send->vx_mps, 3.8);
  EXPECT_DOUBLE_EQ(out.send->vyaw_rps, -4.0);
  EXPECT_TRUE(out.note);
  EXPECT_EQ(s.commands_clamped, 1u);
  out = supervise(kParams, s, healthy(1.1, {SportCommandKind::move, std::nan(""), 0.0, 0.0}));
  ASSERT_TRUE(out.send);
  EXPECT_EQ(out.send->kind, SportCommandKind::stop_move);
  EXPECT_EQ(s.commands_rejected, 1u);
  EXPECT_FALSE(out.abort);  // a bad command is replaced, not a reason to abort
}
