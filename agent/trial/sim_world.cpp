#include "agent/trial/sim_world.hpp"

#include <nlohmann/json.hpp>

#include "shared/core/json_reader.hpp"

namespace s2d::trial {

SimWorld load_sim_world(const std::string& course_file, const std::string& course_name, const std::string& robot_file) {
  SimWorld w;
  w.sim = sim::load_sim_model(course_file, course_name, robot_file);
  const auto j = load_json_file(robot_file);
  w.camera = parse_camera_model(JsonObject(j, robot_file, "").object("camera"));
  if (w.sim.course.track) w.floor = std::make_shared<const FloorTexture>(w.sim.course);
  return w;
}

}  // namespace s2d::trial
