#include "agent/nav/line/line_detect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "shared/math/vec2.hpp"

namespace s2d {

const char* to_string(LineStatus s) {
  switch (s) {
    case LineStatus::ok:
      return "ok";
    case LineStatus::low_contrast:
      return "low_contrast";
    case LineStatus::too_few_rows:
      return "too_few_rows";
  }
  return "?";
}

std::pair<int, int> line_roi_rows(int height_px, const LinePipelineParams& p) {
  const int first =
      std::clamp(static_cast<int>(std::floor(p.roi_top_fraction * height_px)), 0, height_px - 1);
  return {first, height_px};
}

namespace {

// Row of the k-th sample, k = 0 at the bottom of the ROI.
int sample_row(int first, int last, int count, int k) {
  const double span = static_cast<double>(last - first);
  const int r = last - 1 - static_cast<int>(std::floor((k + 0.5) * span / count));
  return std::clamp(r, first, last - 1);
}

int sample_count(int first, int last, const LinePipelineParams& p) {
  return std::min(p.sample_rows, last - first);
}

// The rows the pipeline reads: `count` rows spread over the ROI [first, last), k = 0 at the bottom.
struct SampleGrid {
  int first = 0;  // the ROI's top row
  int last = 0;   // one past its bottom row
  int count = 0;  // rows sampled
  SampleGrid(int height_px, const LinePipelineParams& p) {
    const auto rows = line_roi_rows(height_px, p);
    first = rows.first;
    last = rows.second;
    count = sample_count(first, last, p);
  }
  int row(int k) const { return sample_row(first, last, count, k); }
};

struct Run {
  int begin = 0;  // first dark column
  int end = 0;    // one past the last
};

// What a band row shows: the tape along the view (stem), the tape across it (sideways), or a narrow run
// cut by the image's edge, whose true width is unknown.
enum RowKind : std::uint8_t { kStem = 0, kSideways = 1, kCut = 2 };

// The pinhole over a level floor: camera frame x right, y down, z along the optical axis, pitched
// down by the calibration's angle at its height. Every image row sees the floor at one distance ahead.
struct FloorModel {
  int width_px;
  double f_px, cx_px, cy_px, sin_pitch, cos_pitch, height_m, ahead_m;
  FloorModel(const LinePipelineParams& p, int width_px, int height_px)
      : width_px(width_px),
        f_px((width_px / 2.0) / std::tan(p.camera_hfov_deg * kPi / 360.0)),
        cx_px((width_px - 1) / 2.0),
        cy_px((height_px - 1) / 2.0),
        sin_pitch(std::sin(p.camera_pitch_down_deg * kPi / 180.0)),
        cos_pitch(std::cos(p.camera_pitch_down_deg * kPi / 180.0)),
        height_m(p.camera_height_m),
        ahead_m(p.camera_ahead_m) {}
  // Length of the viewing ray of row v to the floor, per unit of its z component; <= 0 at or above
  // the horizon.
  double ray_scale(double v_px) const {
    const double down = sin_pitch + (v_px - cy_px) / f_px * cos_pitch;
    return down > 1e-9 ? height_m / down : -1.0;
  }
  double ahead_at(double v_px) const {  // body x of the floor seen by row v (valid rows only)
    const double yc = (v_px - cy_px) / f_px;
    return ahead_m + ray_scale(v_px) * (cos_pitch - yc * sin_pitch);
  }
  double lateral_at(double u_px, double v_px) const { return -ray_scale(v_px) * (u_px - cx_px) / f_px; }
  double tape_px(double width_m, double v_px) const { return width_m * f_px / ray_scale(v_px); }
};

// Reference brightness: the median of the sampled rows. The floor dominates the ROI even when the
// tape crosses it, so the median tracks exposure without being pulled by the tape.
int floor_median_gray(const cv::Mat& gray, const SampleGrid& grid, LineWorkspace& ws) {
  const int w = gray.cols;
  ws.histogram.fill(0);
  for (int k = 0; k < grid.count; ++k) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(grid.row(k));
    for (int u = 0; u < w; ++u) ++ws.histogram[row[u]];
  }
  const std::uint64_t half = (static_cast<std::uint64_t>(grid.count) * w + 1) / 2;
  std::uint64_t acc = 0;
  int median = 0;
  for (; median < 255; ++median) {
    acc += ws.histogram[median];
    if (acc >= half) break;
  }
  return median;
}

// The dark run of one row that continues the band: overlapping `previous` most, or, with no previous
// run, nearest the image centre. Empty (end == begin) when no run qualifies.
Run band_run(const std::uint8_t* row, int w, int threshold, const LinePipelineParams& p, int max_run,
             const Run* previous) {
  Run best;
  double best_score = -1e300;
  int u = 0;
  while (u < w) {
    while (u < w && row[u] >= threshold) ++u;
    if (u >= w) break;
    const int b = u;
    while (u < w && row[u] < threshold) ++u;
    const int width = u - b;
    if (width < p.min_run_px || width > max_run || (b == 0 && u == w)) continue;
    double score;
    if (previous != nullptr) {
      score = std::min(u, previous->end) - std::max(b, previous->begin);  // overlap, px
      if (score <= 0) continue;
    } else {
      score = -std::abs((b + u - 1) / 2.0 - (w - 1) / 2.0);  // nearest the centre
    }
    if (score > best_score) {
      best_score = score;
      best = {b, u};
    }
  }
  return best;
}

// Per sampled row, bottom to top, follow the tape as one connected band: the first row takes the
// plausible dark run nearest the image centre; each later row the run overlapping the last accepted
// one (most overlap wins). Rows with no such run are skipped, up to max_gap_rows in a row (the 3 cm
// gap); after that the band has ended — at a corner, or at the end of the tape — and whatever dark lies
// beyond (the next leg of the course, seen across the floor) is not followed. A run spanning the whole
// row is the dark background off the floor, never tape. Fills the workspace's row_* vectors.
void follow_band(const cv::Mat& gray, const SampleGrid& grid, const LinePipelineParams& p, int threshold,
                 LineWorkspace& ws) {
  const int w = gray.cols;
  ws.row_v.clear();
  ws.row_u.clear();
  ws.row_width.clear();
  ws.row_begin.clear();
  ws.row_end.clear();
  ws.row_k.clear();
  const int max_run = std::max(p.min_run_px, static_cast<int>(std::floor(p.max_run_fraction * w)));
  Run last_run;
  bool have_run = false;
  int misses = 0;
  for (int k = 0; k < grid.count; ++k) {
    const int v = grid.row(k);
    const Run* previous = have_run ? &last_run : nullptr;
    const Run best = band_run(gray.ptr<std::uint8_t>(v), w, threshold, p, max_run, previous);
    if (best.end > best.begin) {
      last_run = best;
      have_run = true;
      misses = 0;
      ws.row_v.push_back(v);
      ws.row_u.push_back((best.begin + best.end - 1) / 2.0);
      ws.row_width.push_back(best.end - best.begin);
      ws.row_begin.push_back(best.begin);
      ws.row_end.push_back(best.end);
      ws.row_k.push_back(k);
    } else if (have_run && ++misses > p.max_gap_rows) {
      break;
    }
  }
}

// The band's sideways block: band rows [first, last] (last < first: none), and whether it makes a corner.
struct SidewaysBlock {
  int first = 0;        // first sideways row of the band
  int last = -1;        // last sideways row of the block
  bool corner = false;  // enough sideways rows, and the band ends there
};

// Split the band: the stem (tape-wide runs) from the bottom up to the first sideways row, then the
// sideways rows (one stem-wide row among them is tolerated), then whatever follows. Only a band that
// ends at its sideways rows is a corner; a tape continuing beyond them is a crossing. A narrow run cut
// by the image's edge is neither: its true width is unknown (the slanted edge of a sideways leg running
// off the view looks like a stem there), so it is left out of both. Fills row_kind and stem.
SidewaysBlock split_band(const LinePipelineParams& p, const FloorModel& floor, LineWorkspace& ws) {
  const int w = floor.width_px;
  const int band = static_cast<int>(ws.row_v.size());
  ws.row_kind.resize(band);
  for (int i = 0; i < band; ++i) {
    const bool wide = ws.row_width[i] > p.sideways_width_ratio * floor.tape_px(p.tape_width_m, ws.row_v[i]);
    ws.row_kind[i] = wide ? kSideways : ws.row_begin[i] == 0 || ws.row_end[i] == w ? kCut : kStem;
  }
  auto kind = [&](int i) { return ws.row_kind[i]; };
  int first_sideways = 0;
  while (first_sideways < band && kind(first_sideways) != kSideways) ++first_sideways;
  int k1 = first_sideways - 1, stem_inside = 0, beyond = 0, sideways_rows = 0;
  bool block_open = true;
  for (int i = first_sideways; i < band; ++i) {
    const std::uint8_t k = kind(i);
    if (block_open) {
      if (k == kSideways) {
        k1 = i;
        ++sideways_rows;
        stem_inside = 0;
      } else if (k == kStem && ++stem_inside > 1) {
        block_open = false;
        beyond = stem_inside;
      }
    } else if (k == kStem) {
      ++beyond;
    }
  }
  ws.stem.clear();
  for (int i = 0; i < (sideways_rows > 0 ? first_sideways : band); ++i)
    if (kind(i) == kStem) ws.stem.push_back(i);
  SidewaysBlock block;
  block.first = first_sideways;
  block.last = k1;
  block.corner = sideways_rows >= p.min_corner_rows && beyond < std::max(p.min_rows, 2);
  return block;
}

// The line u = a + b (v - v_mean) through the stem rows (at least two).
struct Fit {
  double v_mean = 0, u_mean = 0, slope = 0, residual = 0, width_mean = 0;
};
Fit fit_rows(const LineWorkspace& ws) {
  Fit f;
  const int count = static_cast<int>(ws.stem.size());
  for (int i : ws.stem) {
    f.v_mean += ws.row_v[i];
    f.u_mean += ws.row_u[i];
    f.width_mean += ws.row_width[i];
  }
  f.v_mean /= count;
  f.u_mean /= count;
  f.width_mean /= count;
  double svv = 0, svu = 0;
  for (int i : ws.stem) {
    const double dv = ws.row_v[i] - f.v_mean;
    svv += dv * dv;
    svu += dv * (ws.row_u[i] - f.u_mean);
  }
  f.slope = svv > 0 ? svu / svv : 0.0;
  double sse = 0;
  for (int i : ws.stem) {
    const double e = ws.row_u[i] - (f.u_mean + f.slope * (ws.row_v[i] - f.v_mean));
    sse += e * e;
  }
  f.residual = std::sqrt(sse / count);
  return f;
}

// The line through the stem rows (at least two): its image offset, slope and confidence at the
// look-ahead row, and the same line on the floor.
void measure_stem(const LinePipelineParams& p, const FloorModel& floor, const SampleGrid& grid,
                  const LineWorkspace& ws, LineMeasurement& m) {
  const int w = floor.width_px;
  const Fit f = fit_rows(ws);
  m.residual_px = f.residual;
  m.mean_run_width_px = f.width_mean;
  m.lookahead_v_px = grid.first + p.lookahead_fraction * (grid.last - 1 - grid.first);
  m.lookahead_u_px = f.u_mean + f.slope * (m.lookahead_v_px - f.v_mean);
  const double half_width = w / 2.0;
  m.offset = std::clamp(-(m.lookahead_u_px - (w - 1) / 2.0) / half_width, -1.0, 1.0);
  m.slope = f.slope;  // u grows downward-right, so du/dv > 0 means the tape lies further left higher up
  // A straight tape leaves residuals well under its own width; a corner or clutter does not.
  const double straightness = std::clamp(1.0 - m.residual_px / std::max(f.width_mean, 1.0), 0.0, 1.0);
  m.confidence = (static_cast<double>(m.rows_used) / grid.count) * straightness;
  // The same line on the floor: its lowest and highest stem points.
  const double v0 = ws.row_v[ws.stem.front()], v1 = ws.row_v[ws.stem.back()];
  const double u0 = f.u_mean + f.slope * (v0 - f.v_mean), u1 = f.u_mean + f.slope * (v1 - f.v_mean);
  const double x0 = floor.ahead_at(v0), y0 = floor.lateral_at(u0, v0);
  const double x1 = floor.ahead_at(v1), y1 = floor.lateral_at(u1, v1);
  if (x1 - x0 > 1e-6) {
    const double b = (y1 - y0) / (x1 - x0);
    m.heading_rad = std::atan(b);
    m.lateral_m = y0 - b * x0;
    m.stem_length_m = x1 - x0;
  }
  m.stem_far_m = x1;
  m.valid = true;
  m.status = LineStatus::ok;
}

// The sideways rows of `block`, if they make a corner: its side, distance and lateral place.
void measure_corner(const LinePipelineParams& p, const FloorModel& floor, const SampleGrid& grid,
                    const LineWorkspace& ws, const SidewaysBlock& block, LineMeasurement& m) {
  const int w = floor.width_px, n = grid.count, k0 = block.first, k1 = block.last;
  const bool stem = !ws.stem.empty();  // all stem rows lie below the corner
  // Side: which way the sideways run reaches beyond the stem (or, with no stem in view, which image
  // edge it runs off, else which half it lies in).
  int votes = 0;
  for (int i = k0; i <= k1; ++i) {
    if (ws.row_kind[i] != kSideways) continue;
    ++m.corner_rows;
    const double half = floor.tape_px(p.tape_width_m, ws.row_v[i]) / 2.0;
    double ref;  // the stem's column at this row
    if (stem) {
      ref = ws.row_u[ws.stem.back()];
    } else {
      const bool left_edge = ws.row_begin[i] == 0, right_edge = ws.row_end[i] == w;
      if (left_edge != right_edge) {
        votes += left_edge ? 1 : -1;
        continue;
      }
      ref = ws.row_u[i] > (w - 1) / 2.0 ? ws.row_begin[i] + half : ws.row_end[i] - half;
    }
    const double left = (ref - half) - ws.row_begin[i], right = ws.row_end[i] - (ref + half);
    votes += left > right ? 1 : -1;
  }
  if (votes == 0) return;
  m.corner_side = votes > 0 ? 1 : -1;
  // Distance: the sideways run's near and far edges lie between its outermost rows and the sampled
  // rows beyond them; the corner is midway (each edge is half a tape width from it).
  auto sample_v = [&](int k) { return static_cast<double>(grid.row(k)); };
  const int s0 = ws.row_k[k0], s1 = ws.row_k[k1];
  const bool near_seen = s0 > 0, far_seen = s1 + 1 < n && floor.ray_scale(sample_v(s1 + 1)) > 0;
  const double x_near = floor.ahead_at(near_seen ? (ws.row_v[k0] + sample_v(s0 - 1)) / 2.0 : sample_v(0));
  const double x_far = far_seen ? floor.ahead_at((ws.row_v[k1] + sample_v(s1 + 1)) / 2.0) : 0.0;
  if (near_seen && far_seen)
    m.corner_ahead_m = (x_near + x_far) / 2.0;
  else if (far_seen)
    m.corner_ahead_m = x_far - p.tape_width_m / 2.0;
  else
    m.corner_ahead_m = x_near + p.tape_width_m / 2.0;
  // Lateral place: the stem's centre line at the corner, or the end of the sideways run it comes from.
  if (m.valid) {
    m.corner_lateral_m = m.lateral_m + std::tan(m.heading_rad) * m.corner_ahead_m;
  } else {
    const double v = ws.row_v[k0], half = floor.tape_px(p.tape_width_m, v) / 2.0;
    const double u = m.corner_side < 0 ? ws.row_begin[k0] + half : ws.row_end[k0] - half;
    m.corner_lateral_m = floor.lateral_at(u, v);
  }
  m.corner = true;
}

}  // namespace

LineMeasurement detect_line(const cv::Mat& gray, const LinePipelineParams& p, LineWorkspace& ws) {
  if (gray.empty() || gray.type() != CV_8UC1)
    throw std::invalid_argument("detect_line: expected a non-empty 8-bit single-channel (CV_8UC1) image");
  LineMeasurement m;
  const SampleGrid grid(gray.rows, p);
  m.rows_sampled = grid.count;

  const int median = floor_median_gray(gray, grid, ws);
  m.floor_gray = median;
  const int threshold =
      std::min(static_cast<int>(std::floor(p.dark_ratio * median)), median - p.min_contrast_gray);
  m.threshold_gray = std::max(threshold, 0);
  if (threshold <= 0) {
    m.status = LineStatus::low_contrast;
    return m;
  }

  follow_band(gray, grid, p, threshold, ws);
  const FloorModel floor(p, gray.cols, gray.rows);
  const SidewaysBlock block = split_band(p, floor, ws);
  m.rows_used = static_cast<int>(ws.stem.size());
  if (m.rows_used >= std::max(p.min_rows, 2))
    measure_stem(p, floor, grid, ws, m);
  else
    m.status = LineStatus::too_few_rows;
  if (block.corner) measure_corner(p, floor, grid, ws, block, m);
  return m;
}

void line_sample_rows(int height_px, const LinePipelineParams& p, std::vector<int>& rows) {
  const auto [first, last] = line_roi_rows(height_px, p);
  const int n = sample_count(first, last, p);
  rows.resize(n);
  for (int k = 0; k < n; ++k) rows[k] = sample_row(first, last, n, k);
}

bool line_floor_point(const LinePipelineParams& params, int width_px, int height_px, double u_px, double v_px,
                      double& x_m, double& y_m) {
  const FloorModel floor(params, width_px, height_px);
  if (floor.ray_scale(v_px) <= 0) return false;
  x_m = floor.ahead_at(v_px);
  y_m = floor.lateral_at(u_px, v_px);
  return true;
}

LineMeasurement detect_line(const cv::Mat& gray, const LinePipelineParams& params) {
  LineWorkspace ws;
  return detect_line(gray, params, ws);
}

}  // namespace s2d
