// Shared by the trial store's tests: scratch directories, deterministic samples, file helpers.
#pragma once
#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>

#include "db/store/records.hpp"
#include "db/store/sha256.hpp"
#include "db/store/store_error.hpp"
#include "shared/trace/trace.hpp"

namespace s2d::db::test {

// A fresh directory under the build tree, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = std::string(S2D_BINARY_DIR) + "/tests/db/scratch-XXXXXX";
    std::filesystem::create_directories(std::string(S2D_BINARY_DIR) + "/tests/db");
    char* p = mkdtemp(tmpl.data());
    if (!p) throw std::runtime_error("mkdtemp failed");
    path_ = p;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// Sample i of a deterministic trace: every field varies, floats use their full precision.
inline TelemetrySample make_telemetry(int i) {
  TelemetrySample s;
  const float x = static_cast<float>(i);
  s.t_s = i * 0.002;
  s.upper_state = static_cast<UpperState>(i % 7);
  s.sub_state = static_cast<std::uint8_t>(i % 5);
  s.imu_pitch_deg = 20.0f * std::sin(x * 0.01f);
  s.imu_roll_deg = 3.0f * std::cos(x * 0.013f);
  s.imu_yaw_deg = x * 0.017f;
  s.gyro_x_rps = 0.1f * std::sin(x * 0.3f);
  s.gyro_y_rps = -0.2f * std::cos(x * 0.2f);
  s.gyro_z_rps = 1e-7f * x;
  for (int f = 0; f < 4; ++f) s.foot_force[f] = 30.0f + 5.0f * std::sin(x * 0.05f + static_cast<float>(f));
  s.range_front_m = 1.0f / (1.0f + x);
  s.range_left_m = 0.275f;
  s.range_right_m = 0.3f + 1e-3f * x;
  s.odom_x_m = x * 1e-3f;
  s.odom_y_m = -x * 3e-4f;
  s.cmd_vx_mps = 0.3f;
  s.cmd_vy_mps = 0.0f;
  s.cmd_vyaw_rps = -0.5f;
  s.loop_period_s = 0.002f + 1e-6f * static_cast<float>(i % 13);
  s.line_offset_m = 0.01f * std::sin(x);
  s.line_slope = std::tan(x * 1e-3f);
  s.line_valid = static_cast<std::uint8_t>(i % 2);
  s.stair_min_pitch_deg = -24.5f - 1e-2f * static_cast<float>(i % 100);
  s.stair_margin_deg = 16.0f * std::sin(x * 0.001f);
  s.stair_peak_events = static_cast<std::uint8_t>(i % 256);
  return s;
}

inline TruthSample make_truth(int i) {
  TruthSample g;
  const float x = static_cast<float>(i);
  g.t_s = i * 0.002;
  g.x_m = x * 6e-4f;
  g.y_m = std::sin(x * 0.01f);
  g.z_m = 0.15f * static_cast<float>(i % 4);
  g.yaw_deg = 90.0f + std::cos(x);
  g.pitch_deg = -20.0f * std::sin(x * 0.01f);
  g.roll_deg = 0.5f * std::cos(x * 0.1f);
  g.vx_mps = 0.3f;
  for (int f = 0; f < 4; ++f) g.foot_level[f] = static_cast<std::int8_t>((i + f) % 4 - 1);
  g.on_top = static_cast<std::uint8_t>(i % 3 == 0);
  g.contact = static_cast<std::uint8_t>(i % 17 == 0);
  g.penetration_m = 1e-4f * static_cast<float>(i % 9);
  g.fall = 0;
  g.far_edge_m = 0.07f - x * 1e-5f;
  for (int f = 0; f < 4; ++f) {
    g.foot_x_m[f] = g.x_m + (f < 2 ? 0.19f : -0.19f);
    g.foot_y_m[f] = g.y_m + (f % 2 == 0 ? -0.09f : 0.09f);
    g.foot_z_m[f] = 0.15f * static_cast<float>((i + f) % 4);
  }
  return g;
}

// Field-by-field equality; NaN equals NaN (a missing value read back as missing).
inline bool same_value(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

inline void expect_same(const TelemetrySample& a, const TelemetrySample& b);
inline void expect_same(const TruthSample& a, const TruthSample& b);

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline std::string file_sha256(const std::string& path) {
  return sha256_hex(read_text(path));
}

inline TrialSpec stair_spec(const std::string& campaign = "", const std::string& cell = "") {
  TrialSpec spec;
  spec.kind = "stair";
  spec.origin = TrialOrigin::simulation;
  spec.config_json = R"({"rate_hz": 20, "cadence": "continuous", "speed_mps": 0.3, "margin_deg": 16})";
  spec.seed = 42;
  spec.software_version = "s2d 0.1.0";
  spec.course_name = "paper-course";
  spec.campaign = campaign;
  spec.cell_key = cell;
  return spec;
}

// Runs one SQL statement on the file with a plain connection, as a tamperer or an old s2d would.
// Returns SQLite's error message, empty on success.
inline std::string raw_sql(const std::string& file, const std::string& sql) {
  sqlite3* db = nullptr;
  sqlite3_open(file.c_str(), &db);
  char* err = nullptr;
  sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &err);
  std::string msg = err ? err : "";
  sqlite3_free(err);
  sqlite3_close(db);
  return msg;
}

}  // namespace s2d::db::test

#include "db_test_compare.hpp"
