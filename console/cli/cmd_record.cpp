// `s2d record`: records every trial seen on a DDS domain into the trial store until SIGINT/SIGTERM or
// the duration; prints one line per trial as it closes and the totals at the end.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <thread>

#include "console/cli/cli_util.hpp"
#include "console/dds/dds_recorder.hpp"
#include "console/dds/stop_signal.hpp"
#include "db/store/trial_store.hpp"
#include "shared/dds/dds.hpp"
#include "shared/dds/keep_awake.hpp"

namespace s2d::cli {
namespace {

struct RecordArgs {
  int domain = -1;
  std::string db;
  double duration_s = 0;  // 0 = until a signal
  double silence_s = 1.5;
  double max_roi_kib = 2048;
  bool keep_cpus_awake = false;  // SCHED_IDLE spinners while recording (shared/dds/keep_awake.hpp)
};

void print_trial(const console::TrialRecording& t) {
  std::printf(
      "trial %lld (uid %llu, %s): %s — telemetry %lld, truth %lld, events %lld, frames %lld committed; "
      "dropped %lld/%lld/%lld/%lld; iterations missing %lld, frames missing %lld%s%s\n",
      static_cast<long long>(t.trial_id), static_cast<unsigned long long>(t.trial_uid), t.kind.c_str(),
      db::to_string(t.status), static_cast<long long>(t.committed.telemetry),
      static_cast<long long>(t.committed.truth), static_cast<long long>(t.committed.events),
      static_cast<long long>(t.committed.frames), static_cast<long long>(t.dropped.telemetry),
      static_cast<long long>(t.dropped.truth), static_cast<long long>(t.dropped.events),
      static_cast<long long>(t.dropped.frames), static_cast<long long>(t.telemetry_seq_gaps),
      static_cast<long long>(t.frame_seq_gaps), t.note.empty() ? "" : " — ", t.note.c_str());
  std::fflush(stdout);
}

void print_totals(const console::DdsRecorderStats& s) {
  const auto& h = s.hostile;
  std::printf("recorded %d trial(s); taken: telemetry %lld, truth %lld, events %lld, frames %lld\n",
              s.closed_trials, static_cast<long long>(s.taken.telemetry),
              static_cast<long long>(s.taken.truth), static_cast<long long>(s.taken.events),
              static_cast<long long>(s.taken.frames));
  std::printf(
      "hostile %lld (non-finite time %lld, out of order %lld, oversized image %lld, malformed image %lld, "
      "unknown trial %lld, bad start %lld, invalid field %lld); late %lld; truth outside a trial %lld; "
      "before their start: replayed %lld, beyond the hold %lld\n",
      static_cast<long long>(h.total()), static_cast<long long>(h.non_finite_time),
      static_cast<long long>(h.out_of_order), static_cast<long long>(h.oversized_image),
      static_cast<long long>(h.malformed_image), static_cast<long long>(h.unknown_trial),
      static_cast<long long>(h.bad_start), static_cast<long long>(h.invalid_field),
      static_cast<long long>(s.late), static_cast<long long>(s.truth_outside_trial),
      static_cast<long long>(s.held_replayed), static_cast<long long>(s.held_overflow));
  std::printf("telemetry latency p50 %.0f us, p99 %.0f us, max %.0f us (%lld samples)\n",
              s.telemetry_latency.p50_us, s.telemetry_latency.p99_us, s.telemetry_latency.max_us,
              static_cast<long long>(s.telemetry_latency.count));
  if (!s.last_error.empty()) std::printf("last store error: %s\n", s.last_error.c_str());
}

void record(const RecordArgs& a) {
  require_range("--domain", a.domain, 0, 232);
  if (a.duration_s != 0) require_range("--duration-s", a.duration_s, 0.1, 1e7);
  require_range("--silence-s", a.silence_s, 0.1, 3600);
  require_range("--max-roi-kib", a.max_roi_kib, 1, 65536);
  require_writable_target("--db", a.db);
  // Fail now, with the store's message, on a file that is not (or cannot become) a trial store.
  { auto store = db::TrialStore::open(a.db, db::TrialStore::Access::create); }

  console::DdsRecorderOptions o;
  o.db_path = a.db;
  o.agent_silence_s = a.silence_s;
  o.max_roi_bytes = static_cast<std::size_t>(a.max_roi_kib * 1024);
  o.on_trial_closed = print_trial;
  console::install_stop_signals();
  std::unique_ptr<dds::KeepCpusAwake> awake;
  if (a.keep_cpus_awake) awake = std::make_unique<dds::KeepCpusAwake>();
  dds::Participant pp(a.domain);
  console::DdsRecorder rec(pp, o);
  std::printf("recording domain %d into %s%s\n", a.domain, a.db.c_str(),
              a.duration_s > 0 ? fmt::format(" for {} s", a.duration_s).c_str() : " until interrupted");
  std::fflush(stdout);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(a.duration_s);
  while (!console::stop_requested() && (a.duration_s <= 0 || std::chrono::steady_clock::now() < until))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  rec.stop();
  print_totals(rec.stats());
}

const CommandRegistration reg(60, [](CLI::App& app, CommandResult&) {
  auto a = std::make_shared<RecordArgs>();
  auto* c =
      app.add_subcommand("record", "Record every trial on a DDS domain into the trial store (until Ctrl-C)");
  c->add_option("--domain", a->domain, "DDS domain id, 0..232 (0 = a real Go2)")->required();
  c->add_option("--db", a->db, "trial store file (created if missing)")->required();
  c->add_option("--duration-s", a->duration_s,
                "stop after this many seconds (default: until SIGINT/SIGTERM)");
  c->add_option(
      "--silence-s", a->silence_s,
      "an agent silent this long mid-trial has gone: the trial is closed as interrupted (default 1.5)");
  c->add_option("--max-roi-kib", a->max_roi_kib, "larger ROI images are refused and counted (default 2048)");
  c->add_flag("--keep-cpus-awake", a->keep_cpus_awake,
              "keep every CPU busy with SCHED_IDLE spinners while recording: lower latency on machines whose idle "
              "CPUs halt (virtual machines), at the cost of power");
  c->callback([a] { record(*a); });
});

}  // namespace
}  // namespace s2d::cli
