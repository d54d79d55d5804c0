#include "agent/nav/line/line_detect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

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

struct Run {
  int begin = 0;  // first dark column
  int end = 0;    // one past the last
};

}  // namespace

LineMeasurement detect_line(const cv::Mat& gray, const LinePipelineParams& p, LineWorkspace& ws) {
  if (gray.empty() || gray.type() != CV_8UC1)
    throw std::invalid_argument("detect_line: expected a non-empty 8-bit single-channel (CV_8UC1) image");
  LineMeasurement m;
  const int w = gray.cols;
  const auto [first, last] = line_roi_rows(gray.rows, p);
  const int n = sample_count(first, last, p);
  m.rows_sampled = n;

  // Reference brightness: the median of the sampled rows. The floor dominates the ROI even when the
  // tape crosses it, so the median tracks exposure without being pulled by the tape.
  ws.histogram.fill(0);
  for (int k = 0; k < n; ++k) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(sample_row(first, last, n, k));
    for (int u = 0; u < w; ++u) ++ws.histogram[row[u]];
  }
  const std::uint64_t half = (static_cast<std::uint64_t>(n) * w + 1) / 2;
  std::uint64_t acc = 0;
  int median = 0;
  for (; median < 255; ++median) {
    acc += ws.histogram[median];
    if (acc >= half) break;
  }
  m.floor_gray = median;
  const int threshold =
      std::min(static_cast<int>(std::floor(p.dark_ratio * median)), median - p.min_contrast_gray);
  m.threshold_gray = std::max(threshold, 0);
  if (threshold <= 0) {
    m.status = LineStatus::low_contrast;
    return m;
  }

  // Per sampled row, bottom to top, follow the tape as one connected band: the first row takes the
  // plausible dark run nearest the image centre; each later row the run overlapping the last accepted
  // one (most overlap wins). Rows with no such run are skipped, up to max_gap_rows in a row (the 3 cm
  // gap); after that the band has ended — at a corner, or at the end of the tape — and whatever dark lies
  // beyond (the next leg of the course, seen across the floor) is not followed.
  ws.row_v.clear();
  ws.row_u.clear();
  ws.row_width.clear();
  const int max_run = std::max(p.min_run_px, static_cast<int>(std::floor(p.max_run_fraction * w)));
  Run last_run;
  bool have_run = false;
  int misses = 0;
  for (int k = 0; k < n; ++k) {
    const int v = sample_row(first, last, n, k);
    const std::uint8_t* row = gray.ptr<std::uint8_t>(v);
    Run best;
    double best_score = -1e300;
    int u = 0;
    while (u < w) {
      while (u < w && row[u] >= threshold) ++u;
      if (u >= w) break;
      const int b = u;
      while (u < w && row[u] < threshold) ++u;
      const int width = u - b;
      if (width < p.min_run_px || width > max_run) continue;
      double score;
      if (have_run) {
        score = std::min(u, last_run.end) - std::max(b, last_run.begin);  // overlap, px
        if (score <= 0) continue;
      } else {
        score = -std::abs((b + u - 1) / 2.0 - (w - 1) / 2.0);  // nearest the centre
      }
      if (score > best_score) {
        best_score = score;
        best = {b, u};
      }
    }
    if (best.end > best.begin) {
      last_run = best;
      have_run = true;
      misses = 0;
      ws.row_v.push_back(v);
      ws.row_u.push_back((best.begin + best.end - 1) / 2.0);
      ws.row_width.push_back(best.end - best.begin);
    } else if (have_run && ++misses > p.max_gap_rows) {
      break;
    }
  }
  m.rows_used = static_cast<int>(ws.row_v.size());
  if (m.rows_used < std::max(p.min_rows, 2)) {
    m.status = LineStatus::too_few_rows;
    return m;
  }

  // Least squares u = a + b (v - v_mean); rows are distinct, so the fit is well posed.
  double v_mean = 0, u_mean = 0, width_mean = 0;
  for (int i = 0; i < m.rows_used; ++i) {
    v_mean += ws.row_v[i];
    u_mean += ws.row_u[i];
    width_mean += ws.row_width[i];
  }
  v_mean /= m.rows_used;
  u_mean /= m.rows_used;
  width_mean /= m.rows_used;
  double svv = 0, svu = 0;
  for (int i = 0; i < m.rows_used; ++i) {
    const double dv = ws.row_v[i] - v_mean;
    svv += dv * dv;
    svu += dv * (ws.row_u[i] - u_mean);
  }
  const double b = svu / svv;
  double sse = 0;
  for (int i = 0; i < m.rows_used; ++i) {
    const double e = ws.row_u[i] - (u_mean + b * (ws.row_v[i] - v_mean));
    sse += e * e;
  }
  m.residual_px = std::sqrt(sse / m.rows_used);
  m.mean_run_width_px = width_mean;

  m.lookahead_v_px = first + p.lookahead_fraction * (last - 1 - first);
  m.lookahead_u_px = u_mean + b * (m.lookahead_v_px - v_mean);
  const double half_width = w / 2.0;
  m.offset = std::clamp(-(m.lookahead_u_px - (w - 1) / 2.0) / half_width, -1.0, 1.0);
  m.slope = b;  // u grows downward-right, so du/dv > 0 means the tape lies further left higher up
  // A straight tape leaves residuals well under its own width; a corner or clutter does not.
  const double straightness = std::clamp(1.0 - m.residual_px / std::max(width_mean, 1.0), 0.0, 1.0);
  m.confidence = (static_cast<double>(m.rows_used) / n) * straightness;
  m.valid = true;
  m.status = LineStatus::ok;
  return m;
}

void line_sample_rows(int height_px, const LinePipelineParams& p, std::vector<int>& rows) {
  const auto [first, last] = line_roi_rows(height_px, p);
  const int n = sample_count(first, last, p);
  rows.resize(n);
  for (int k = 0; k < n; ++k) rows[k] = sample_row(first, last, n, k);
}

LineMeasurement detect_line(const cv::Mat& gray, const LinePipelineParams& params) {
  LineWorkspace ws;
  return detect_line(gray, params, ws);
}

LinePipelineParams parse_line_pipeline_params(const JsonObject& o) {
  o.only_keys({"roi_top_fraction", "sample_rows", "lookahead_fraction", "dark_ratio", "min_contrast_gray",
               "min_run_px", "max_run_fraction", "min_rows", "max_gap_rows"});
  LinePipelineParams p;
  p.roi_top_fraction = o.number("roi_top_fraction", 0.0, 0.95);
  p.sample_rows = o.integer("sample_rows", 2, 4096);
  p.lookahead_fraction = o.number("lookahead_fraction", 0.0, 1.0);
  p.dark_ratio = o.number("dark_ratio", 0.05, 0.95);
  p.min_contrast_gray = o.integer("min_contrast_gray", 1, 254);
  p.min_run_px = o.integer("min_run_px", 1, 4096);
  p.max_run_fraction = o.number("max_run_fraction", 0.01, 1.0);
  p.min_rows = o.integer("min_rows", 2, 4096);
  p.max_gap_rows = o.integer("max_gap_rows", 0, 4096);
  if (p.min_rows > p.sample_rows)
    o.fail("min_rows", fmt::format("{} exceeds sample_rows ({}): no image could give a valid line",
                                   p.min_rows, p.sample_rows));
  return p;
}

}  // namespace s2d
