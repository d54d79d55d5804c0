#include "shared/analysis/labels/stair_labels.hpp"

#include <algorithm>

#include "shared/trace/sub_states.hpp"

namespace s2d {
namespace {

bool in_stair(const TelemetrySample& s) {
  return s.upper_state == UpperState::STAIR_TRAVERSAL;
}
StairPhase phase(const TelemetrySample& s) {
  return static_cast<StairPhase>(s.sub_state);
}

bool commands_rest(const TelemetrySample& s) {
  return s.cmd_vx_mps == 0.0f && s.cmd_vy_mps == 0.0f && s.cmd_vyaw_rps == 0.0f;
}

// The first sample of the run of zero-motion commands in UP that ends at the arrival at t_s (t_s
// itself if the robot was still commanded to move there).
double rest_start_t_s(const std::vector<TelemetrySample>& tel, double t_s) {
  std::size_t i = 0;
  while (i < tel.size() && tel[i].t_s < t_s) ++i;
  double start = t_s;
  while (i > 0 && in_stair(tel[i - 1]) && phase(tel[i - 1]) == StairPhase::UP && commands_rest(tel[i - 1])) {
    --i;
    start = tel[i].t_s;
  }
  return start;
}

}  // namespace

double four_foot_dwell_s(const std::vector<TelemetrySample>& tel, double t0, double t1, double threshold) {
  double best = 0.0, since = -1.0, last_t = t0;
  for (const auto& s : tel) {
    if (s.t_s < t0) continue;
    if (s.t_s > t1) break;
    const bool all =
        std::all_of(s.foot_force.begin(), s.foot_force.end(), [&](float f) { return f > threshold; });
    if (all) {
      if (since < 0) since = s.t_s;
      best = std::max(best, s.t_s - since);
    } else {
      since = -1.0;
    }
    last_t = s.t_s;
  }
  (void)last_t;
  return best;
}

StairTraceLabel stair_trace_label(const std::vector<TelemetrySample>& tel, const StairCriterion& c) {
  StairTraceLabel l;
  for (const auto& s : tel) {
    if (!in_stair(s)) {
      if (l.stair_seen && l.summit_end_t_s < 0) l.summit_end_t_s = s.t_s;  // left the stair early
      continue;
    }
    if (!l.stair_seen) {
      l.stair_seen = true;
      l.stair_start_t_s = s.t_s;
    }
    const StairPhase ph = phase(s);
    if (l.arrival_t_s < 0 && ph != StairPhase::UP) l.arrival_t_s = s.t_s;
    if (l.summit_end_t_s < 0 &&
        (ph == StairPhase::SUMMIT_TURN || ph == StairPhase::DOWN || ph == StairPhase::EXIT))
      l.summit_end_t_s = s.t_s;
    if (ph == StairPhase::UP) l.min_pitch_deg = std::min(l.min_pitch_deg, double(s.imu_pitch_deg));
  }
  if (!l.stair_seen) return l;
  const double end = l.summit_end_t_s >= 0 ? l.summit_end_t_s : tel.back().t_s;
  if (l.summit_end_t_s < 0) l.summit_end_t_s = end;
  for (const auto& s : tel) {
    if (s.t_s < l.stair_start_t_s) continue;
    if (s.t_s >= end && s.t_s != tel.back().t_s) break;
    l.max_nose_down_deg = std::max(l.max_nose_down_deg, double(s.imu_pitch_deg));
  }
  // The top-platform dwell starts when the robot came to rest for the decision: under the cadence
  // the arrival is judged in a stop the robot already stands in (Figure 10's ~4 s spans that stop
  // and the summit hold); a continuous climb decides on the move, so its window opens at the
  // arrival itself. A trial that never declared arrival is read over its whole stair segment.
  const double dwell_from = l.arrival_t_s >= 0 ? rest_start_t_s(tel, l.arrival_t_s) : l.stair_start_t_s;
  l.four_foot_dwell_s = four_foot_dwell_s(tel, dwell_from, end, c.contact_threshold);
  l.overshoot_pitch_only = l.max_nose_down_deg > c.nose_down_deg;
  l.overshoot = l.overshoot_pitch_only && l.four_foot_dwell_s < c.dwell_s;
  return l;
}

std::optional<std::string> stair_truth_outcome(const std::vector<TelemetrySample>& tel,
                                               const std::vector<TruthSample>& truth) {
  const std::size_t n = std::min(tel.size(), truth.size());
  bool seen = false, fell = false;
  int top = -1;
  for (std::size_t i = 0; i < n; ++i)
    top = std::max<int>(top, *std::max_element(truth[i].foot_level.begin(), truth[i].foot_level.end()));
  double hold_end_on_top = -1;  // 1 on top, 0 not, -1 unknown
  bool summit = true;
  bool front_on_top = false;     // both front feet have stood on the top level
  bool stepped_off = false;      // a front foot went down the far side before the summit turn
  bool rested_off = false;       // ... and was still there when the hold ended or the turn began
  bool fell_off = false;         // the robot fell after a front foot stepped off
  bool prev_off = false;         // a front foot was down the far side at the previous sample
  for (std::size_t i = 0; i < n; ++i) {
    const auto& s = tel[i];
    const auto& g = truth[i];
    if (in_stair(s)) seen = true;
    if (!seen) continue;
    const StairPhase ph = phase(s);
    const bool summit_before = summit;
    if (in_stair(s) && (ph == StairPhase::SUMMIT_TURN || ph == StairPhase::DOWN || ph == StairPhase::EXIT))
      summit = false;
    if (summit_before && !summit && prev_off) rested_off = true;  // turning with a foot off the edge
    // Before the summit turn a front foot below the top is still climbing, unless the front feet are
    // past the top's far edge, or both have stood on the top and their row is within a tread of the
    // far edge: then one stepped off it. A foot that slips back off the near edge while climbing is
    // not an overshoot. Neither is a foot that dips over the far edge as the robot stops and is set
    // back on the top by the stance's squaring step: the arrival still ends in a stable four-foot
    // stance on the top (Section 5.4). It is one if the robot falls or comes to rest with it there.
    constexpr float kFarEdgeTread_m = 0.10f;  // the stepped platform's tread (course.json: 10 cm)
    const bool front_below = g.foot_level[kFR] < top || g.foot_level[kFL] < top;
    const bool off = summit && front_below && (g.far_edge_m < 0.0f || (front_on_top && g.far_edge_m < kFarEdgeTread_m));
    if (off) stepped_off = true;
    if (summit && g.foot_level[kFR] == top && g.foot_level[kFL] == top) front_on_top = true;
    if (g.fall) {
      if (!fell && summit && stepped_off) fell_off = true;  // a later fall (turning, descending) is a fall
      fell = true;
    }
    // The arrival hold ends when SUMMIT_STOP is left; the robot stands still then.
    if (hold_end_on_top < 0 && i > 0 && in_stair(tel[i - 1]) &&
        phase(tel[i - 1]) == StairPhase::SUMMIT_STOP && !(in_stair(s) && ph == StairPhase::SUMMIT_STOP)) {
      hold_end_on_top = truth[i - 1].on_top ? 1 : 0;
      if (prev_off) rested_off = true;
    }
    prev_off = off;
  }
  if (summit && prev_off) rested_off = true;  // the trial ended standing over the edge
  const bool overshoot = fell_off || rested_off;
  if (!seen) return std::nullopt;
  if (overshoot) return std::string("overshoot");
  if (fell) return std::string("fall");
  if (hold_end_on_top == 0) return std::string("non_arrival");
  if (hold_end_on_top < 0) {
    // The trial ended before the hold did: judge on the last pose.
    if (!truth[n - 1].on_top) return std::string("non_arrival");
  }
  return std::string("safe");
}

}  // namespace s2d
