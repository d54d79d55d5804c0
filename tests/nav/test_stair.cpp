// The stair traversal machine and its arrival rule on hand-made inputs (Section 4.4, Table 2).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "agent/nav/stair_arrival.hpp"
#include "agent/nav/stair_traversal.hpp"

namespace s2d::nav {
namespace {

constexpr std::array<float, 4> kStanding{30, 30, 30, 30};

// Ticks the machine on its contract as the coordinator does: on_enter on the first tick (dt 0), then
// step with dt since the previous tick.
struct StairTicker {
  bool entered = false;
  double prev_t = 0.0;
  BehaviorOutput operator()(const StairParams& p, StairState& s, double pitch_deg, double odom_x, double t) {
    StairInputs in{t, entered ? t - prev_t : 0.0, pitch_deg, 0.0, kStanding, odom_x, 0.0};
    prev_t = t;
    if (!entered) {
      entered = true;
      on_enter(p, s, in);
    }
    return step(p, s, in);
  }
};

// Feeds `pitch(t)` at `rate_hz` for `seconds`, with odometry advancing while a move is commanded.
struct StairRun {
  StairParams p;
  StairState s;
  double t = 0.0, x = 0.0;
  std::vector<TrialEvent> events;
  BehaviorOutput last;
  StairTicker tick;
  void feed(double seconds, double rate_hz, const std::function<double(double)>& pitch) {
    const int n = static_cast<int>(seconds * rate_hz);
    for (int i = 0; i < n; ++i) {
      last = tick(p, s, pitch(t), x, t);
      events.insert(events.end(), last.events.begin(), last.events.end());
      if (last.command.kind == SportCommandKind::move) x += last.command.vx_mps / rate_hz;
      t += 1.0 / rate_hz;
    }
  }
};

TEST(StairArrival, DeepClimbThenRecoveryFiresOnlyAfterBothConditions) {
  StairParams p;
  p.cadence = Cadence::continuous;
  StairState s;
  s.up_start_t_s = 0.0;
  // Not deep enough: -24 then level never arrives.
  for (double t = 0; t < 5; t += 0.05)
    EXPECT_EQ(arrival_update(p, s, t < 3 ? -24.0 : 0.0, kStanding, t, true), ArrivalReason::none);
  StairState d;
  d.up_start_t_s = 0.0;
  ArrivalReason r = ArrivalReason::none;
  double fired_at = -1;
  for (double t = 0; t < 6 && r == ArrivalReason::none; t += 0.05) {
    const double pitch = t < 3 ? -28.0 : -28.0 + (t - 3) * 10.0;  // recovers 10 deg/s after 3 s
    r = arrival_update(p, d, pitch, kStanding, t, true);
    if (r != ArrivalReason::none) fired_at = t;
  }
  EXPECT_EQ(r, ArrivalReason::relative);
  EXPECT_NEAR(fired_at, 3.0 + 1.2, 0.06);  // 12 deg of recovery
  EXPECT_DOUBLE_EQ(d.min_pitch_deg, -28.0);
}

TEST(StairArrival, ATransientBeforeTheMinimumClimbTimeNeverFires) {
  StairParams p;
  StairState s;
  s.up_start_t_s = 0.0;
  // A deep dip and full recovery within the first 2 s (e.g. a stumble on the approach).
  for (double t = 0; t < 1.99; t += 0.02) {
    const double pitch = t < 0.6 ? -30.0 : 0.0;
    EXPECT_EQ(arrival_update(p, s, pitch, kStanding, t, true), ArrivalReason::none) << t;
  }
  // Once 2 s have passed, the same history does fire.
  EXPECT_EQ(arrival_update(p, s, 0.0, kStanding, 2.01, true), ArrivalReason::relative);
}

TEST(StairArrival, UnsettledSamplesNeitherSetTheMinimumNorFire) {
  StairParams p;
  StairState s;
  s.up_start_t_s = 0.0;
  EXPECT_EQ(arrival_update(p, s, -35.0, kStanding, 3.0, false), ArrivalReason::none);
  EXPECT_FALSE(s.have_min);
  EXPECT_EQ(s.peak_events, 1);  // peaks are counted on every sample
  EXPECT_EQ(arrival_update(p, s, -10.0, kStanding, 3.1, true), ArrivalReason::none);  // min is -10 now
}

TEST(StairArrival, MarginSixteenNeedsMoreRecoveryThanTwelve) {
  StairParams p12, p16;
  p16.recovery_margin_deg = 16.0;
  StairState a, b;
  const double pitches[] = {-28.2, -28.2, -13.0};  // rear feet on L2: 15.2 deg of recovery
  for (int i = 0; i < 3; ++i) {
    const auto ra = arrival_update(p12, a, pitches[i], kStanding, 3.0 + i, true);
    const auto rb = arrival_update(p16, b, pitches[i], kStanding, 3.0 + i, true);
    if (i == 2) {
      EXPECT_EQ(ra, ArrivalReason::relative);
      EXPECT_EQ(rb, ArrivalReason::none);
    }
  }
}

TEST(StairArrival, AbsoluteRuleAndFourFootGateOptions) {
  StairParams abs;
  abs.arrival_rule = ArrivalRule::absolute;
  abs.absolute_arrival_pitch_deg = -6.0;
  StairState s;
  // The absolute rule ignores the climb history: on the floor after 2 s it fires (its weakness).
  EXPECT_EQ(arrival_update(abs, s, 0.0, kStanding, 2.5, true), ArrivalReason::absolute);

  StairParams gate;
  gate.four_foot_gate = true;
  gate.four_foot_gate_s = 0.3;
  StairState g;
  arrival_update(gate, g, -28.0, kStanding, 3.0, true);
  const std::array<float, 4> one_up{30, 30, 30, 5};
  EXPECT_EQ(arrival_update(gate, g, -10.0, one_up, 4.0, true), ArrivalReason::none);
  EXPECT_EQ(arrival_update(gate, g, -10.0, kStanding, 4.1, true), ArrivalReason::none);  // dwell just began
  EXPECT_EQ(arrival_update(gate, g, -10.0, kStanding, 4.45, true), ArrivalReason::relative);
}

// Continuous climb with a pitch that steps from a deep climb to level at t = 4 s: the time the
// arrival fires after the step, for a given loop rate and low-pass weight.
double arrival_delay_s(double rate_hz, double weight) {
  StairRun r;
  r.p.cadence = Cadence::continuous;
  r.p.recovery_margin_deg = 16.0;
  r.p.pitch_filter_weight = weight;
  r.feed(8.0, rate_hz, [](double t) { return t < 4.0 ? -28.0 : 0.0; });
  EXPECT_EQ(r.s.arrival, ArrivalReason::relative);
  return r.s.arrival_t_s - 4.0;
}

TEST(StairArrival, RawPitchFiresOnTheFirstRecoveredSample) {
  EXPECT_NEAR(arrival_delay_s(15.0, 1.0), 0.0, 1.0 / 15.0 + 1e-9);
  EXPECT_NEAR(arrival_delay_s(40.0, 1.0), 0.0, 1.0 / 40.0 + 1e-9);
}

TEST(StairArrival, PitchLowPassLagsByLoopPeriodsSoASlowerLoopDecidesLater) {
  // A 28 deg step through w = 0.3: the filtered pitch first exceeds min + 16 deg after n samples,
  // 1 - 0.7^n > 16/28 -> n = 3 (0.657): the decision comes 2 periods after the first recovered sample.
  const double at_15 = arrival_delay_s(15.0, 0.3);
  const double at_40 = arrival_delay_s(40.0, 0.3);
  EXPECT_NEAR(at_15, 2.0 / 15.0, 1.0 / 15.0 + 1e-9);
  EXPECT_NEAR(at_40, 2.0 / 40.0, 1.0 / 40.0 + 1e-9);
  EXPECT_GT(at_15, at_40 + 0.05);  // same samples, longer periods
}

TEST(StairArrival, PitchLowPassHasSettledWithinTheCadenceStop) {
  // Under the cadence the rule reads settled samples only (1.2 s into a stop): the low-pass adds no delay.
  StairRun raw, filtered;
  raw.p.settle_delay_s = filtered.p.settle_delay_s = 1.2;
  filtered.p.pitch_filter_weight = 0.3;
  const auto pitch = [](double t) { return t < 4.0 ? -28.0 : 0.0; };
  raw.feed(12.0, 15.0, pitch);
  filtered.feed(12.0, 15.0, pitch);
  ASSERT_NE(raw.s.arrival, ArrivalReason::none);
  EXPECT_DOUBLE_EQ(filtered.s.arrival_t_s, raw.s.arrival_t_s);
}

TEST(StairTraversal, ClimbSettleCadenceAlternatesBurstsAndStops) {
  StairRun r;
  r.feed(6.0, 20.0, [](double) { return 0.0; });
  // 1.0 s bursts at 0.3 m/s separated by 2.0 s stops: 2 bursts in 6 s -> 0.6 m.
  EXPECT_NEAR(r.x, 0.6, 0.02);
  EXPECT_EQ(r.s.phase, StairPhase::UP);
}

TEST(StairTraversal, FullSequenceFromArrivalToExit) {
  StairRun r;
  r.p.summit_turn_deg = -90.0;
  // Deep climb then level: arrival during a stop; SUMMIT_STOP, SHIFT (already level), TURN, DOWN.
  r.feed(12.0, 20.0, [](double t) { return t < 4.0 ? -28.0 : 0.0; });
  ASSERT_NE(r.s.arrival, ArrivalReason::none);
  EXPECT_EQ(r.s.arrival, ArrivalReason::relative);
  EXPECT_EQ(r.s.phase, StairPhase::SUMMIT_TURN);  // yaw input never changes: still turning
  EXPECT_EQ(r.last.command.kind, SportCommandKind::move);
  EXPECT_DOUBLE_EQ(r.last.command.vx_mps, r.p.yaw_forward_mps);  // vx = 0.02 during the yaw
  EXPECT_LT(r.last.command.vyaw_rps, 0.0);                       // turning right
  std::vector<std::string> phases;
  for (const auto& e : r.events)
    if (e.kind == EventKind::sub_transition && e.machine == EventMachine::stair)
      phases.push_back(std::string(to_string(static_cast<StairPhase>(e.from_state))) + " -> " +
                       to_string(static_cast<StairPhase>(e.to_state)));
  const std::vector<std::string> expected{"UP -> SUMMIT_STOP", "SUMMIT_STOP -> SUMMIT_SHIFT",
                                          "SUMMIT_SHIFT -> SUMMIT_TURN"};
  EXPECT_EQ(phases, expected);
}

// The cadence's 1.0 s burst and 2.0 s stop are whole numbers of periods at 15 Hz: each phase must end
// at the iteration nearest its nominal end, whatever microseconds of jitter the loop's clock carries
// (real time) or its float rounding (lockstep), so a burst is always 15 iterations and a stop 30.
TEST(StairTraversal, CadencePhasesLastTheNearestWholeNumberOfPeriodsDespiteJitter) {
  for (const double jitter_s : {0.0, 2e-6, -2e-6, 0.004, -0.004}) {
    StairParams p;
    StairState s;
    StairTicker tick;
    std::vector<int> burst_iterations, stop_iterations;
    int run = 0;
    bool moving = true;
    for (int i = 0; i < 15 * 12; ++i) {
      const double t = i / 15.0 + ((i % 2 == 0) ? jitter_s : -jitter_s);
      const BehaviorOutput o = tick(p, s, -26.0, 0.01 * i, t);  // deep pitch: never arrives
      const bool now_moving = o.command.kind == SportCommandKind::move;
      if (now_moving != moving) {
        (moving ? burst_iterations : stop_iterations).push_back(run);
        run = 0;
        moving = now_moving;
      }
      ++run;
    }
    ASSERT_GE(burst_iterations.size(), 3u) << "jitter " << jitter_s;
    ASSERT_GE(stop_iterations.size(), 3u) << "jitter " << jitter_s;
    for (int n : burst_iterations) EXPECT_EQ(n, 15) << "jitter " << jitter_s;
    for (int n : stop_iterations) EXPECT_EQ(n, 30) << "jitter " << jitter_s;
  }
}

// SUMMIT_SHIFT walks towards level: forward while nose-up (rear feet still below the top), backward
// while nose-down (front feet past the far edge), never further off the top.
TEST(StairTraversal, SummitShiftWalksTowardsLevel) {
  for (const double settled_pitch_deg : {-9.0, 9.0}) {
    StairRun r;
    for (int i = 0; i < 400 && r.s.phase != StairPhase::SUMMIT_SHIFT; ++i)
      r.feed(0.05, 20.0, [&](double t) { return t < 4.0 ? -28.0 : settled_pitch_deg; });
    ASSERT_EQ(r.s.phase, StairPhase::SUMMIT_SHIFT) << "pitch " << settled_pitch_deg;
    r.feed(0.05, 20.0, [&](double) { return settled_pitch_deg; });
    ASSERT_EQ(r.last.command.kind, SportCommandKind::move);
    if (settled_pitch_deg < 0)
      EXPECT_GT(r.last.command.vx_mps, 0.0);
    else
      EXPECT_LT(r.last.command.vx_mps, 0.0);
    EXPECT_DOUBLE_EQ(std::abs(r.last.command.vx_mps), r.p.summit_shift_speed_mps);
  }
}

// Backed off the far edge until level, SUMMIT_SHIFT backs summit_recentre_m further before the turn
// (level again means the front feet are just back at the edge); reaching level walking forward turns at once.
TEST(StairTraversal, SummitShiftReCentresAfterBackingOffTheFarEdge) {
  StairRun r;
  double x_shift = 0.0;
  auto pitch = [&](double t) {
    if (t < 4.0) return -28.0;
    if (r.s.phase != StairPhase::SUMMIT_SHIFT) return 9.0;  // stopped with the front feet one level down
    return r.x > x_shift - 0.05 ? 9.0 : 0.5;                 // level once backed 5 cm
  };
  for (int i = 0; i < 400 && r.s.phase != StairPhase::SUMMIT_SHIFT; ++i) r.feed(0.05, 20.0, pitch);
  ASSERT_EQ(r.s.phase, StairPhase::SUMMIT_SHIFT);
  x_shift = r.x;
  for (int i = 0; i < 400 && r.s.phase == StairPhase::SUMMIT_SHIFT; ++i) {
    r.feed(0.05, 20.0, pitch);
    if (r.s.phase == StairPhase::SUMMIT_SHIFT) EXPECT_LT(r.last.command.vx_mps, 0.0);
  }
  ASSERT_EQ(r.s.phase, StairPhase::SUMMIT_TURN);
  // Backed 5 cm to level, then the re-centring distance (to within two periods of travel).
  EXPECT_NEAR(x_shift - r.x, 0.05 + r.p.summit_recentre_m, 2.0 * r.p.summit_shift_speed_mps / 20.0);
}

TEST(StairTraversal, WatchdogForcesTheTransitionAndIsLogged) {
  StairRun r;
  r.feed(19.0, 15.0, [](double) { return -5.0; });  // never a deep climb
  EXPECT_EQ(r.s.arrival, ArrivalReason::watchdog);
  EXPECT_NEAR(r.s.arrival_t_s, 18.0, 0.1);
  bool logged = false;
  for (const auto& e : r.events) logged = logged || e.kind == EventKind::watchdog;
  EXPECT_TRUE(logged);
}

TEST(StairTraversal, StuckGuardRaisesTheClimbVelocity) {
  StairParams p;
  p.cadence = Cadence::continuous;
  StairState s;
  StairTicker tick;
  BehaviorOutput out;
  // Odometry frozen: no displacement while climbing for more than 1.2 s.
  for (int i = 0; i < 40; ++i) out = tick(p, s, 0.0, 0.0, i / 20.0);
  EXPECT_TRUE(s.stuck);
  EXPECT_DOUBLE_EQ(out.command.vx_mps, p.stuck_speed_mps);
}

}  // namespace
}  // namespace s2d::nav
