// Helper process for test_crash: records a stair trial as fast as it can until it is killed.
// Usage: db_crash_child DB_FILE COUNTER_FILE paced|burst
// paced: telemetry and truth at 10 kHz each (20x the 500 Hz loop), which the writer keeps up with;
// burst: as fast as possible, so the writer is always mid-transaction when the kill lands.
// After every commit it prints "committed <telemetry rows> <events>" on stdout. COUNTER_FILE is a
// shared mapping holding the number of telemetry samples handed to the recorder so far, readable by
// the parent after the kill.
#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "db/recording/recorder.hpp"
#include "db_test_support.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: db_crash_child DB_FILE COUNTER_FILE paced|burst\n");
    return 2;
  }
  const bool paced = std::string(argv[3]) == "paced";
  int fd = open(argv[2], O_RDWR);
  if (fd < 0) return 3;
  void* mem = mmap(nullptr, sizeof(std::int64_t), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (mem == MAP_FAILED) return 3;
  auto* pushed = static_cast<std::atomic<std::int64_t>*>(mem);

  s2d::db::RecorderOptions opt;
  opt.batch_rows = 1000;
  opt.commit_interval_s = 0.1;
  opt.telemetry_capacity = 1 << 20;
  opt.on_commit = [](const s2d::db::RecorderProgress& p) {
    std::printf("committed %lld %lld\n", static_cast<long long>(p.committed.telemetry),
                static_cast<long long>(p.committed.events));
    std::fflush(stdout);
  };
  s2d::db::Recorder rec(argv[1], s2d::db::test::stair_spec(), opt);
  const auto start = std::chrono::steady_clock::now();
  const auto stop_at = start + std::chrono::seconds(60);  // never outlive the test
  for (int i = 0; std::chrono::steady_clock::now() < stop_at; ++i) {
    if (!rec.record(s2d::db::test::make_telemetry(i))) return 4;  // the test counts on no drops
    if (paced && !rec.record(s2d::db::test::make_truth(i))) return 4;
    if (i % 100 == 0) rec.record(s2d::TrialEvent{i * 0.002, s2d::EventKind::info, "sample " + std::to_string(i)});
    pushed->store(i + 1, std::memory_order_release);
    if (paced && i % 10 == 9) {
      std::this_thread::sleep_until(start + std::chrono::microseconds(100LL * (i + 1)));
    } else if (!paced && i % 200 == 199) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
  rec.finish();
  return 0;
}
