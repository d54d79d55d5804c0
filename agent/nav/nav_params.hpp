// All navigation parameters in one immutable struct, loaded from assets/params.json (defaults =
// the paper's Table 2) with optional override files and --set key=value, and validated.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "agent/nav/line/line_follow.hpp"
#include "agent/nav/obstacle_params.hpp"
#include "agent/nav/stair_params.hpp"

namespace s2d::nav {

struct LoopParams {
  double rate_hz = 15.0;          // imposed control-loop rate (the integrated stack's ~15 Hz)
  double jitter_fraction = 0.0;   // optional period jitter, +- this fraction of the period
};

struct NavParams {
  LoopParams loop;
  LinePipelineParams line_pipeline;
  LineFollowParams line_follow;
  ObstacleParams obstacle;
  AvoidanceParams avoidance;
  ReacquireParams reacquire;
  CorridorParams corridor;
  StairParams stair;
};

std::string default_params_file();

// Loads `path`, then each override file in order, then each "section.key=value" setting (values are
// JSON: numbers, true/false, or strings such as settle). Every value is validated; errors name the
// file (or "--set") and the field.
NavParams load_nav_params(const std::string& path, const std::vector<std::string>& override_files = {},
                          const std::vector<std::string>& settings = {});

}  // namespace s2d::nav
