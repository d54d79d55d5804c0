// Bad robot files and command scripts are rejected with messages naming the field, line and column.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "agent/sim/camera/camera_model.hpp"
#include "agent/sim/command_script.hpp"
#include "agent/sim/robot_model.hpp"
#include "shared/core/error.hpp"
#include "shared/core/json_reader.hpp"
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
  EXPECT_NE(robot_error(robot_with("\"tip_roll_deg\"", "\"tip_rol_deg\""))
                .find("attitude.tip_rol_deg: unknown field (misspelt? the nearest known field is 'tip_roll_deg')"),
            std::string::npos);
  EXPECT_NE(robot_error(robot_with("\"noise_m\": 0.004,", "")).find("ranges.noise_m: missing required field"),
            std::string::npos);
  const std::string broken = robot_error(write_temp("{\n  \"body\": {\n    \"mass_kg\": 15.2\n  \n"));
  EXPECT_NE(broken.find(":5:1: malformed JSON"), std::string::npos) << broken;
}

sim::RobotModel load_with_camera(const std::string& path, CameraModel* camera) {
  const auto j = load_json_file(path);
  *camera = parse_camera_model(JsonObject(j, path, "").object("camera"));
  return sim::load_robot_model(path);
}

// robot.json gives every declared key (including the camera's), each at its declared default: a
// member the file does not set cannot differ from it, and none is left uninitialised.
TEST(SimFiles, ShippedRobotEqualsTheDeclaredDefaults) {
  CameraModel camera;
  const auto r = load_with_camera(test::assets("robot.json"), &camera);
  EXPECT_EQ(sim::robot_model_json(r, camera), sim::robot_model_json(sim::RobotModel{}, CameraModel{}));
}

TEST(SimFiles, ListHasEveryRobotParameter) {
  const auto list = sim::robot_param_list();
  std::set<std::string> keys;
  for (const auto& p : list) {
    EXPECT_TRUE(keys.insert(p.key).second) << p.key;
    EXPECT_FALSE(p.meaning.empty()) << p.key;
  }
  const auto shipped = load_json_file(test::assets("robot.json"));
  std::size_t n = 0;
  for (auto s = shipped.begin(); s != shipped.end(); ++s)
    for (auto k = s->begin(); k != s->end(); ++k, ++n) EXPECT_TRUE(keys.count(s.key() + "." + k.key())) << k.key();
  EXPECT_EQ(n, list.size());
}

// Each declared range refuses a value just outside either end, with the file and the key in the error.
TEST(SimFiles, EveryRobotRangeRefusesAValueJustOutside) {
  const auto shipped = load_json_file(test::assets("robot.json"));
  int checked = 0;
  for (const auto& p : sim::robot_param_list()) {
    if (p.type != ParamType::real && p.type != ParamType::integer && p.type != ParamType::vec3) continue;
    const auto dot = p.key.find('.');
    const std::string section = p.key.substr(0, dot), name = p.key.substr(dot + 1);
    const double step = p.type == ParamType::integer ? 1.0 : std::max(1e-6, 1e-6 * std::abs(p.hi - p.lo));
    for (const double v : {p.lo - step, p.hi + step}) {
      auto doc = shipped;
      if (p.type == ParamType::vec3) doc[section][name][1] = v;
      else if (p.type == ParamType::integer) doc[section][name] = static_cast<long long>(v);
      else doc[section][name] = v;
      const std::string file = write_temp(doc.dump());
      std::string e;
      try {
        CameraModel camera;
        load_with_camera(file, &camera);
      } catch (const ConfigError& x) {
        e = x.what();
      }
      std::remove(file.c_str());
      EXPECT_NE(e.find(file + ": " + p.key + ": value"), std::string::npos) << p.key << " = " << v << ": " << e;
      EXPECT_NE(e.find("outside the allowed range"), std::string::npos) << e;
      ++checked;
    }
  }
  EXPECT_GT(checked, 200);
}

TEST(SimFiles, RobotRulesRelatingTwoFields) {
  EXPECT_NE(robot_error(robot_with("\"hip_x_m\": 0.1934", "\"hip_x_m\": 0.5"))
                .find("body.hip_x_m: value 0.5 exceeds half footprint_length_m (0.375)"),
            std::string::npos);
  EXPECT_NE(robot_error(robot_with("\"stumble_braking_mps2\": 0.4", "\"stumble_braking_mps2\": 1.5"))
                .find("attitude.stumble_braking_mps2: must be below sport.max_accel_mps2"),
            std::string::npos);
  EXPECT_NE(robot_error(robot_with("\"yaw_pivot_ahead_m\": 0.05", "\"yaw_pivot_ahead_m\": -0.3"))
                .find("sport.yaw_pivot_ahead_m: value -0.3 lies outside the hips"),
            std::string::npos);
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
