// `s2d figures` and the study view against the store they are drawn from. A small real campaign
// (the ablation preset, 2 trials a cell, and one end-to-end trial) is recorded once by the built
// `s2d`; each figure's CSV is then recomputed from the store's trials and labels through the store
// API and the report, the Wilson bounds are compared with R, and Figure 7's PNG is checked at the
// pixels its own plot transform predicts.
#include <fmt/format.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "console/app/actions.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/study_actions.hpp"
#include "console/figures/figure_csv.hpp"
#include "console/figures/figure_files.hpp"
#include "console/figures/study_poller.hpp"
#include "console/report/report.hpp"
#include "shared/analysis/feasibility/feasibility.hpp"
#include "shared/analysis/labels/stair_labels.hpp"
#include "shared/core/error.hpp"

namespace fs = std::filesystem;
using namespace s2d;

namespace {

struct CliRun {
  int code = -1;
  std::string out;
};
CliRun run(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string(S2D_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p)) r.out += buf;
  const int st = p ? pclose(p) : -1;
  r.code = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

using Row = std::map<std::string, std::string>;
std::vector<Row> read_csv(const fs::path& p) {
  std::ifstream in(p);
  EXPECT_TRUE(in.good()) << p;
  std::string line;
  std::getline(in, line);
  std::vector<std::string> head;
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) head.push_back(f);
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    Row r;
    std::size_t i = 0, at = 0;
    while (i < head.size()) {  // fields never hold commas except quoted text at the end
      std::string f;
      if (at < line.size() && line[at] == '"') {
        const auto end = line.find('"', at + 1);
        f = line.substr(at + 1, end - at - 1);
        at = end + 2;
      } else {
        const auto end = line.find(',', at);
        f = line.substr(at, end == std::string::npos ? std::string::npos : end - at);
        at = end == std::string::npos ? line.size() + 1 : end + 1;
      }
      r[head[i++]] = f;
    }
    rows.push_back(r);
  }
  return rows;
}
double d(const Row& r, const char* k) { return std::stod(r.at(k)); }
float f32(const Row& r, const char* k) { return std::stof(r.at(k)); }
std::int64_t i64(const Row& r, const char* k) { return std::stoll(r.at(k)); }

// ctest runs every test case in a process of its own: the campaign is recorded once per build of
// `s2d` into the build folder (under a lock, renamed into place whole) and reused, read-only.
std::string shared_store() {
  const fs::path store = fs::path(S2D_BINARY_DIR) / "tests" / "figures-fixture.sqlite";
  fs::create_directories(store.parent_path());
  const auto fresh = [&] {
    std::error_code ec;
    return fs::exists(store, ec) && fs::last_write_time(store, ec) >= fs::last_write_time(S2D_CLI, ec);
  };
  if (fresh()) return store.string();
  const int lock = ::open((store.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
  ::flock(lock, LOCK_EX);
  if (!fresh()) {
    const fs::path tmp = store.string() + fmt::format(".{}.tmp", ::getpid());
    fs::remove(tmp);
    const CliRun a = run(fmt::format("campaign run --preset ablation --n-per-cell 2 --jobs 2 --quiet --name abl --db {}",
                                     tmp.string()));
    const CliRun e = run(fmt::format("campaign run --preset e2e --n-per-cell 1 --jobs 1 --quiet --name e2e --db {}",
                                     tmp.string()));
    EXPECT_EQ(a.code, 0) << a.out;
    EXPECT_EQ(e.code, 0) << e.out;
    if (a.code == 0 && e.code == 0) fs::rename(tmp, store);
  }
  ::flock(lock, LOCK_UN);
  ::close(lock);
  return fresh() ? store.string() : std::string();
}

class Figures : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / fmt::format("s2d-figures-{}", ::getpid());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    db_ = shared_store();
    ASSERT_FALSE(db_.empty());
    const CliRun f = run(fmt::format("figures --db {} --out {} --grid 11 --size 1000x700", db_, (dir_ / "out").string()));
    ASSERT_EQ(f.code, 0) << f.out;
    cli_out_ = f.out;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path out(const char* name) { return dir_ / "out" / name; }
  static db::TrialStore store() { return db::TrialStore::open(db_, db::TrialStore::Access::read_only); }

  static fs::path dir_;
  static std::string db_, cli_out_;
};
fs::path Figures::dir_;
std::string Figures::db_, Figures::cli_out_;

TEST_F(Figures, EveryFigureIsWrittenWithItsCsv) {
  for (const char* f : {"fig1.png", "fig5.png", "fig7.png", "fig8.png", "fig9.png", "fig10.png", "fig7.csv",
                        "fig8.csv", "fig8-fit.csv", "fig9.csv", "fig10.csv", "fig5.csv", "fig1.csv"})
    EXPECT_TRUE(fs::is_regular_file(out(f))) << f << "\n" << cli_out_;
  EXPECT_EQ(cli_out_.find("skipped"), std::string::npos) << cli_out_;
}

// Figure 7's counts and Wilson bounds are the report's Table 8 cells.
TEST_F(Figures, Fig7IsTheReportsTable8) {
  const auto st = store();
  const campaign::Report rep = campaign::build_report(st, campaign::load_study(st));
  ASSERT_TRUE(rep.ablation.trace) << rep.ablation.trace_error;
  const auto rows = read_csv(out("fig7.csv"));
  ASSERT_EQ(rows.size(), rep.ablation.trace->cells.size());
  for (const auto& c : rep.ablation.trace->cells) {
    const std::string cadence = stats::to_string(c.cell.cadence);
    const auto row = std::find_if(rows.begin(), rows.end(), [&](const Row& r) {
      return d(r, "rate_hz") == c.cell.rate_hz && d(r, "speed_mps") == c.cell.speed_mps &&
             (r.at("cadence") == cadence);
    });
    ASSERT_NE(row, rows.end()) << c.cell.rate_hz << " Hz " << cadence;
    EXPECT_EQ(i64(*row, "overshoot"), c.cell.overshoot);
    EXPECT_EQ(i64(*row, "n"), c.cell.n);
    EXPECT_EQ(d(*row, "wilson95_lo"), c.wilson95.lo);
    EXPECT_EQ(d(*row, "wilson95_hi"), c.wilson95.hi);
  }
}

// Wilson 95% without continuity correction against R, for every cell the campaign has.
TEST_F(Figures, Fig7WilsonBoundsAgreeWithR) {
  struct R {
    int k, n;
    double lo, hi;
  };
  // Rscript -e 'for (n in c(1,2,3)) for (k in 0:n) { ci <- prop.test(k, n, correct=FALSE)$conf.int;
  //             cat(sprintf("{%d, %d, %.12f, %.12f},\n", k, n, ci[1], ci[2])) }'
  const std::vector<R> r{
      {0, 1, 0.000000000000, 0.793450685623}, {1, 1, 0.206549314377, 1.000000000000},
      {0, 2, 0.000000000000, 0.657619772493}, {1, 2, 0.094531205734, 0.905468794266},
      {2, 2, 0.342380227507, 1.000000000000}, {0, 3, 0.000000000000, 0.561497031755},
      {1, 3, 0.061491944720, 0.792340399198}, {2, 3, 0.207659600802, 0.938508055280},
      {3, 3, 0.438502968245, 1.000000000000},
  };
  const auto rows = read_csv(out("fig7.csv"));
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows) {
    const auto k = i64(row, "overshoot"), n = i64(row, "n");
    const auto ref = std::find_if(r.begin(), r.end(), [&](const R& x) { return x.k == k && x.n == n; });
    ASSERT_NE(ref, r.end()) << k << "/" << n << " has no R value here";
    EXPECT_NEAR(d(row, "wilson95_lo"), ref->lo, 1e-9) << row.at("cell_key");
    EXPECT_NEAR(d(row, "wilson95_hi"), ref->hi, 1e-9) << row.at("cell_key");
  }
}

// Figure 8: the report's logistic fit, and one dot per scorable stair trial as the store labels it.
TEST_F(Figures, Fig8IsTheReportsFitAndTheStoresTrials) {
  const auto st = store();
  const campaign::Report rep = campaign::build_report(st, campaign::load_study(st));
  const auto fits = read_csv(out("fig8-fit.csv"));
  ASSERT_EQ(fits.size(), 2u);
  EXPECT_EQ(fits[0].at("fit"), "protocol_clean");
  if (rep.ablation.trace->logistic.fit) {
    EXPECT_EQ(d(fits[0], "alpha"), rep.ablation.trace->logistic.fit->alpha);
    EXPECT_EQ(d(fits[0], "beta"), rep.ablation.trace->logistic.fit->beta);
    EXPECT_EQ(d(fits[0], "x_star_m"), rep.ablation.trace->logistic.fit->x_star());
  } else {
    EXPECT_EQ(fits[0].at("error"), rep.ablation.trace->logistic.error);
  }
  std::map<std::int64_t, int> scorable;  // trial -> overshoot
  for (const auto& t : st.trials()) {
    if (t.kind != "stair" || t.status != db::TrialStatus::finished) continue;
    for (const auto& l : st.current_labels(t.id))
      if (l.source == "trace_criterion" && (l.outcome == "overshoot" || l.outcome == "safe"))
        scorable[t.id] = l.outcome == "overshoot";
  }
  const auto trials = read_csv(out("fig8-trials.csv"));
  ASSERT_EQ(trials.size(), scorable.size());
  for (const auto& row : trials) {
    ASSERT_TRUE(scorable.count(i64(row, "trial_id")));
    EXPECT_EQ(i64(row, "overshoot"), scorable[i64(row, "trial_id")]);
    const auto info = st.trial(i64(row, "trial_id"));
    EXPECT_EQ(row.at("cell_key"), info.cell_key);
  }
}

// Figures 9 and 10: the pair follows the documented rule, and the series are the trials' rows.
TEST_F(Figures, Fig9And10AreTheRepresentativeTrialsRows) {
  const auto st = store();
  const auto pair = read_csv(out("fig9-pair.csv"));
  ASSERT_EQ(pair.size(), 2u);
  for (const auto& p : pair) {
    const std::string cadence = p.at("cadence");
    // the rule, recomputed: majority trace-criterion outcome of the 15 Hz matrix cell, lowest seed
    std::vector<std::pair<std::int64_t, std::string>> cell;  // (seed, outcome) with trial ids below
    std::map<std::int64_t, std::int64_t> id_of_seed;
    int over = 0, safe = 0;
    for (const auto& t : st.trials()) {
      if (t.cell_key != fmt::format("stair/{}/15Hz/0.30mps/m16", cadence) || t.status != db::TrialStatus::finished)
        continue;
      for (const auto& l : st.current_labels(t.id))
        if (l.source == "trace_criterion") {
          cell.push_back({t.seed, l.outcome});
          id_of_seed[t.seed] = t.id;
          over += l.outcome == "overshoot", safe += l.outcome == "safe";
        }
    }
    ASSERT_GT(over + safe, 0);
    const std::string majority = over >= safe ? "overshoot" : "safe";
    std::int64_t seed = -1;
    for (const auto& [s, o] : cell)
      if (o == majority && (seed < 0 || s < seed)) seed = s;
    EXPECT_EQ(p.at("outcome"), majority);
    EXPECT_EQ(i64(p, "seed"), seed);
    const std::int64_t id = i64(p, "trial_id");
    EXPECT_EQ(id, id_of_seed[seed]);

    const auto tel = st.telemetry(id);
    std::vector<Row> pitch, feet;
    for (const auto& r : read_csv(out("fig9.csv")))
      if (i64(r, "trial_id") == id) pitch.push_back(r);
    for (const auto& r : read_csv(out("fig10.csv")))
      if (i64(r, "trial_id") == id) feet.push_back(r);
    ASSERT_EQ(pitch.size(), tel.size());
    ASSERT_EQ(feet.size(), tel.size());
    for (std::size_t i = 0; i < tel.size(); ++i) {
      ASSERT_EQ(d(pitch[i], "t_s"), tel[i].t_s) << i;
      ASSERT_EQ(f32(pitch[i], "imu_pitch_deg"), tel[i].imu_pitch_deg) << i;
      for (int k = 0; k < 4; ++k)
        ASSERT_EQ(f32(feet[i], fmt::format("foot_force_{}", k).c_str()), tel[i].foot_force[static_cast<std::size_t>(k)]);
    }
    // forward displacement: odometry along the start heading, starting at 0
    EXPECT_EQ(d(pitch.front(), "forward_m"), 0.0);
    const StairTraceLabel label = stair_trace_label(tel);
    EXPECT_NEAR(d(p, "four_foot_dwell_s"), label.four_foot_dwell_s, 1e-12);
    // the shaded dwell stretch (Figure 10) is the one the criterion measured
    const auto f10 = read_csv(out("fig10-pair.csv"));
    const auto mine = std::find_if(f10.begin(), f10.end(), [&](const Row& r) { return i64(r, "trial_id") == id; });
    ASSERT_NE(mine, f10.end());
    if (label.four_foot_dwell_s > 0)
      EXPECT_NEAR(d(*mine, "dwell_t1_s") - d(*mine, "dwell_t0_s"), label.four_foot_dwell_s, 1e-9);
    else
      EXPECT_EQ(mine->at("dwell_t0_s"), "");
  }
  EXPECT_NE(pair[0].at("cadence"), pair[1].at("cadence"));
}

// Figure 1: the true path is the trial's ground truth, row for row.
TEST_F(Figures, Fig1IsTheEndToEndTrialsGroundTruth) {
  const auto st = store();
  const auto info = read_csv(out("fig1-trial.csv"));
  ASSERT_EQ(info.size(), 1u);
  const auto truth = st.truth(i64(info[0], "trial_id"));
  EXPECT_EQ(st.trial(i64(info[0], "trial_id")).kind, "e2e");
  std::vector<Row> path;
  for (const auto& r : read_csv(out("fig1.csv")))
    if (r.at("path") == "true") path.push_back(r);
  ASSERT_EQ(path.size(), truth.size());
  for (std::size_t i = 0; i < truth.size(); ++i) {
    ASSERT_EQ(f32(path[i], "x_m"), truth[i].x_m);
    ASSERT_EQ(f32(path[i], "y_m"), truth[i].y_m);
  }
}

// Figure 5: each sampled grid point's region is what the full analysis (`s2d feasibility`'s) says.
TEST_F(Figures, Fig5RegionsAgreeWithTheFeasibilityAnalysis) {
  const auto rows = read_csv(out("fig5.csv"));
  ASSERT_EQ(rows.size(), 11u * 11u);
  const auto lines = read_csv(out("fig5-lines.csv"));
  const double W = d(lines[0], "width_m"), D = d(lines[0], "push_m");
  EXPECT_EQ(W, 0.35);
  EXPECT_EQ(d(lines[0], "length_m"), 0.75);
  EXPECT_NEAR(d(lines[0], "corridor_m"), 0.55, 1e-9);
  int checked = 0;
  for (std::size_t i = 0; i < rows.size(); i += 17) {
    const double L = d(rows[i], "length_m"), C = d(rows[i], "corridor_m");
    const auto a = feasibility::analyse(feasibility::Footprint{L, W}, C, D);
    const bool inplace = a.inplace_residual.depth_m == 0.0, split = a.split_residual.depth_m == 0.0;
    EXPECT_EQ(rows[i].at("region"), inplace ? "inplace_feasible" : split ? "split_only" : "neither")
        << "L " << L << " C " << C;
    ++checked;
  }
  EXPECT_GE(checked, 7);
}

// Figure 7's PNG: a known cell's Wilson bar is drawn in its arm's colour at the column and rows the
// plot's own transform gives, and not beside it.
TEST_F(Figures, Fig7BarIsWhereTheTransformPutsIt) {
  const auto st = store();
  figures::FigureSet set = figures::compute_figures(st, {}, false);
  ASSERT_TRUE(set.fig7);
  figures::WriteOptions w;
  w.out_dir = (dir_ / "pixels").string();
  w.width_px = 1000, w.height_px = 700;
  const auto written = figures::write_figures(set, w);
  const auto f7 = std::find_if(written.begin(), written.end(), [](const auto& x) { return x.name == "fig7"; });
  ASSERT_NE(f7, written.end());
  const plot::Transform T = f7->transforms.at("fig7");
  const cv::Mat img = cv::imread(f7->png, cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 1000);
  const auto is = [&](int x, int y, plot::Color c) {
    const cv::Vec3b p = img.at<cv::Vec3b>(y, x);  // BGR
    return p[2] == (c & 0xFF) && p[1] == ((c >> 8) & 0xFF) && p[0] == ((c >> 16) & 0xFF);
  };
  int bars = 0;
  for (const auto& c : set.fig7->cells) {
    if (c.cadence != "continuous" || c.role != "matrix") continue;
    const int col = T.x_col(c.rate_hz - 0.45);
    const int top = T.y_row(c.wilson95.hi) + 2, bottom = T.y_row(c.wilson95.lo) - 2;
    const int marker = T.y_row(c.rate);
    int rows = 0;
    for (int y = top; y <= bottom; ++y) {
      EXPECT_TRUE(is(col, y, figures::kContinuousColor)) << c.cell_key << " column " << col << " row " << y;
      if (std::abs(y - marker) > 7) {
        EXPECT_FALSE(is(col + 2, y, figures::kContinuousColor)) << c.cell_key << " row " << y;
        EXPECT_FALSE(is(col - 2, y, figures::kContinuousColor)) << c.cell_key << " row " << y;
      }
      ++rows;
    }
    EXPECT_GT(rows, 40) << c.cell_key;  // a 2-trial interval spans more than half the axis
    ++bars;
  }
  EXPECT_GE(bars, 4);
}

TEST_F(Figures, AFigureWithoutDataIsSkippedWithItsReason) {
  const auto st = store();
  figures::FigureOptions o;
  o.campaign = "abl";  // the stair campaign: no end-to-end trial
  const figures::FigureSet set = figures::compute_figures(st, o, false);
  EXPECT_FALSE(set.fig1);
  ASSERT_TRUE(set.skipped.count("fig1"));
  EXPECT_EQ(set.skipped.at("fig1"), "no finished end-to-end trial in the store");
  EXPECT_TRUE(figures::figure_csv(set, "fig1").empty());
  const CliRun r = run(fmt::format("figures --db {} --campaign abl --grid 3 --out {}", db_, (dir_ / "abl").string()));
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("skipped fig1: no finished end-to-end trial in the store"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "abl" / "fig1.png"));
}

TEST_F(Figures, BadValuesAndExistingFilesAreRefused) {
  const std::string o = (dir_ / "out").string();
  const auto before = fs::last_write_time(out("fig7.png"));
  CliRun r = run(fmt::format("figures --db {} --out {}", db_, o));
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("exists (give --force to overwrite)"), std::string::npos) << r.out;
  EXPECT_EQ(fs::last_write_time(out("fig7.png")), before);
  r = run(fmt::format("figures --db {} --out {} --size 100x800", db_, (dir_ / "x").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("--size width must be between 400 and 4096, got 100"), std::string::npos) << r.out;
  r = run(fmt::format("figures --db {} --out {} --size 800", db_, (dir_ / "x").string()));
  EXPECT_EQ(r.code, 2);
  r = run(fmt::format("figures --db {} --out {} --grid 1", db_, (dir_ / "x").string()));
  EXPECT_EQ(r.code, 2);
  r = run(fmt::format("figures --db {} --out {} --campaign nope", db_, (dir_ / "x").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("no campaign named 'nope'"), std::string::npos) << r.out;
  r = run(fmt::format("figures --db {}/missing.sqlite --out {}", dir_.string(), (dir_ / "x").string()));
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "x"));
}

// The study view from a script, as `s2d-console --headless --actions` runs it: the study line waits
// for the figures, and a figure the view does not have is refused naming the script's line.
TEST_F(Figures, StudyScriptLines) {
  const fs::path script = dir_ / "study.actions";
  std::ofstream(script) << "at 0 layout study\nat 0.1 study campaign=abl figure=fig9\nat 0.2 screenshot "
                        << (dir_ / "study.png").string() << "\nat 0.3 quit\n";
  const std::string console = std::string(S2D_CONSOLE) + " --db " + db_ + " --headless --size 1200x800 --actions ";
  FILE* p = popen((console + script.string() + " 2>&1").c_str(), "r");
  std::string out;
  char buf[512];
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  int st = pclose(p);
  EXPECT_EQ(WEXITSTATUS(st), 0) << out;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "study.png")) << out;
  std::ofstream(script) << "at 0 study figure=fig2\n";
  p = popen((console + script.string() + " 2>&1").c_str(), "r");
  out.clear();
  while (p && fgets(buf, sizeof buf, p)) out += buf;
  st = pclose(p);
  EXPECT_NE(WEXITSTATUS(st), 0) << out;
  EXPECT_NE(out.find(":1: study: figure 'fig2' is not one of fig1 | fig5 | fig7 | fig8 | fig9 | fig10"), std::string::npos)
      << out;
}

// The study view: the same figures from the store, re-read when trials arrive.
TEST_F(Figures, StudyViewShowsTheFiguresAndFollowsNewTrials) {
  const std::string copy = (dir_ / "study.sqlite").string();
  fs::copy_file(db_, copy);
  console::AppState s = console::open_app(copy, console::default_layout_dir());
  console::set_layout(s, "study");
  console::open_study(s, std::string("abl"));
  console::wait_study(s);
  ASSERT_TRUE(s.study->figures);
  ASSERT_TRUE(s.study->figures->fig7);
  const auto st = store();
  figures::FigureOptions o;
  o.campaign = "abl";
  const auto direct = figures::compute_figures(st, o, false);
  EXPECT_EQ(figures::figure_csv(*s.study->figures, "fig7")[0].text, figures::figure_csv(direct, "fig7")[0].text);
  EXPECT_THROW(console::set_study_figure(s, "fig2"), ConfigError);
  EXPECT_THROW(console::set_study_campaign(s, std::string("nope")), ConfigError);

  // drawn in the console's frame, headless: the panel reports the figure's transform
  console::HeadlessRenderer r(1200, 800);
  console::set_study_figure(s, "fig8");
  for (int i = 0; i < 3; ++i) r.frame(s);
  EXPECT_TRUE(s.report.plots.count("study/fig8")) << "study panel did not draw fig8";

  // a new campaign's trials arrive: the poller sees the count change and publishes a new set
  const std::int64_t gen = s.study->generation, before = s.study->trials_in_store;
  const CliRun more = run(fmt::format("campaign run --preset line --n-per-cell 1 --quiet --name more --db {}", copy));
  ASSERT_EQ(more.code, 0) << more.out;
  for (int i = 0; i < 600 && s.study->generation == gen; ++i) {  // polled once a second
    r.frame(s);
    ::usleep(20000);
  }
  EXPECT_GT(s.study->generation, gen);
  EXPECT_EQ(s.study->trials_in_store, before + 1);
  EXPECT_TRUE(std::find(s.study->campaigns.begin(), s.study->campaigns.end(), "more") != s.study->campaigns.end());
}

}  // namespace
