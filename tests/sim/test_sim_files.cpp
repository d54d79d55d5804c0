// Bad robot files and command scripts are rejected with messages naming the field, line and column.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "agent/sim/command_script.hpp"
#include "agent/sim/robot_model.hpp"
#include "shared/core/error.hpp"
#include "tests/sim/sim_fixtures.hpp"

namespace s2d {
namespace {

std::string write_temp(const std::string& text) {
  char name[] = "/tmp/s2d_robot_XXXXXX";
  const int fd = mkstemp(name);
  FILE* f = fdopen(fd, "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return name;
}

std::string robot_with(const std::string& from, const std::string& to) {
  std::ifstream in(test::assets("robot.json"));
  std::string t((std::istreambuf_iterator<char>(in)), {});
  const auto p = t.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  t.replace(p, from.size(), to);
  return write_temp(t);
}

std::string robot_error(const std::string& path) {
  try {
    sim::load_robot_model(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SimFiles, ShippedRobotLoads) {
  const auto r = sim::load_robot_model(test::assets("robot.json"));
  EXPECT_DOUBLE_EQ(r.body.footprint_length_m, 0.75);
  EXPECT_DOUBLE_EQ(r.body.footprint_width_m, 0.35);
  EXPECT_DOUBLE_EQ(r.body.hip_x_m, 0.1934);
  EXPECT_DOUBLE_EQ(r.sport.command_hold_s, 1.0);
  // A centred robot on the 0.50 m top keeps ~7 cm front and back (Section 5.2).
  EXPECT_NEAR((0.50 - r.body.foot_span_x_m) / 2, 0.07, 0.005);
}

TEST(SimFiles, BadRobotValuesNameTheField) {
  EXPECT_NE(robot_error(robot_with("\"mass_kg\": 15.2", "\"mass_kg\": -3")).find("body.mass_kg: value -3 is outside"),
            std::string::npos);
  EXPECT_NE(robot_error(robot_with("\"trot_frequency_hz\": 2.6", "\"trot_frequency_hz\": \"fast\""))
                .find("gait.trot_frequency_hz: expected a number"),
            std::string::npos);
  EXPECT_NE(robot_error(robot_with("\"tip_roll_deg\"", "\"tip_rol_deg\"")).find("attitude.tip_rol_deg: unknown field"),
            std::string::npos);
  EXPECT_NE(robot_error(robot_with("\"noise_m\": 0.004,", "")).find("ranges.noise_m: missing required field"),
            std::string::npos);
  const std::string broken = robot_error(write_temp("{\n  \"body\": {\n    \"mass_kg\": 15.2\n  \n"));
  EXPECT_NE(broken.find(":5:1: malformed JSON"), std::string::npos) << broken;
}

TEST(SimFiles, CommandScriptsAreValidated) {
  const auto rows = sim::parse_command_script("t_s,command,vx,vy,vyaw\n0,move,0.3,0,0\n2.5,stop,0,0,0\n", "s.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].command.kind, SportCommandKind::stop_move);
  auto error = [](const std::string& text) {
    try {
      sim::parse_command_script(text, "s.csv");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("t,cmd\n").find("s.csv:1:1: expected the header"), std::string::npos);
  EXPECT_NE(error("t_s,command,vx,vy,vyaw\n0,walk,0,0,0\n").find("s.csv:2:3: command 'walk' is not one of"),
            std::string::npos);
  EXPECT_NE(error("t_s,command,vx,vy,vyaw\n0,move,9,0,0\n").find("s.csv:2:8: vx 9 is outside"), std::string::npos);
  EXPECT_NE(error("t_s,command,vx,vy,vyaw\n1,move,0,0,0\n0.5,stop,0,0,0\n").find("goes back in time"),
            std::string::npos);
  EXPECT_NE(error("t_s,command,vx,vy,vyaw\n0,move,abc,0,0\n").find("vx 'abc' is not a finite number"),
            std::string::npos);
}

}  // namespace
}  // namespace s2d
