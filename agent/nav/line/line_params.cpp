// The line module's parameter readers, expanded from line_param_table.hpp, and the rules that relate
// two of its fields.
#include <fmt/format.h>

#include "agent/nav/line/line_detect.hpp"
#include "agent/nav/line/line_follow.hpp"
#include "shared/core/param_reader.hpp"

namespace s2d {

LinePipelineParams parse_line_pipeline_params(const JsonObject& o) {
  LinePipelineParams p;
  S2D_PARAM_READ_ALL(S2D_LINE_PIPELINE_PARAMS);
  if (p.min_corner_rows > p.sample_rows)
    o.fail("min_corner_rows", fmt::format("{} exceeds sample_rows ({}): no image could show a corner",
                                          p.min_corner_rows, p.sample_rows));
  if (p.min_rows > p.sample_rows)
    o.fail("min_rows", fmt::format("{} exceeds sample_rows ({}): no image could give a valid line",
                                   p.min_rows, p.sample_rows));
  return p;
}

LineFollowParams parse_line_follow_params(const JsonObject& o) {
  LineFollowParams p;
  S2D_PARAM_READ_ALL(S2D_LINE_FOLLOW_PARAMS);
  return p;
}

}  // namespace s2d
