// The paper's figures as data, computed from a trial store: one struct per figure holding exactly the
// series its picture draws and its CSV lists (figure_csv.hpp), so the two cannot disagree. Pure: no
// ImGui, no GL (figure_draw.hpp draws these with the plot engine).
//
// Where a figure's data are missing from the store (no 15 Hz pair, no end-to-end trial, ...) the
// figure is absent and `skipped` says why, in a sentence a user can act on.
#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "db/store/trial_store.hpp"
#include "shared/analysis/stats/stats.hpp"
#include "shared/course/course.hpp"

namespace s2d::figures {

// ---- Figure 7: overshoot rate per cell, both arms, Wilson 95% ----------------------------------
// One Table 8 cell (matrix and sensitivity roles) counted by the trace criterion: the same counts
// and intervals as `s2d report`'s Table 8.
struct OvershootCell {
  std::string cell_key;
  std::string role;     // matrix | sensitivity
  std::string cadence;  // continuous | settle
  double rate_hz = 0;
  double speed_mps = 0;
  std::int64_t overshoot = 0;  // trace criterion: overshoot
  std::int64_t n = 0;          // trace criterion: overshoot or safe
  std::int64_t excluded = 0;   // unscorable or unlabelled
  double rate = 0;             // overshoot / n
  stats::Interval wilson95;    // of the rate
};
struct Fig7 {
  std::vector<OvershootCell> cells;  // in the campaigns' cell order
};

// ---- Figure 8: dose-response over x = v / f --------------------------------------------------
struct DoseCell {
  std::string cell_key;
  std::string role;     // matrix | sensitivity | legacy
  std::string cadence;  // continuous | settle
  double dose_m = 0;    // x = v / f, m per control period
  std::int64_t overshoot = 0, n = 0;
  double rate = 0;
  stats::Interval wilson95;
};
// A scorable stair trial at its dose (overshoot 1 or 0), both arms, every stair role.
struct DoseTrial {
  std::int64_t trial_id = 0;
  std::int64_t seed = 0;
  std::string cell_key;
  std::string role;
  std::string cadence;
  double dose_m = 0;
  int overshoot = 0;
};
struct CurvePoint {
  double dose_m = 0;
  double p = 0;  // the fit's P(overshoot | x)
};
struct Fig8 {
  std::vector<DoseCell> cells;
  std::vector<DoseTrial> trials;
  // The protocol-clean fit: the continuous matrix and sensitivity cells (the report's H1 fit).
  std::optional<stats::LogisticFit> fit;
  std::string fit_error;
  // The sensitivity fit: the same plus the legacy batch (absent without one).
  std::optional<stats::LogisticFit> fit_with_legacy;
  std::string fit_with_legacy_error;
  std::vector<CurvePoint> curve, curve_with_legacy;  // sampled over [dose_min, dose_max]
  double dose_min_m = 0, dose_max_m = 0;             // the x range drawn
};

// ---- Figures 9 and 10: the representative 15 Hz pair ----------------------------------------
// Representative, deterministically: of each arm's cell at the rate (matrix role), the trace
// criterion's majority outcome (overshoot or safe; a tie goes to overshoot), and of the trials with
// that outcome the lowest seed (then the lowest trial id).
struct TrialSeries {
  std::int64_t trial_id = 0;
  std::int64_t seed = 0;
  std::string cell_key;
  std::string cadence;
  std::string outcome;          // the trace criterion's label
  std::string majority_of;      // e.g. "overshoot in 7 of 13 scorable"
  std::vector<double> t_s;      // telemetry rows, trial time
  std::vector<float> pitch_deg;          // imu_pitch_deg, + nose down
  std::vector<float> forward_m;          // odometry displacement along the start heading
  std::vector<float> foot_force[4];      // foot_force[0..3], sensor units
  double contact_threshold = 0;          // the trial's own stair contact threshold
  double nose_down_deg = 0;              // the trace criterion's +12 deg
  double four_foot_dwell_s = 0;          // the trace criterion's longest all-four dwell
  struct Interval {
    double t0_s, t1_s;
  };
  std::vector<Interval> all_four;        // every stretch with all four channels above the threshold
  double arrival_t_s = -1;               // the stair detector's arrival (UP ended), -1 if never
  // The all-four stretch the dwell was read from: the longest one ending after the arrival, cut at
  // the summit turn (the criterion's window), when the trace criterion found a dwell.
  std::optional<Interval> dwell;
};
struct FigPair {
  double rate_hz = 0;
  TrialSeries continuous, settle;
};

// ---- Figure 5: corner-turn feasibility regions ------------------------------------------------
struct Fig5 {
  double width_m = 0;  // footprint width W, fixed
  double push_m = 0;   // push D of the split turn
  std::vector<double> length_m;    // grid L values
  std::vector<double> corridor_m;  // grid C values
  // region[i][j] at (length_m[i], corridor_m[j]): 0 in-place feasible, 1 split-turn only, 2 neither
  std::vector<std::vector<int>> region;
  double operating_length_m = 0;    // the course's robot
  double operating_corridor_m = 0;  // the course's corridor
  std::string operating_from;       // where the operating point came from
  bool disc_inplace = false;        // in-place regions by the disc bound (the paper's), else the exact sweep
  std::vector<CurvePoint> disc_bound;  // the paper's solid curve: c = sqrt(L^2+W^2) / (2 (2 - sqrt 2)); dose_m holds L, p holds c
};
const char* region_name(int region);

// ---- Figure 1: the course plan with an end-to-end trial's paths --------------------------------
struct Fig1 {
  Course course;
  std::int64_t trial_id = 0;
  std::int64_t seed = 0;
  std::string outcome;  // ground truth
  std::string chosen_as;
  std::vector<double> truth_t_s;
  std::vector<float> true_x_m, true_y_m;  // ground truth, world frame
  std::vector<double> odom_t_s;
  std::vector<float> odom_x_m, odom_y_m;  // odometry anchored at the first true pose, world frame
  double footprint_length_m = 0, footprint_width_m = 0;
};

// ---- all of them --------------------------------------------------------------------------------
struct FigureOptions {
  std::optional<std::string> campaign;  // none: every campaign in the store
  double pair_rate_hz = 15.0;           // Figures 9 and 10
  int grid_length_steps = 41;           // Figure 5
  int grid_corridor_steps = 41;
  bool disc_inplace = false;  // Figure 5: in-place feasibility by the paper's disc bound, not the exact sweep
};

struct FigureSet {
  std::string db_path;
  std::optional<std::string> campaign;
  std::int64_t trials_read = 0;  // finished trials in described cells of the campaigns read
  std::optional<Fig7> fig7;
  std::optional<Fig8> fig8;
  std::optional<FigPair> pair;  // Figures 9 and 10
  std::optional<Fig5> fig5;
  std::optional<Fig1> fig1;
  std::map<std::string, std::string> skipped;  // figure name (fig7, ...) -> why it has no data
};

// The figure names in the order they are written.
const std::vector<std::string>& figure_names();

// Reads the store (read-only use); throws ConfigError for an unknown campaign. `with_fig5`: the
// feasibility grid (store-independent, ~a second) is computed only when asked.
FigureSet compute_figures(const db::TrialStore& store, const FigureOptions& o, bool with_fig5 = true);

// The pieces, for tests and the study view.
Fig5 feasibility_figure(double length_m, double width_m, double corridor_m, double push_m, const std::string& from,
                        int length_steps, int corridor_steps, bool disc_inplace = false);

}  // namespace s2d::figures
