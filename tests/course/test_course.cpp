#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "shared/core/error.hpp"
#include "shared/course/course.hpp"

namespace s2d {
namespace {

std::string course_file() { return std::string(S2D_ASSETS_DIR) + "/course.json"; }

std::string read_all(const std::string& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Writes `text` to a temporary file and returns its path.
std::string write_temp(const std::string& text) {
  char name[] = "/tmp/s2d_course_XXXXXX";
  int fd = mkstemp(name);
  EXPECT_GE(fd, 0);
  FILE* f = fdopen(fd, "w");
  std::fputs(text.c_str(), f);
  std::fclose(f);
  return name;
}

// Replaces the first occurrence of `from` in the shipped course file.
std::string mutated(const std::string& from, const std::string& to) {
  std::string t = read_all(course_file());
  auto pos = t.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  t.replace(pos, from.size(), to);
  return write_temp(t);
}

std::string error_of(const std::string& path, const std::string& name) {
  try {
    load_course(path, name);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Course, ShippedCoursesLoadWithThePapersGeometry) {
  for (const char* name : {"e2e", "line", "corridor", "stair"}) {
    SCOPED_TRACE(name);
    const Course c = load_course(course_file(), name);
    EXPECT_DOUBLE_EQ(c.floor.size_x_m, 5.0);
    EXPECT_DOUBLE_EQ(c.floor.size_y_m, 4.0);
    EXPECT_FALSE(c.route.empty());
  }
  const Course e2e = load_course(course_file(), "e2e");
  ASSERT_TRUE(e2e.track && e2e.platform);
  EXPECT_NEAR(e2e.track->width_m, 0.10, 1e-12);
  EXPECT_NEAR(e2e.track->length_m(), 15.0, 1.0);  // "about 15 m"
  // 12 heading changes of about 90 degrees.
  int turns = 0;
  for (std::size_t i = 1; i + 1 < e2e.track->points_m.size(); ++i) {
    const Vec2 a = e2e.track->points_m[i] - e2e.track->points_m[i - 1];
    const Vec2 b = e2e.track->points_m[i + 1] - e2e.track->points_m[i];
    const double turn = std::abs(rad_to_deg(wrap_angle(std::atan2(b.y, b.x) - std::atan2(a.y, a.x))));
    EXPECT_NEAR(turn, 90.0, 5.0);
    ++turns;
  }
  EXPECT_EQ(turns, 12);
  EXPECT_EQ(e2e.track->gaps.size(), 1u);
  EXPECT_NEAR(e2e.track->gaps[0].to_m - e2e.track->gaps[0].from_m, 0.03, 1e-9);
  EXPECT_EQ(e2e.track->baffles.size(), 1u);
  const auto& lv = e2e.platform->levels;
  ASSERT_EQ(lv.size(), 3u);
  EXPECT_DOUBLE_EQ(lv[0].size_m, 0.9);
  EXPECT_DOUBLE_EQ(lv[1].size_m, 0.7);
  EXPECT_DOUBLE_EQ(lv[2].size_m, 0.5);
  EXPECT_DOUBLE_EQ(lv[2].height_m, 0.45);
  // Treads of 10 cm between concentric levels.
  EXPECT_NEAR((lv[0].size_m - lv[1].size_m) / 2, 0.10, 1e-12);
  ASSERT_EQ(e2e.route.size(), 3u);
  EXPECT_EQ(e2e.route[2], RouteStep::stair);
}

TEST(Course, CorridorIsFiftyFiveCentimetresWide) {
  const Course c = load_course(course_file(), "corridor");
  ASSERT_EQ(c.walls.size(), 4u);
  // Outer north and inner south walls: free width between their faces.
  const auto& n = c.walls[0];
  const auto& s = c.walls[2];
  const double free = (n.from_m.y - n.thickness_m / 2) - (s.from_m.y + s.thickness_m / 2);
  EXPECT_NEAR(free, 0.55, 1e-9);
  const auto& e = c.walls[1];
  const auto& w = c.walls[3];
  EXPECT_NEAR((e.from_m.x - e.thickness_m / 2) - (w.from_m.x + w.thickness_m / 2), 0.55, 1e-9);
}

TEST(Course, PlatformHeightsFollowTheLevels) {
  const Course c = load_course(course_file(), "stair");
  const auto& p = *c.platform;
  EXPECT_DOUBLE_EQ(p.height_at(p.center_m), 0.45);
  EXPECT_DOUBLE_EQ(p.height_at(p.center_m + Vec2{0.3, 0.0}), 0.30);
  EXPECT_DOUBLE_EQ(p.height_at(p.center_m + Vec2{0.0, -0.4}), 0.15);
  EXPECT_DOUBLE_EQ(p.height_at(p.center_m + Vec2{0.5, 0.0}), 0.0);
}

TEST(Course, MalformedJsonNamesFileLineAndColumn) {
  const std::string p = write_temp("{\n  \"floor\": {\"size_m\": [5.0, 4.0],,\n}\n");
  const std::string e = error_of(p, "e2e");
  EXPECT_NE(e.find(p + ":2:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed JSON"), std::string::npos) << e;
}

TEST(Course, NegativeSizeNamesTheElement) {
  const std::string e = error_of(mutated("\"size_m\": [0.25, 0.25]", "\"size_m\": [-0.25, 0.25]"), "e2e");
  EXPECT_NE(e.find("obstacles[0].size_m"), std::string::npos) << e;
}

TEST(Course, PlatformLargerThanItsParentIsRejected) {
  const std::string e = error_of(mutated("\"name\": \"L2\", \"size_m\": 0.7", "\"name\": \"L2\", \"size_m\": 0.95"), "stair");
  EXPECT_NE(e.find("platform.levels[1].size_m"), std::string::npos) << e;
  EXPECT_NE(e.find("not smaller than its parent level L1"), std::string::npos) << e;
}

TEST(Course, TrackLeavingTheFloorIsRejected) {
  const std::string e = error_of(mutated("[4.3, 1.55]", "[5.3, 1.55]"), "line");
  EXPECT_NE(e.find("track.points_m[13]"), std::string::npos) << e;
  EXPECT_NE(e.find("leaves the 5 x 4 m floor"), std::string::npos) << e;
}

TEST(Course, WallCrossingTheStartPoseIsRejected) {
  const std::string e =
      error_of(mutated("\"from_m\": [3.2, 3.785]", "\"from_m\": [2.2, 3.5], \"_x\": 0, \"_y\": [3.2, 3.785]"), "corridor");
  EXPECT_NE(e.find("corridor_outer_north"), std::string::npos) << e;
  EXPECT_NE(e.find("crosses the robot's footprint at the start pose"), std::string::npos) << e;
}

TEST(Course, UnknownFieldAndUnknownCourseAreRejected) {
  EXPECT_NE(error_of(mutated("\"tile_m\"", "\"tile_size\""), "e2e").find("floor.tile_size: unknown field"),
            std::string::npos);
  EXPECT_NE(error_of(course_file(), "moon").find("no course named 'moon'"), std::string::npos);
}

}  // namespace
}  // namespace s2d
