#include "shared/dds/keep_awake.hpp"

#include <fmt/format.h>
#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <thread>
#include <vector>

#include "shared/dds/dds.hpp"

namespace s2d::dds {

struct KeepCpusAwake::Impl {
  std::atomic<bool> stop{false};
  std::vector<std::thread> spinners;
  void join() {
    stop = true;
    for (auto& t : spinners) t.join();
    spinners.clear();
  }
};

KeepCpusAwake::KeepCpusAwake(unsigned n_threads) : impl_(std::make_unique<Impl>()) {
  if (n_threads == 0) n_threads = std::max(1u, std::thread::hardware_concurrency());
  for (unsigned i = 0; i < n_threads; ++i) {
    impl_->spinners.emplace_back([s = impl_.get()] {
      while (!s->stop.load(std::memory_order_relaxed)) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
      }
    });
    sched_param p{};
    p.sched_priority = 0;
    if (const int rc = pthread_setschedparam(impl_->spinners.back().native_handle(), SCHED_IDLE, &p); rc != 0) {
      impl_->join();
      throw DdsError(fmt::format("keep CPUs awake: cannot make a spinner SCHED_IDLE: {}", std::strerror(rc)));
    }
  }
}

KeepCpusAwake::~KeepCpusAwake() { impl_->join(); }

double KeepCpusAwake::cpu_s() const {
  double total = 0.0;
  for (const auto& t : impl_->spinners) {
    clockid_t id{};
    timespec ts{};
    if (pthread_getcpuclockid(const_cast<std::thread&>(t).native_handle(), &id) == 0 && clock_gettime(id, &ts) == 0)
      total += static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
  }
  return total;
}

unsigned KeepCpusAwake::threads() const { return static_cast<unsigned>(impl_->spinners.size()); }

}  // namespace s2d::dds
