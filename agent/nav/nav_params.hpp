// All navigation parameters in one immutable struct, loaded from assets/params.json with optional
// override files and --set key=value, and validated. Each parameter is declared once, in
// nav_param_table.hpp and line/line_param_table.hpp (its default = what params.json ships; the
// paper's constants = its Table 2).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "agent/nav/line/line_detect.hpp"
#include "agent/nav/line/line_follow.hpp"
#include "agent/nav/obstacle_params.hpp"
#include "agent/nav/stair_params.hpp"
#include "shared/core/param_table.hpp"

namespace s2d::nav {

struct LoopParams {
  S2D_LOOP_PARAMS(S2D_PARAM_MEMBER)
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

// Every navigation parameter as declared (key "section.name", type, unit, default, range, meaning),
// in params.json's order.
std::vector<ParamInfo> nav_param_list();
// The values of `p` as a params.json document (every section, every declared key).
std::string nav_params_json(const NavParams& p);

// Loads `path`, then each override file in order, then each "section.key=value" setting (values are
// JSON: numbers, true/false, or strings such as settle). The base file must give every declared key;
// override files and settings give only what they change. Every value is validated; errors name the
// file (or "--set") and the field.
NavParams load_nav_params(const std::string& path, const std::vector<std::string>& override_files = {},
                          const std::vector<std::string>& settings = {});

}  // namespace s2d::nav
