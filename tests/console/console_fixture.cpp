#include "console_fixture.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>

#include "agent/trial/lockstep.hpp"
#include "agent/trial/trial_options.hpp"
#include "agent/sim/robot_model.hpp"
#include "db/recording/recorder.hpp"
#include "db/store/trial_store.hpp"
#include "shared/analysis/labels/stair_labels.hpp"
#include "shared/course/course.hpp"

namespace s2d::console::test {

RecordedTrial record_lockstep_trial(const std::string& db_path, const std::string& kind, std::uint64_t seed,
                                    const std::string& cadence, bool keep_roi) {
  trial::TrialOptions t;
  t.kind = trial::trial_kind(kind);
  t.seed = seed;
  if (kind == "stair") t.cadence = cadence;
  t.course_file = default_course_file();
  t.robot_file = sim::default_robot_file();
  const nav::NavParams params = trial::resolve_params(t);
  const trial::SimWorld world = trial::load_sim_world(t.course_file, to_string(t.kind), t.robot_file);
  trial::LockstepOptions lo;
  lo.seed = seed;
  lo.max_duration_s = trial::default_max_duration_s(t.kind);
  lo.camera = trial::kind_uses_camera(t.kind) || keep_roi;
  lo.keep_roi_jpeg = keep_roi;
  lo.roi_keep_every = 3;
  trial::TrialRecord rec = trial::run_lockstep_trial(world, params, lo, t.kind);
  db::TrialSpec spec;
  spec.kind = kind;
  spec.config_json = trial::options_json(t);
  spec.seed = static_cast<std::int64_t>(seed);
  spec.software_version = "test";
  spec.course_name = world.sim.course.name;
  db::RecorderOptions ro;
  ro.telemetry_capacity = rec.telemetry.size() + 1;
  ro.truth_capacity = rec.truth.size() + 1;
  ro.event_capacity = rec.events.size() + 1;
  ro.frame_capacity = rec.roi_frames.size() + 1;
  db::Recorder r(db_path, spec, ro);
  for (const auto& s : rec.telemetry) r.record(s);
  for (const auto& s : rec.truth) r.record(s);
  for (const auto& e : rec.events) r.record(e);
  for (auto& f : rec.roi_frames) r.record(db::RoiFrame{f.t_s, f.width_px, f.height_px, f.encoding, std::move(f.bytes)});
  const auto p = r.finish(db::TrialStatus::finished, "test");
  if (p.dropped.telemetry || p.rejected.telemetry) throw std::runtime_error("recorder lost telemetry rows");
  if (kind == "stair") {  // the labels the browser shows, as a campaign would add them
    auto store = db::TrialStore::open(db_path, db::TrialStore::Access::read_write);
    const StairTraceLabel l = stair_trace_label(rec.telemetry);
    const std::string trace = !l.stair_seen || l.arrival_t_s < 0 ? "non_arrival" : l.overshoot ? "overshoot" : "safe";
    store.add_label(r.trial_id(), "trace_criterion", "test", trace, "");
    if (const auto truth = stair_truth_outcome(rec.telemetry, rec.truth))
      store.add_label(r.trial_id(), "ground_truth", "sim", *truth, "");
  }
  return {r.trial_id(), rec.duration_s, rec.telemetry.size()};
}

ScratchDir::ScratchDir() {
  std::string tmpl = (std::filesystem::temp_directory_path() / "s2d-console-test-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a scratch folder");
  path = tmpl;
}

ScratchDir::~ScratchDir() {
  std::error_code ec;
  std::filesystem::remove_all(path, ec);
}

}  // namespace s2d::console::test
