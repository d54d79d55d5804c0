// s2d-sim's command line: bad values exit 2 with one line naming the value; the fault flags parse.
#include <gtest/gtest.h>

#include "agent/sim_dds/faults.hpp"
#include "agent/sim_dds/sim_options.hpp"
#include "tests/sim_dds/sim_process.hpp"

using namespace s2d::sim_dds;
using s2d::test::SimProcess;
using namespace std::chrono_literals;

TEST(SimDdsCli, BadFlagsExit2WithOneLineNamingTheValue) {
  struct Case {
    std::vector<std::string> args;
    std::string must_name;
  };
  const Case cases[] = {
      {{"--time-scale", "0"}, "--time-scale"},
      {{"--time-scale", "-1"}, "--time-scale"},
      {{"--course", "moon"}, "--course moon"},
      {{"--domain", "233"}, "--domain 233"},
      {{"--domain", "one"}, "--domain one"},
      {{"--seed", "-3"}, "--seed"},
      {{"--duration-s", "0"}, "--duration-s"},
      {{"--sportstate-hz", "0.5"}, "--sportstate-hz"},
      {{"--drop", "lowstate:100"}, "--drop lowstate:100"},
      {{"--drop", "imu:0:100"}, "'imu'"},
      {{"--drop", "lowstate:-5:100"}, "START_MS"},
      {{"--freeze", "lowstate:x"}, "--freeze"},
      {{"--nan-ranges", "soon"}, "--nan-ranges"},
      {{"--robot", "/no/such/robot.json"}, "--robot"},
      {{"--course-file", "/no/such/course.json"}, "--course-file"},
      {{"--frobnicate"}, "--frobnicate"},
  };
  for (const Case& c : cases) {
    SimProcess sim(c.args);
    ASSERT_TRUE(sim.started());
    EXPECT_EQ(sim.wait_exit(10s), 2) << c.args[0];
    const std::string err = sim.stderr_text();
    EXPECT_NE(err.find(c.must_name), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  }
}

TEST(SimDdsCli, HelpExitsZero) {
  SimProcess sim({"--help"});
  EXPECT_EQ(sim.wait_exit(10s), 0);
  EXPECT_NE(sim.stdout_text().find("--nan-ranges"), std::string::npos);
}

TEST(SimDdsCli, FaultFlagsParseToTheSchedule) {
  const DropFault d = parse_drop("rt/utlidar/range_info:1500:250");
  EXPECT_EQ(d.topic, SimTopic::range_info);
  EXPECT_DOUBLE_EQ(d.start_s, 1.5);
  EXPECT_DOUBLE_EQ(d.duration_s, 0.25);
  const FreezeFault f = parse_freeze("sportmodestate:200");
  EXPECT_EQ(f.topic, SimTopic::sportmodestate);
  EXPECT_DOUBLE_EQ(f.start_s, 0.2);

  SimDdsOptions o;
  o.drops.push_back(d);
  o.freezes.push_back(f);
  o.nan_ranges_start_s = 3.0;
  EXPECT_FALSE(is_dropped(o, SimTopic::range_info, 1.499));
  EXPECT_TRUE(is_dropped(o, SimTopic::range_info, 1.5));
  EXPECT_TRUE(is_dropped(o, SimTopic::range_info, 1.749));
  EXPECT_FALSE(is_dropped(o, SimTopic::range_info, 1.75));
  EXPECT_FALSE(is_dropped(o, SimTopic::lowstate, 1.6));
  EXPECT_FALSE(is_frozen(o, SimTopic::sportmodestate, 0.199));
  EXPECT_TRUE(is_frozen(o, SimTopic::sportmodestate, 50.0));
  EXPECT_FALSE(is_frozen(o, SimTopic::lowstate, 50.0));
  EXPECT_FALSE(ranges_are_nan(o, 2.999));
  EXPECT_TRUE(ranges_are_nan(o, 3.0));
  EXPECT_FALSE(ranges_are_nan(SimDdsOptions{}, 1e6));
}

TEST(SimDdsCli, DefaultsAreDomainOneRealTimeStair) {
  char prog[] = "s2d-sim";
  char* argv[] = {prog, nullptr};
  const SimDdsOptions o = parse_sim_dds_options(1, argv);
  EXPECT_EQ(o.domain, 1);
  EXPECT_EQ(o.time_scale, 1.0);
  EXPECT_EQ(o.course, s2d::TrialKind::stair);
  EXPECT_LT(o.duration_s, 0);
}
