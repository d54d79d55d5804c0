// The line-following module's image half (paper Section 4.1, "line.cpp v3"): the dark tape's centre
// line in a lower-half region of interest of the camera image, as a horizontal offset and a slope.
// Classical ROI thresholding: the threshold follows the ROI's own median brightness, so a change of
// exposure moves both together; a minimum contrast keeps an empty floor from producing a line. The
// tape is followed up the image from the bottom as one connected band of per-row dark runs (so the
// next leg of the course, seen across the floor, is not mistaken for it), and a least-squares line
// through the runs' centres gives the offset at a look-ahead row and the slope.
// Only `sample_rows` rows of the ROI are read (line_sample_rows), so a renderer may fill only those.
// Pure: no I/O, no threads; with a caller-owned workspace it allocates nothing after the first call.
#pragma once
#include <array>
#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <utility>
#include <vector>

#include "shared/core/json_reader.hpp"

namespace s2d {

struct LinePipelineParams {
  double roi_top_fraction = 0.5;    // ROI = rows [fraction * height, height): the lower half
  int sample_rows = 24;             // rows scanned, evenly spaced over the ROI
  double lookahead_fraction = 0.5;  // where the offset is read: 0 = ROI top row, 1 = ROI bottom row
  double dark_ratio = 0.5;          // tape pixels are darker than this fraction of the ROI's median
  int min_contrast_gray = 50;       // ... and at least this many grey levels below the median
  int min_run_px = 4;               // narrower dark runs are noise
  double max_run_fraction = 0.8;    // wider runs (fraction of the image width) are not tape (a corner's
                                    // sideways run reaches ~0.6; a dark off-floor band spans the row)
  int min_rows = 6;                 // sampled rows that must show the tape for a valid line
  int max_gap_rows = 4;             // sampled rows without tape tolerated inside the band (the 3 cm gap
                                    // covers up to 3 at the ROI's bottom); more ends the band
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
};

// Buffers reused across calls.
struct LineWorkspace {
  std::vector<double> row_v;      // image row of each accepted centroid
  std::vector<double> row_u;      // centroid column
  std::vector<double> row_width;  // run width, px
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

// Every field required, ranges checked, unknown keys rejected; errors name the field.
LinePipelineParams parse_line_pipeline_params(const JsonObject& o);

}  // namespace s2d
