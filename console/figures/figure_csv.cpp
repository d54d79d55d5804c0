#include "console/figures/figure_csv.hpp"

#include <fmt/format.h>

#include <cmath>

namespace s2d::figures {
namespace {

// fmt's "{}" is the shortest form that reads back exactly; NaN is written empty.
template <class T>
std::string num(T v) {
  return std::isfinite(v) ? fmt::format("{}", v) : std::string();
}

void fit_rows(std::string& out, const char* name, const std::optional<stats::LogisticFit>& fit,
              const std::string& error) {
  if (fit)
    out += fmt::format("{},{},{},{},{},{},{},{},\n", name, num(fit->alpha), num(fit->beta), num(fit->se_alpha),
                       num(fit->se_beta), num(fit->x_star()), fit->n_trials, fit->n_events);
  else
    out += fmt::format("{},,,,,,,,\"{}\"\n", name, error);
}

}  // namespace

std::vector<CsvFile> fig7_csv(const Fig7& f) {
  std::string t = "cell_key,role,cadence,rate_hz,speed_mps,overshoot,n,excluded,rate,wilson95_lo,wilson95_hi\n";
  for (const auto& c : f.cells)
    t += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", c.cell_key, c.role, c.cadence, num(c.rate_hz),
                     num(c.speed_mps), c.overshoot, c.n, c.excluded, num(c.rate), num(c.wilson95.lo),
                     num(c.wilson95.hi));
  return {{"fig7.csv", t}};
}

std::vector<CsvFile> fig8_csv(const Fig8& f) {
  std::string cells = "cell_key,role,cadence,dose_m,overshoot,n,rate,wilson95_lo,wilson95_hi\n";
  for (const auto& c : f.cells)
    cells += fmt::format("{},{},{},{},{},{},{},{},{}\n", c.cell_key, c.role, c.cadence, num(c.dose_m), c.overshoot,
                         c.n, num(c.rate), num(c.wilson95.lo), num(c.wilson95.hi));
  std::string trials = "trial_id,seed,cell_key,role,cadence,dose_m,overshoot\n";
  for (const auto& t : f.trials)
    trials += fmt::format("{},{},{},{},{},{},{}\n", t.trial_id, t.seed, t.cell_key, t.role, t.cadence, num(t.dose_m),
                          t.overshoot);
  std::string fits = "fit,alpha,beta,se_alpha,se_beta,x_star_m,n_trials,n_events,error\n";
  fit_rows(fits, "protocol_clean", f.fit, f.fit_error);
  fit_rows(fits, "with_legacy", f.fit_with_legacy, f.fit_with_legacy_error);
  std::string curve = "fit,dose_m,p\n";
  for (const auto& p : f.curve) curve += fmt::format("protocol_clean,{},{}\n", num(p.dose_m), num(p.p));
  for (const auto& p : f.curve_with_legacy) curve += fmt::format("with_legacy,{},{}\n", num(p.dose_m), num(p.p));
  return {{"fig8.csv", cells}, {"fig8-trials.csv", trials}, {"fig8-fit.csv", fits}, {"fig8-curve.csv", curve}};
}

namespace {
std::string pair_csv(const FigPair& f) {
  std::string t = "cadence,trial_id,seed,cell_key,outcome,chosen_as,four_foot_dwell_s,dwell_t0_s,dwell_t1_s,arrival_t_s,"
      "contact_threshold\n";
  for (const TrialSeries* s : {&f.continuous, &f.settle})
    t += fmt::format("{},{},{},{},{},{},{},{},{},{},{}\n", s->cadence, s->trial_id, s->seed, s->cell_key, s->outcome,
                     s->majority_of, num(s->four_foot_dwell_s), s->dwell ? num(s->dwell->t0_s) : "",
                     s->dwell ? num(s->dwell->t1_s) : "", num(s->arrival_t_s), num(s->contact_threshold));
  return t;
}
}  // namespace

std::vector<CsvFile> fig9_csv(const FigPair& f) {
  std::string t = "cadence,trial_id,t_s,imu_pitch_deg,forward_m\n";
  for (const TrialSeries* s : {&f.continuous, &f.settle})
    for (std::size_t i = 0; i < s->t_s.size(); ++i)
      t += fmt::format("{},{},{},{},{}\n", s->cadence, s->trial_id, num(s->t_s[i]), num(s->pitch_deg[i]),
                       num(s->forward_m[i]));
  return {{"fig9.csv", t}, {"fig9-pair.csv", pair_csv(f)}};
}

std::vector<CsvFile> fig10_csv(const FigPair& f) {
  std::string t = "cadence,trial_id,t_s,foot_force_0,foot_force_1,foot_force_2,foot_force_3\n";
  std::string d = "cadence,trial_id,t0_s,t1_s,dwell_s\n";
  for (const TrialSeries* s : {&f.settle, &f.continuous}) {
    for (std::size_t i = 0; i < s->t_s.size(); ++i)
      t += fmt::format("{},{},{},{},{},{},{}\n", s->cadence, s->trial_id, num(s->t_s[i]), num(s->foot_force[0][i]),
                       num(s->foot_force[1][i]), num(s->foot_force[2][i]), num(s->foot_force[3][i]));
    for (const auto& iv : s->all_four)
      d += fmt::format("{},{},{},{},{}\n", s->cadence, s->trial_id, num(iv.t0_s), num(iv.t1_s), num(iv.t1_s - iv.t0_s));
  }
  return {{"fig10.csv", t}, {"fig10-all-four.csv", d}, {"fig10-pair.csv", pair_csv(f)}};
}

std::vector<CsvFile> fig5_csv(const Fig5& f) {
  std::string t = "length_m,corridor_m,region\n";
  for (std::size_t i = 0; i < f.length_m.size(); ++i)
    for (std::size_t j = 0; j < f.corridor_m.size(); ++j)
      t += fmt::format("{},{},{}\n", num(f.length_m[i]), num(f.corridor_m[j]), region_name(f.region[i][j]));
  std::string p = "what,length_m,corridor_m,width_m,push_m,from\n";
  p += fmt::format("operating_point,{},{},{},{},\"{}; in-place by {}\"\n", num(f.operating_length_m), num(f.operating_corridor_m),
                   num(f.width_m), num(f.push_m), f.operating_from, f.disc_inplace ? "the disc bound" : "the exact sweep");
  for (const auto& b : f.disc_bound)
    p += fmt::format("disc_bound,{},{},{},{},\n", num(b.dose_m), num(b.p), num(f.width_m), num(f.push_m));
  return {{"fig5.csv", t}, {"fig5-lines.csv", p}};
}

std::vector<CsvFile> fig1_csv(const Fig1& f) {
  std::string t = "path,t_s,x_m,y_m\n";
  for (std::size_t i = 0; i < f.truth_t_s.size(); ++i)
    t += fmt::format("true,{},{},{}\n", num(f.truth_t_s[i]), num(f.true_x_m[i]), num(f.true_y_m[i]));
  for (std::size_t i = 0; i < f.odom_t_s.size(); ++i)
    t += fmt::format("odometry,{},{},{}\n", num(f.odom_t_s[i]), num(f.odom_x_m[i]), num(f.odom_y_m[i]));
  std::string info = "trial_id,seed,outcome,chosen_as,course\n";
  info += fmt::format("{},{},{},\"{}\",{}\n", f.trial_id, f.seed, f.outcome, f.chosen_as, f.course.name);
  return {{"fig1.csv", t}, {"fig1-trial.csv", info}};
}

std::vector<CsvFile> figure_csv(const FigureSet& s, const std::string& name) {
  if (name == "fig7" && s.fig7) return fig7_csv(*s.fig7);
  if (name == "fig8" && s.fig8) return fig8_csv(*s.fig8);
  if (name == "fig9" && s.pair) return fig9_csv(*s.pair);
  if (name == "fig10" && s.pair) return fig10_csv(*s.pair);
  if (name == "fig5" && s.fig5) return fig5_csv(*s.fig5);
  if (name == "fig1" && s.fig1) return fig1_csv(*s.fig1);
  return {};
}

}  // namespace s2d::figures
