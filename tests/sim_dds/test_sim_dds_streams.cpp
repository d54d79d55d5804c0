// s2d-sim's published streams over real Cyclone on loopback, s2d-sim running as a child process.
// Domain ids 101-109 belong to this file (one per test).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <set>

#include "ros2_types.h"
#include "s2d.h"
#include "shared/dds/topics.hpp"
#include "shared/go2/go2_state.hpp"
#include "tests/sim_dds/dds_probe.hpp"
#include "tests/sim_dds/sim_process.hpp"
#include "unitree_go.h"

using namespace s2d;
using namespace std::chrono_literals;
using s2d::test::poll_for;
using s2d::test::SimProcess;
using s2d::test::wait_first_sample;

namespace {

// A deep history so a reader polling every ~20 ms never loses a 500 Hz sample to KEEP_LAST.
dds::QosProfile deep() {
  return dds::best_effort(1024);
}

}  // namespace

TEST(SimDdsStreams, LowStateAtAbout500HzFullSizeAndTicking) {
  dds::Participant pp(101);
  dds::Reader<unitree_go_msg_dds__LowState_> low(pp, unitree_go_msg_dds__LowState__desc,
                                                 dds::topics::kLowState, deep());
  SimProcess sim({"--domain", "101", "--course", "line", "--duration-s", "30"});
  ASSERT_TRUE(sim.started());
  ASSERT_TRUE(wait_first_sample(low, 10s)) << sim.stderr_text();

  int n = 0;
  std::uint32_t first_tick = 0, last_tick = 0;
  bool ticks_increase = true, finite = true, loaded = false;
  const auto t0 = std::chrono::steady_clock::now();
  poll_for(low, 1000ms, [&](const unitree_go_msg_dds__LowState_& s) {
    if (n == 0)
      first_tick = s.tick;
    else if (s.tick <= last_tick)
      ticks_increase = false;
    last_tick = s.tick;
    for (float v : s.imu_state.rpy) finite = finite && std::isfinite(v);
    for (auto f : s.foot_force) loaded = loaded || f > 0;
    ++n;
    return true;
  });
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "lowstate: " << n << " samples in " << wall_s << " s wall (" << n / wall_s << " Hz), ticks "
            << first_tick << ".." << last_tick << " ms\n";
  EXPECT_GT(n, 300);
  EXPECT_TRUE(ticks_increase);
  EXPECT_TRUE(finite);
  EXPECT_TRUE(loaded) << "a standing Go2 has weight on its feet";
  // Every 2 ms step is published: consecutive samples 2 ms apart (allow a few lost on a busy machine).
  EXPECT_GE(n, static_cast<int>((last_tick - first_tick) / 2 + 1) * 9 / 10);
}

TEST(SimDdsStreams, SportStateRangesAndTruthAtTheirRates) {
  dds::Participant pp(102);
  dds::Reader<unitree_go_msg_dds__SportModeState_> sport(pp, unitree_go_msg_dds__SportModeState__desc,
                                                         dds::topics::kSportModeState, deep());
  dds::Reader<geometry_msgs_msg_dds__PointStamped_> range(pp, geometry_msgs_msg_dds__PointStamped__desc,
                                                          dds::topics::kRangeInfo, deep());
  dds::Reader<s2d_msg_SimTruth> truth(pp, s2d_msg_SimTruth_desc, dds::topics::kSimTruth, deep());
  // Twice the real rate, a custom sportmodestate rate: counts are in simulated seconds.
  SimProcess sim({"--domain", "102", "--course", "stair", "--sportstate-hz", "100", "--time-scale", "2",
                  "--duration-s", "60"});
  ASSERT_TRUE(wait_first_sample(sport, 10s)) << sim.stderr_text();
  double first_t = -1, last_t = -1;
  int n_truth = 0;
  bool truth_increases = true;
  int n_sport = 0, n_range = 0;
  std::string frame;
  bool finite_ranges = true;
  poll_for(truth, 1500ms, [&](const s2d_msg_SimTruth& t) {
    if (first_t < 0)
      first_t = t.sim_t_s;
    else if (t.sim_t_s <= last_t)
      truth_increases = false;
    last_t = t.sim_t_s;
    ++n_truth;
    sport.take([&](const auto&, const auto&) { ++n_sport; }, 1024);
    range.take(
        [&](const geometry_msgs_msg_dds__PointStamped_& r, const auto&) {
          ++n_range;
          frame = r.header.frame_id;
          finite_ranges = finite_ranges && go2::range_info_problem(r).empty();
        },
        1024);
    return true;
  });
  const double sim_s = last_t - first_t;
  std::cout << "over " << sim_s << " simulated s: truth " << n_truth << ", sportmodestate " << n_sport
            << ", range_info " << n_range << "\n";
  ASSERT_GT(sim_s, 1.0);
  EXPECT_TRUE(truth_increases);
  // Rates per simulated second, loosely (samples can be lost on loopback under load, never gained).
  EXPECT_GT(n_truth / sim_s, 35.0);
  EXPECT_LT(n_truth / sim_s, 52.0);
  EXPECT_GT(n_sport / sim_s, 70.0);
  EXPECT_LT(n_sport / sim_s, 110.0);
  EXPECT_GT(n_range / sim_s, 6.0);
  EXPECT_LT(n_range / sim_s, 12.0);
  EXPECT_EQ(frame, "odom");
  EXPECT_TRUE(finite_ranges);
}

TEST(SimDdsStreams, DropFaultSilencesTheTopicForItsWindowOnly) {
  dds::Participant pp(103);
  dds::Reader<unitree_go_msg_dds__LowState_> low(pp, unitree_go_msg_dds__LowState__desc,
                                                 dds::topics::kLowState, deep());
  // Started a little later so the reader is matched before the window: 1.5 s .. 2.3 s of sim time.
  SimProcess sim(
      {"--domain", "103", "--course", "line", "--duration-s", "3.0", "--drop", "lowstate:1500:800"});
  ASSERT_TRUE(wait_first_sample(low, 10s)) << sim.stderr_text();
  int before = 0, inside = 0, after = 0;
  poll_for(low, 6000ms, [&](const unitree_go_msg_dds__LowState_& s) {
    if (s.tick < 1500)
      ++before;
    else if (s.tick < 2300)
      ++inside;
    else
      ++after;
    return true;
  });
  EXPECT_EQ(sim.wait_exit(5s), 0) << sim.stderr_text();
  std::cout << "lowstate ticks: " << before << " before, " << inside << " inside, " << after
            << " after the drop\n";
  EXPECT_GT(before, 50);
  EXPECT_EQ(inside, 0);
  EXPECT_GT(after, 50);
}

TEST(SimDdsStreams, FreezeFaultRepublishesTheStaleSample) {
  dds::Participant pp(104);
  dds::Reader<unitree_go_msg_dds__LowState_> low(pp, unitree_go_msg_dds__LowState__desc,
                                                 dds::topics::kLowState, deep());
  SimProcess sim({"--domain", "104", "--course", "line", "--duration-s", "30", "--freeze", "lowstate:1000"});
  ASSERT_TRUE(wait_first_sample(low, 10s)) << sim.stderr_text();
  std::set<std::uint32_t> ticks_late;
  int samples_late = 0;
  float yaw_frozen = NAN;
  bool same_payload = true;
  // Let the sim run well past the freeze (1 s of sim time), then watch for 0.5 s.
  poll_for(low, 1600ms, [&](const unitree_go_msg_dds__LowState_&) { return true; });
  poll_for(low, 500ms, [&](const unitree_go_msg_dds__LowState_& s) {
    ticks_late.insert(s.tick);
    if (samples_late == 0)
      yaw_frozen = s.imu_state.rpy[2];
    else
      same_payload = same_payload && s.imu_state.rpy[2] == yaw_frozen;
    ++samples_late;
    return true;
  });
  EXPECT_GT(samples_late, 100) << "a frozen stream keeps arriving";
  ASSERT_EQ(ticks_late.size(), 1u) << "every late sample is the same stale one";
  EXPECT_LE(*ticks_late.begin(), 1000u);
  EXPECT_GE(*ticks_late.begin(), 990u);
  EXPECT_TRUE(same_payload);
}

TEST(SimDdsStreams, NanRangesAppearWhenAsked) {
  dds::Participant pp(105);
  dds::Reader<geometry_msgs_msg_dds__PointStamped_> range(pp, geometry_msgs_msg_dds__PointStamped__desc,
                                                          dds::topics::kRangeInfo, deep());
  SimProcess sim({"--domain", "105", "--course", "corridor", "--time-scale", "4", "--duration-s", "60",
                  "--nan-ranges", "4000"});
  ASSERT_TRUE(wait_first_sample(range, 10s)) << sim.stderr_text();
  int finite = 0, nan = 0;
  bool nan_then_finite = false;
  poll_for(range, 4000ms, [&](const geometry_msgs_msg_dds__PointStamped_& r) {
    const bool is_nan = std::isnan(r.point.x) && std::isnan(r.point.y) && std::isnan(r.point.z);
    if (is_nan)
      ++nan;
    else if (nan > 0)
      nan_then_finite = true;
    else
      ++finite;
    EXPECT_EQ(go2::range_info_problem(r).empty(), !is_nan);
    return nan < 5;
  });
  EXPECT_GT(finite, 3);
  EXPECT_GE(nan, 5);
  EXPECT_FALSE(nan_then_finite);
}

TEST(SimDdsStreams, SameSeedSameSamples) {
  // Two runs, same seed, no commands: the lowstate samples at equal ticks are equal bit for bit.
  auto record = [](int domain, const char* seed) {
    dds::Participant pp(domain);
    dds::Reader<unitree_go_msg_dds__LowState_> low(pp, unitree_go_msg_dds__LowState__desc,
                                                   dds::topics::kLowState, dds::best_effort(1024));
    SimProcess sim({"--domain", std::to_string(domain), "--course", "stair", "--seed", seed, "--time-scale",
                    "3", "--duration-s", "6"});
    std::map<std::uint32_t, std::array<float, 4>> by_tick;
    poll_for(low, 8000ms, [&](const unitree_go_msg_dds__LowState_& s) {
      by_tick[s.tick] = {s.imu_state.rpy[0], s.imu_state.rpy[1], s.imu_state.rpy[2], float(s.foot_force[0])};
      return s.tick < 5000;
    });
    return by_tick;
  };
  const auto a = record(106, "7");
  const auto b = record(107, "7");
  const auto c = record(108, "8");
  int common = 0, equal = 0, common_c = 0, equal_c = 0;
  for (const auto& [tick, v] : a) {
    if (auto it = b.find(tick); it != b.end()) {
      ++common;
      equal += it->second == v;
    }
    if (auto it = c.find(tick); it != c.end()) {
      ++common_c;
      equal_c += it->second == v;
    }
  }
  ASSERT_GT(common, 500);
  EXPECT_EQ(equal, common);
  ASSERT_GT(common_c, 500);
  EXPECT_LT(equal_c, common_c / 2) << "another seed gives other noise";
}

TEST(SimDdsStreams, TimeScaleRunsTheClockFaster) {
  dds::Participant pp(109);
  dds::Reader<unitree_go_msg_dds__LowState_> low(pp, unitree_go_msg_dds__LowState__desc,
                                                 dds::topics::kLowState, deep());
  SimProcess sim({"--domain", "109", "--course", "line", "--time-scale", "5", "--duration-s", "120"});
  ASSERT_TRUE(wait_first_sample(low, 10s)) << sim.stderr_text();
  std::uint32_t first = 0, last = 0;
  bool have = false;
  poll_for(low, 1000ms, [&](const unitree_go_msg_dds__LowState_& s) {
    if (!have) first = s.tick;
    have = true;
    last = s.tick;
    return true;
  });
  std::cout << "time scale 5: " << (last - first) << " simulated ms in ~1000 wall ms\n";
  EXPECT_GT(last - first, 2000u);  // 5000 expected; loose for a loaded machine
}
