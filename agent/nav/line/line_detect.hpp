// The line-following module's image half (paper Section 4.1, "line.cpp v3"): the dark tape's centre
// line in a lower-half region of interest of the camera image, as a horizontal offset and a slope.
// Classical ROI thresholding: the threshold follows the ROI's own median brightness, so a change of
// exposure moves both together; a minimum contrast keeps an empty floor from producing a line. The
// tape is followed up the image from the bottom as one connected band of per-row dark runs (so the
// next leg of the course, seen across the floor, is not mistaken for it), and a least-squares line
// through the runs' centres gives the offset at a look-ahead row and the slope.
// Corners: where the tape turns 90 deg it crosses the view sideways, so the band's runs become much
// wider than the tape. Those rows are not part of the line (the fit uses the "stem" below them); they
// are reported as a corner: its side and, through the camera's floor model, how far ahead it is.
// Only `sample_rows` rows of the ROI are read (line_sample_rows), so a renderer may fill only those.
// Pure: no I/O, no threads; with a caller-owned workspace it allocates nothing after the first call.
#pragma once
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <utility>
#include <vector>

#include "shared/core/json_reader.hpp"
#include "shared/core/param_table.hpp"
#include "agent/nav/line/line_param_table.hpp"

namespace s2d {

struct LinePipelineParams {
  // One member per row of the table, initialised to its declared default.
  S2D_LINE_PIPELINE_PARAMS(S2D_PARAM_MEMBER)
};

// Why a measurement is not valid.
enum class LineStatus : std::uint8_t {
  ok = 0,
  low_contrast = 1,  // the ROI is too dark for any pixel to be that much darker
  too_few_rows = 2,  // fewer than min_rows sampled rows showed a plausible dark run
};
const char* to_string(LineStatus s);

struct LineMeasurement {
  bool valid = false;  // enough rows with plausible tape runs
  LineStatus status = LineStatus::too_few_rows;
  double offset = 0.0;          // tape centre at the look-ahead row, normalised to [-1, 1] of the half
                                // image width; + = tape LEFT of the image centre (turn left)
  double slope = 0.0;           // image slope du/dv of the fit u = a + b v (px/px): + = the tape leans
                                // LEFT going up the image. Not the heading error: with the camera
                                // pitched down, perspective makes a parallel tape lean toward the centre
  double lookahead_u_px = 0.0;  // fitted tape column at the look-ahead row (the intercept)
  double lookahead_v_px = 0.0;  // the look-ahead row
  double confidence = 0.0;      // [0, 1]: share of sampled rows used x straightness of the fit
  int rows_used = 0;            // sampled rows with a plausible run
  int rows_sampled = 0;
  double mean_run_width_px = 0.0;
  double residual_px = 0.0;  // rms distance of the row centroids from the fitted line
  int floor_gray = 0;        // ROI median, the reference brightness
  int threshold_gray = 0;    // pixels below this are tape candidates
  // The line on the floor model (from the same stem rows; meaningful when valid).
  double heading_rad =
      0.0;                 // the tape's direction relative to the body's x axis, + = it runs off to the left
  double lateral_m = 0.0;  // where the tape's centre line passes abeam the body origin, + = left
  double stem_length_m = 0.0;  // how much of it is in view, along the body's x axis (short = noisy heading)
  double stem_far_m = 0.0;     // how far ahead of the body origin it is seen to reach, m
  // A corner: the band turns sideways (independent of `valid`: the stem may already be out of view).
  bool corner = false;
  int corner_side = 0;            // +1 = the tape turns LEFT, -1 = right
  double corner_ahead_m = 0.0;    // the corner (where the centre lines meet), ahead of the body origin, m
  double corner_lateral_m = 0.0;  // + = left of the body's x axis, m
  int corner_rows = 0;            // sampled rows showing the sideways run
};

// Buffers reused across calls.
struct LineWorkspace {
  std::vector<double> row_v;           // image row of each accepted centroid
  std::vector<double> row_u;           // centroid column
  std::vector<double> row_width;       // run width, px
  std::vector<int> row_begin;          // first dark column of the run
  std::vector<int> row_end;            // one past its last
  std::vector<int> row_k;              // sample index of the row (0 = the ROI's bottom sampled row)
  std::vector<std::uint8_t> row_kind;  // stem, sideways or cut by the image edge (line_detect.cpp)
  std::vector<int> stem;               // indices of the band rows that make the line (below any corner)
  std::array<std::uint32_t, 256> histogram{};
};

// Rows [first, last) of an image `height_px` tall that form the region of interest.
std::pair<int, int> line_roi_rows(int height_px, const LinePipelineParams& params);
// The rows detect_line actually reads, bottom to top (a subset of the ROI): a renderer that fills
// only these rows gives the pipeline exactly the same input as a full frame.
void line_sample_rows(int height_px, const LinePipelineParams& params, std::vector<int>& rows);

// `gray` must be CV_8UC1 and non-empty (std::invalid_argument otherwise).
LineMeasurement detect_line(const cv::Mat& gray, const LinePipelineParams& params, LineWorkspace& workspace);
LineMeasurement detect_line(const cv::Mat& gray, const LinePipelineParams& params);

// The floor point seen at pixel (u, v) of a `width_px` x `height_px` image on the pipeline's floor
// model, in the body frame (x ahead of the body origin, y left), or false if the pixel looks at or
// above the horizon.
bool line_floor_point(const LinePipelineParams& params, int width_px, int height_px, double u_px, double v_px,
                      double& x_m, double& y_m);

// Every field required, ranges checked, unknown keys rejected; errors name the field.
LinePipelineParams parse_line_pipeline_params(const JsonObject& o);

}  // namespace s2d
