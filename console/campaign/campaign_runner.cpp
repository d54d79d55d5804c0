#include "console/campaign/campaign_runner.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <thread>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/trial_summary.hpp"
#include "agent/sim/robot_model.hpp"
#include "console/campaign/campaign_plan.hpp"
#include "console/campaign/h3.hpp"
#include "console/campaign/study.hpp"
#include "console/campaign/trial_labels.hpp"
#include "db/recording/recorder.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"
#include "shared/course/course.hpp"

#ifndef S2D_VERSION
#define S2D_VERSION "unknown"
#endif

namespace s2d::campaign {

const char* software_version() {
  return S2D_VERSION;
}

namespace {

// Everything a worker needs about one cell, resolved once before any trial runs.
struct PreparedCell {
  CampaignCell cell;
  std::string key;
  nav::NavParams params;
  const trial::SimWorld* world = nullptr;
};

struct Files {
  std::string course, robot, base_params;
};

trial::TrialOptions options_for(const PreparedCell& c, std::uint64_t seed, const Files& f) {
  trial::TrialOptions o = trial_options(c.cell, seed);
  o.course_file = f.course;
  o.robot_file = f.robot;
  o.base_params_file = f.base_params;
  return o;
}

db::RoiFrame to_db_frame(trial::RoiFrame f) {
  return {f.t_s, f.width_px, f.height_px, std::move(f.encoding), std::move(f.bytes)};
}

// Records one finished trial whole; returns its id. The queues are sized to hold the whole record, so
// nothing is dropped however far the recording lags the producer.
std::int64_t record_trial(const std::string& db_path, const db::TrialSpec& spec, trial::TrialRecord& rec,
                          const std::string& end_note) {
  db::RecorderOptions ro;
  ro.telemetry_capacity = std::max(ro.telemetry_capacity, rec.telemetry.size() + 1);
  ro.truth_capacity = std::max(ro.truth_capacity, rec.truth.size() + 1);
  ro.event_capacity = std::max(ro.event_capacity, rec.events.size() + 1);
  ro.frame_capacity = std::max(ro.frame_capacity, rec.roi_frames.size() + 1);
  db::Recorder r(db_path, spec, ro);
  for (const auto& s : rec.telemetry) r.record(s);
  for (const auto& s : rec.truth) r.record(s);
  for (const auto& e : rec.events) r.record(e);
  for (auto& f : rec.roi_frames) r.record(to_db_frame(std::move(f)));
  const db::RecorderProgress p = r.finish(db::TrialStatus::finished, end_note);
  const auto lost = [](const db::StreamCounts& c) { return c.telemetry + c.truth + c.events + c.frames; };
  if (lost(p.dropped) > 0 || lost(p.rejected) > 0)
    throw std::runtime_error(fmt::format("trial {} ({} seed {}): the recorder dropped {} and refused {} rows",
                                         r.trial_id(), spec.cell_key, spec.seed, lost(p.dropped),
                                         lost(p.rejected)));
  return r.trial_id();
}

std::string headline_outcome(const trial::TrialSummary& s, const std::vector<TrialLabel>& labels) {
  const std::string want = s.trial == TrialKind::stair ? "trace_criterion" : "ground_truth";
  for (const auto& l : labels)
    if (l.source == want) return l.outcome;
  return "unlabelled";
}

// The worker pool. Phase-1 trials are queued at once; phase-2 trials (the validation cells) wait
// behind a gate that opens when the last phase-1 stair trial is recorded and labelled: the worker
// that recorded it registers the prediction, then queues phase 2. Trials that the prediction does not
// depend on (corridor, line, e2e) keep the other workers busy meanwhile, so no core idles at the gate.
class Scheduler {
 public:
  using OpenGate = std::function<void(db::TrialStore&)>;
  Scheduler(const CampaignRunOptions& o, const std::string& campaign, const std::vector<PreparedCell>& cells,
            const Files& files, CampaignRunResult& result, std::int64_t total, OpenGate open_gate)
      : o_(o),
        campaign_(campaign),
        cells_(cells),
        files_(files),
        result_(result),
        total_(total),
        open_gate_(std::move(open_gate)) {}

  void run(const std::vector<PlannedTrial>& phase1, const std::vector<PlannedTrial>& phase2) {
    queue_.assign(phase1.begin(), phase1.end());
    gated_ = phase2;
    for (const auto& t : phase1) gate_remaining_ += cells_[t.cell].cell.kind == TrialKind::stair ? 1 : 0;
    if (gate_remaining_ == 0) {
      db::TrialStore store = db::TrialStore::open(o_.db_path, db::TrialStore::Access::read_write);
      open(store);
    }
    const std::size_t n = phase1.size() + phase2.size();
    const int workers = std::max(1, std::min<int>(o_.jobs, static_cast<int>(n)));
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) threads.emplace_back([this] { work(); });
    for (auto& t : threads) t.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  void open(db::TrialStore& store) {
    if (!gated_.empty() && open_gate_) open_gate_(store);
    std::lock_guard lock(m_);
    queue_.insert(queue_.end(), gated_.begin(), gated_.end());
    gate_open_ = true;
    wake_.notify_all();
  }

  void work() {
    try {
      db::TrialStore store = db::TrialStore::open(o_.db_path, db::TrialStore::Access::read_write);
      for (;;) {
        PlannedTrial t;
        {
          std::unique_lock lock(m_);
          wake_.wait(lock, [&] { return stop_ || !queue_.empty() || gate_open_; });
          if (stop_ || queue_.empty()) return;  // the gate is open and nothing is left
          t = queue_.front();
          queue_.pop_front();
        }
        run_one(t, store);
        const bool gates = cells_[t.cell].cell.phase == 1 && cells_[t.cell].cell.kind == TrialKind::stair;
        bool last = false;
        {
          std::lock_guard lock(m_);
          last = gates && --gate_remaining_ == 0;
        }
        if (last) open(store);
      }
    } catch (...) {
      std::lock_guard lock(m_);
      if (!error_) error_ = std::current_exception();
      stop_ = true;
      wake_.notify_all();
    }
  }

  void run_one(const PlannedTrial& t, db::TrialStore& labels) {
    const PreparedCell& c = cells_[t.cell];
    const trial::TrialOptions opts = options_for(c, t.seed, files_);
    trial::LockstepOptions lo;
    lo.seed = t.seed;
    lo.max_duration_s = trial::default_max_duration_s(c.cell.kind);
    lo.camera = trial::kind_uses_camera(c.cell.kind);
    lo.keep_roi_jpeg = lo.camera;  // the route follows the tape: keep what the camera saw ...
    lo.roi_keep_every = o_.roi_every;  // ... every n-th frame: rendering a kept ROI whole is the costly part
    trial::TrialRecord rec = trial::run_lockstep_trial(*c.world, c.params, lo, c.cell.kind);
    const trial::TrialSummary sum = trial::summarize(rec);
    db::TrialSpec spec;
    spec.kind = to_string(c.cell.kind);
    spec.origin = db::TrialOrigin::simulation;
    spec.config_json = trial::options_json(opts);
    spec.seed = static_cast<std::int64_t>(t.seed);
    spec.software_version = software_version();
    spec.course_name = c.world->sim.course.name;
    spec.campaign = campaign_;
    spec.cell_key = c.key;
    const std::int64_t id = record_trial(o_.db_path, spec, rec, trial_end_note(sum));
    const auto labels_of_trial = trial_labels(sum, software_version());
    for (const auto& l : labels_of_trial) labels.add_label(id, l.source, l.coder, l.outcome, l.note);
    const std::string outcome = headline_outcome(sum, labels_of_trial);
    std::lock_guard lock(m_);
    ++result_.trials;
    result_.simulated_s += rec.duration_s;
    ++result_.outcomes[c.key][outcome];
    if (o_.progress)
      o_.progress(fmt::format("[{}/{}] trial {} {} #{} seed {}: {} ({:.1f} s simulated)", result_.trials,
                              total_, id, c.key, t.replicate + 1, t.seed, outcome, rec.duration_s));
  }

  const CampaignRunOptions& o_;
  const std::string& campaign_;
  const std::vector<PreparedCell>& cells_;
  const Files& files_;
  CampaignRunResult& result_;
  std::int64_t total_;
  OpenGate open_gate_;
  std::mutex m_;  // guards everything below and result_
  std::condition_variable wake_;
  std::deque<PlannedTrial> queue_;
  std::vector<PlannedTrial> gated_;
  std::int64_t gate_remaining_ = 0;  // phase-1 stair trials not yet recorded and labelled
  bool gate_open_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
};

void validate(const std::vector<CampaignCell>& cells, const CampaignRunOptions& o) {
  if (cells.empty()) throw ConfigError("the campaign has no cells");
  if (o.jobs < 1 || o.jobs > kMaxJobs)
    throw ConfigError(fmt::format("--jobs {} is outside [1, {}]", o.jobs, kMaxJobs));
  std::set<std::string> keys;
  for (const auto& c : cells) {
    if (c.n < 1) throw ConfigError(fmt::format("cell {}: n = {} must be at least 1", c.key(), c.n));
    if (c.phase != 1 && c.phase != 2)
      throw ConfigError(fmt::format("cell {}: phase {} is not 1 or 2", c.key(), c.phase));
    if (!keys.insert(c.key()).second) throw ConfigError(fmt::format("cell {} appears twice", c.key()));
  }
}

nlohmann::json campaign_config(const std::vector<CampaignCell>& cells, const CampaignRunOptions& o,
                               const Files& f) {
  nlohmann::json j;
  j["preset"] = o.preset;
  j["seed"] = o.seed;
  j["software_version"] = software_version();
  j["course_file"] = f.course;
  j["robot_file"] = f.robot;
  j["base_params_file"] = f.base_params;
  j["order"] = "seeded shuffle across the cells of each phase";
  j["cells"] = nlohmann::json::array();
  for (const auto& c : cells) j["cells"].push_back(cell_to_json(c));
  return j;
}

// After phase 1: fit on what the store holds and register the prediction for the validation cells.
db::Prediction register_h3(db::TrialStore& store, const std::string& campaign,
                           const std::vector<CampaignCell>& cells, std::uint64_t seed) {
  const Study s = load_study(store, campaign);
  auto continuous = [](std::vector<StairCellCount> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](const auto& c) { return c.cell.cadence != "continuous"; }),
            v.end());
    return v;
  };
  const auto fit_cells =
      continuous(count_stair_cells(s, "trace_criterion", {CellRole::matrix, CellRole::sensitivity}));
  const auto legacy = continuous(count_stair_cells(s, "trace_criterion", {CellRole::legacy}));
  std::vector<CampaignCell> validation;
  std::vector<std::string> keys;
  for (const auto& c : cells)
    if (c.phase == 2 && c.kind == TrialKind::stair) {
      validation.push_back(c);
      keys.push_back(c.key());
    }
  const auto body = h3_prediction_body(fit_cells, legacy, validation, seed);
  return store.register_prediction(campaign, keys, body.dump());
}

}  // namespace

CampaignRunResult run_campaign(const std::vector<CampaignCell>& cells, const CampaignRunOptions& o) {
  validate(cells, o);
  const Files files{o.course_file.empty() ? default_course_file() : o.course_file,
                    o.robot_file.empty() ? sim::default_robot_file() : o.robot_file,
                    o.base_params_file.empty() ? nav::default_params_file() : o.base_params_file};
  // The store first (a file that is not a store is refused at once), then every cell's parameters and
  // every course's world: a bad value stops the campaign before it records anything.
  db::TrialStore store = db::TrialStore::open(o.db_path, db::TrialStore::Access::create);
  std::map<TrialKind, trial::SimWorld> worlds;
  std::vector<PreparedCell> prepared;
  for (const auto& c : cells) {
    if (!worlds.count(c.kind))
      worlds.emplace(c.kind, trial::load_sim_world(files.course, to_string(c.kind), files.robot));
    PreparedCell p{c, c.key(), {}, &worlds.at(c.kind)};
    p.params = trial::resolve_params(options_for(p, 1, files));
    prepared.push_back(std::move(p));
  }
  CampaignRunResult result;
  result.campaign =
      o.name.empty() ? fmt::format("{}-seed{}", o.preset.empty() ? "campaign" : o.preset, o.seed) : o.name;
  store.create_campaign(result.campaign, o.preset, campaign_config(cells, o, files).dump());

  std::int64_t total = 0;
  for (const auto& c : cells) total += c.n;
  const bool stair_validation = std::any_of(cells.begin(), cells.end(),
                                            [](const auto& c) { return c.phase == 2 && c.kind == TrialKind::stair; });
  Scheduler::OpenGate register_prediction;
  if (stair_validation)
    register_prediction = [&](db::TrialStore& s) {
      const db::Prediction p = register_h3(s, result.campaign, cells, o.seed);
      result.prediction = p;  // read only after the workers are joined
      if (o.progress)
        o.progress(fmt::format("registered H3 prediction {} for {} validation cells (hash {})", p.seq,
                               p.cells.size(), p.hash.substr(0, 16)));
    };
  Scheduler scheduler(o, result.campaign, prepared, files, result, total, register_prediction);
  scheduler.run(plan_phase(cells, 1, o.seed), plan_phase(cells, 2, o.seed));
  return result;
}

}  // namespace s2d::campaign
