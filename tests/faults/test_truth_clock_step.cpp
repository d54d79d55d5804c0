// The recorder's truth clock across a step of the wall clocks (no DDS: the mapping alone). Telemetry at
// 50 Hz, each published 2 ms after its iteration; at trial time 3 s every wall clock steps back 1 h.
#include <gtest/gtest.h>

#include <cstdint>

#include "console/dds/truth_clock.hpp"

using s2d::console::TruthClock;

namespace {

constexpr std::int64_t kStart_ns = 1'800'000'000'000'000'000LL;
constexpr std::int64_t kStep_ns = -3600LL * 1'000'000'000LL;

// The wall clock at trial time t (stepped from t = 3 s on).
std::int64_t wall_ns(double t_s) {
  return kStart_ns + static_cast<std::int64_t>(t_s * 1e9) + (t_s >= 3.0 ? kStep_ns : 0);
}

}  // namespace

TEST(TruthClockStep, TruthOnBothSidesOfTheStepMapsToItsTrialTime) {
  TruthClock c;
  for (int i = 0; i <= 200; ++i) {  // 0 .. 4 s
    const double t = i * 0.02;
    c.add_telemetry(t, wall_ns(t) + 2'000'000);
    if (t < 1.0) continue;
    // Truth stamped now, and truth stamped 30 ms ago (arriving late, perhaps across the step).
    for (const double truth_t : {t + 0.001, t - 0.03}) {
      if (truth_t >= 3.0 && t < 3.0) continue;
      const auto got = c.trial_time_s(wall_ns(truth_t));
      ASSERT_TRUE(got);
      // Before the first stepped iteration a truth stamped after the step has no offset of its own yet.
      if (truth_t >= 3.0 && t < 3.0 + 1e-9) continue;
      EXPECT_NEAR(*got, truth_t, 0.005) << "truth at " << truth_t << " seen at " << t;
    }
  }
}

TEST(TruthClockStep, WithoutAStepTheEstimateIsTheLargestOffsetOfTheWindow) {
  TruthClock c;
  c.add_telemetry(1.0, kStart_ns + 1'005'000'000);  // published 5 ms late
  c.add_telemetry(1.02, kStart_ns + 1'021'000'000);  // 1 ms late: the better bound
  const auto got = c.trial_time_s(kStart_ns + 1'030'000'000);
  ASSERT_TRUE(got);
  EXPECT_NEAR(*got, 1.029, 1e-9);
}
