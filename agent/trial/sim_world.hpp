// One course with its simulated robot and camera, loaded once and shared read-only by every trial
// run on it (a campaign runs many trials on the same world, in parallel).
#pragma once
#include <memory>
#include <string>

#include "agent/sim/camera/camera_model.hpp"
#include "agent/sim/camera/floor_texture.hpp"
#include "agent/sim/sim.hpp"

namespace s2d::trial {

struct SimWorld {
  sim::SimModel sim;
  CameraModel camera;
  std::shared_ptr<const FloorTexture> floor;  // built only if the course has a track
};

SimWorld load_sim_world(const std::string& course_file, const std::string& course_name, const std::string& robot_file);

}  // namespace s2d::trial
