// Keeps the machine's CPUs from going idle while it lives: one SCHED_IDLE thread per CPU spins.
// Why: on a virtual machine without a cpuidle driver (like these CI machines) an idle vCPU halts to
// the hypervisor, and the first sample after a quiet moment waits for it to be woken: on loopback the
// 500 Hz telemetry's p99 latency was 2.9 ms on an idle machine and 0.16 ms with the CPUs kept busy
// (tests/dds_record/README.md). SCHED_IDLE threads run only when nothing else wants the CPU, so they
// take no time from real work; the cost is power (the CPUs never rest). Opt-in: `s2d record
// --keep-cpus-awake`, `bench_dds_link --keep-cpus-awake`. The same idea as booting with idle=poll.
#pragma once
#include <memory>

namespace s2d::dds {

class KeepCpusAwake {
 public:
  // n_threads 0 = one per online CPU. Throws DdsError if a spinner cannot be made SCHED_IDLE (then
  // none is left running).
  explicit KeepCpusAwake(unsigned n_threads = 0);
  ~KeepCpusAwake();
  KeepCpusAwake(const KeepCpusAwake&) = delete;
  KeepCpusAwake& operator=(const KeepCpusAwake&) = delete;
  unsigned threads() const;
  double cpu_s() const;  // CPU time the spinners have used, s (to leave out of a process's figure)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace s2d::dds
