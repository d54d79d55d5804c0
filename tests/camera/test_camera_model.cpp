// The camera model is read from JSON with every field required and each error naming its field.
#include <gtest/gtest.h>

#include <string>

#include "shared/core/error.hpp"
#include "tests/camera/camera_fixture.hpp"

namespace s2d {
namespace {

using testing::camera_from;
using testing::default_camera_json;

std::string error_of(const nlohmann::json& j) {
  try {
    camera_from(j);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(CameraModel, ParsesTheDefaultCamera) {
  const CameraModel m = testing::default_camera();
  EXPECT_EQ(m.width_px, 640);
  EXPECT_EQ(m.height_px, 480);
  EXPECT_DOUBLE_EQ(m.rate_hz, 15.0);
  EXPECT_DOUBLE_EQ(m.hfov_deg, 70.0);
  EXPECT_DOUBLE_EQ(m.position_m[0], 0.30);
  EXPECT_DOUBLE_EQ(m.position_m[2], 0.05);
  EXPECT_DOUBLE_EQ(m.pitch_down_deg, 35.0);
  // Pinhole: the image's half width subtends half the field of view.
  EXPECT_NEAR(std::atan((m.width_px / 2.0) / m.fx_px()) * 2.0, deg_to_rad(70.0), 1e-12);
  EXPECT_NEAR(m.frame_period_s(), 1.0 / 15.0, 1e-12);
}

TEST(CameraModel, OutOfRangeValuesNameTheField) {
  const std::pair<const char*, nlohmann::json> bad[] = {
      {"width_px", 0},          {"height_px", 10000},       {"rate_hz", -1.0},        {"hfov_deg", 200.0},
      {"pitch_down_deg", -5.0}, {"noise_sigma_gray", 99.0}, {"exposure_jitter", 0.9}, {"vignetting", 1.5},
      {"width_px", 640.5},      {"rate_hz", "fast"},
  };
  for (const auto& [key, value] : bad) {
    SCOPED_TRACE(key);
    auto j = default_camera_json();
    j[key] = value;
    const std::string e = error_of(j);
    EXPECT_NE(e.find(std::string("camera.") + key), std::string::npos) << e;
    EXPECT_NE(e.find("robot.json"), std::string::npos) << e;
  }
}

TEST(CameraModel, EveryFieldIsRequired) {
  for (const char* key : {"width_px", "height_px", "rate_hz", "hfov_deg", "position_m", "pitch_down_deg",
                          "noise_sigma_gray", "exposure_jitter", "vignetting"}) {
    SCOPED_TRACE(key);
    auto j = default_camera_json();
    j.erase(key);
    const std::string e = error_of(j);
    EXPECT_NE(e.find(std::string("camera.") + key), std::string::npos) << e;
    EXPECT_NE(e.find("missing"), std::string::npos) << e;
  }
}

TEST(CameraModel, PositionMustBeThreeNumbersOnTheRobot) {
  for (const nlohmann::json& v : {nlohmann::json::array({0.3, 0.0}), nlohmann::json::array({0.3, "a", 0.05}),
                                  nlohmann::json::array({0.3, 0.0, 5.0}), nlohmann::json(0.3)}) {
    SCOPED_TRACE(v.dump());
    auto j = default_camera_json();
    j["position_m"] = v;
    EXPECT_NE(error_of(j).find("camera.position_m"), std::string::npos) << error_of(j);
  }
}

TEST(CameraModel, UnknownKeysAreRejected) {
  auto j = default_camera_json();
  j["hfov_degs"] = 70;
  const std::string e = error_of(j);
  EXPECT_NE(e.find("camera.hfov_degs"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown"), std::string::npos) << e;
  j.erase("hfov_degs");
  j["_why"] = "documentation keys are allowed";
  EXPECT_EQ(error_of(j), "");
}

}  // namespace
}  // namespace s2d
