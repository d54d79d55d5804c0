// `s2d record` killed with SIGKILL at random moments during trials (from a fixed seed, so every run
// kills at the same moments): each store it leaves passes `s2d db check`, and what it lost is measured
// against a second reader of the same telemetry in this process: the iterations that reader had
// received before the kill and the store does not hold. ctest kills 10 times; the figure of 100 kills
// is `S2D_RECORDER_KILLS=100 build/tests/faults/test_recorder_kill` (tests/README.md). Domain id 195.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <random>
#include <thread>

#include "db/store/trial_store.hpp"
#include "s2d.h"
#include "shared/dds/dds.hpp"
#include "shared/dds/topics.hpp"
#include "tests/dds_record/child_process.hpp"
#include "tests/dds_record/test_util.hpp"
#include "tests/dds_record/trial_script.hpp"

using namespace s2d;
using namespace std::chrono_literals;
using test::ChildProcess;

namespace {

constexpr int kDomain = 195;
constexpr int kIterations = 300;  // 1.5 s at 200 Hz (trial_script.hpp's kDt)
constexpr std::uint32_t kSeed = 20261221;

std::string bin(const std::string& name) {
  return std::string(S2D_BINARY_DIR) + "/bin/" + name;
}

// The second reader: every telemetry sample this process receives, with its receive time.
class TelemetryWitness {
 public:
  explicit TelemetryWitness(const dds::Participant& pp)
      : reader_(pp, s2d_msg_Telemetry_desc, dds::topics::kTelemetry, dds::topics::telemetry_qos()),
        thread_([this] {
          while (running_) {
            const auto now = std::chrono::steady_clock::now();
            reader_.take(
                [&](const s2d_msg_Telemetry& m, const dds_sample_info_t& info) {
                  if (!info.valid_data) return;
                  std::lock_guard lk(m_);
                  seen_.push_back({m.trial_uid, m.t_s, now});
                },
                1024);
            std::this_thread::sleep_for(1ms);
          }
        }) {}
  ~TelemetryWitness() {
    running_ = false;
    thread_.join();
  }
  // The trial times of `uid` received before `t`.
  std::vector<double> before(std::uint64_t uid, std::chrono::steady_clock::time_point t) const {
    std::lock_guard lk(m_);
    std::vector<double> out;
    for (const auto& s : seen_)
      if (s.uid == uid && s.rx < t) out.push_back(s.t_s);
    return out;
  }

 private:
  struct Seen {
    std::uint64_t uid;
    double t_s;
    std::chrono::steady_clock::time_point rx;
  };
  dds::Reader<s2d_msg_Telemetry> reader_;
  mutable std::mutex m_;
  std::vector<Seen> seen_;
  std::atomic<bool> running_{true};
  std::thread thread_;
};

struct KillResult {
  double kill_after_s = 0;  // into the trial
  int sent = 0;             // iterations the witness had before the kill
  int kept = 0;             // of those, in the store
  bool check_ok = false;
  std::string check_output;
  std::string status;  // the trial's status in the file ("" = no trial row committed)
};

KillResult kill_once(const TelemetryWitness& witness, std::uint64_t uid, double kill_after_s) {
  KillResult r;
  r.kill_after_s = kill_after_s;
  const std::string db = test::fresh_db_path("kill_" + std::to_string(uid));
  ChildProcess rec({bin("s2d"), "record", "--domain", std::to_string(kDomain), "--db", db});
  ChildProcess pub({S2D_TEST_PUBLISHER, "--domain", std::to_string(kDomain), "--mode", "trial", "--iterations",
                    std::to_string(kIterations), "--uid", std::to_string(uid)});
  EXPECT_TRUE(pub.wait_for_line("ready", 20s)) << pub.output_so_far();  // every recorder reader matched
  pub.write_line("go");
  const auto go = std::chrono::steady_clock::now();
  std::this_thread::sleep_until(go + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                         std::chrono::duration<double>(kill_after_s)));
  rec.kill(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  EXPECT_TRUE(rec.wait(5s).has_value());
  pub.kill(SIGKILL);  // its reliable writer would wait for the dead reader's acks
  pub.wait(5s);

  ChildProcess check({bin("s2d"), "db", "check", "--db", db});
  std::string out;
  while (auto line = check.read_line(10s)) out += *line + "\n";
  r.check_ok = check.wait(10s) == 0;
  r.check_output = out;

  const auto sent = witness.before(uid, killed);
  r.sent = static_cast<int>(sent.size());
  auto store = db::TrialStore::open(db, db::TrialStore::Access::read_only);
  const auto trials = store.trials();
  if (!trials.empty()) {
    r.status = db::to_string(trials.front().status);
    std::vector<double> kept;
    for (const auto& s : store.telemetry(trials.front().id)) kept.push_back(s.t_s);
    std::sort(kept.begin(), kept.end());
    for (double t : sent) r.kept += std::binary_search(kept.begin(), kept.end(), t) ? 1 : 0;
  }
  return r;
}

int kills_to_run() {
  const char* e = std::getenv("S2D_RECORDER_KILLS");
  if (!e) return 10;
  const int n = std::atoi(e);
  if (n < 1 || n > 10000) throw std::invalid_argument(std::string("S2D_RECORDER_KILLS=") + e + ": 1..10000");
  return n;
}

}  // namespace

TEST(RecorderKill, EveryStoreSurvivesSigkillAndTheLossIsMeasured) {
  const int kills = kills_to_run();
  dds::Participant pp(kDomain);
  TelemetryWitness witness(pp);
  std::mt19937 rng(kSeed);
  // Anywhere in the trial but its last 0.1 s (its end closes the trial: no kill "during" it then).
  std::uniform_real_distribution<double> when(0.0, kIterations * test::kDt - 0.1);
  int failed_checks = 0, no_trial = 0, before_first_rows = 0;
  std::vector<double> lost_ms;
  double max_after_first_rows = 0;
  for (int k = 0; k < kills; ++k) {
    const double at = when(rng);
    const KillResult r = kill_once(witness, 9000 + static_cast<std::uint64_t>(k), at);
    const double lost = (r.sent - r.kept) * test::kDt * 1e3;
    std::cout << "kill " << k + 1 << " at " << at << " s: sent " << r.sent << ", kept " << r.kept << ", lost "
              << r.sent - r.kept << " rows = " << lost << " ms; trial " << (r.status.empty() ? "(none)" : r.status)
              << "; check " << (r.check_ok ? "ok" : "FAILED") << "\n";
    if (!r.check_ok) {
      ++failed_checks;
      ADD_FAILURE() << "kill " << k + 1 << ": s2d db check failed:\n" << r.check_output;
    }
    if (r.status.empty()) ++no_trial;
    else EXPECT_EQ(r.status, "running") << "a killed recorder's trial stays running until reopened for writing";
    EXPECT_LE(r.kept, r.sent);
    lost_ms.push_back(lost);
    // Opening a trial waits on SQLite (its samples are held in memory meanwhile): a kill before its first
    // rows are committed loses everything so far, which on a loaded host can be more than one window.
    if (r.kept == 0)
      ++before_first_rows;
    else
      max_after_first_rows = std::max(max_after_first_rows, lost);
  }
  std::sort(lost_ms.begin(), lost_ms.end());
  const double p50 = lost_ms[lost_ms.size() / 2], max = lost_ms.back();
  double mean = 0;
  for (double l : lost_ms) mean += l / static_cast<double>(lost_ms.size());
  std::cout << kills << " kills: " << kills - failed_checks << " stores pass s2d db check; " << no_trial
            << " killed before the trial row was committed, " << before_first_rows
            << " before its first rows were; loss per kill mean " << mean << " ms, median " << p50 << " ms, max "
            << max << " ms of 200 Hz telemetry; max once rows were committed " << max_after_first_rows << " ms\n";
  EXPECT_EQ(failed_checks, 0);
  // The DDS recorder commits every 50 ms: a kill loses what queued since the last commit plus what was
  // in flight, one window and its write; the goal is at most 100 ms of samples. (Kills before the
  // trial's first rows are committed are counted and printed above, not bounded here.)
  EXPECT_LE(max_after_first_rows, 100.0);
}
