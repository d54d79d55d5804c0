// Reading a live DDS stream in a test: poll a reader for a while, handing every sample to a callback.
#pragma once
#include <chrono>

#include "shared/dds/dds.hpp"

namespace s2d::test {

// Polls until `duration` has passed or on_sample returns false (then stops early).
template <class T, class F>
void poll_for(dds::Reader<T>& r, std::chrono::milliseconds duration, F&& on_sample) {
  const auto until = std::chrono::steady_clock::now() + duration;
  bool go = true;
  while (go && std::chrono::steady_clock::now() < until) {
    r.wait(std::chrono::milliseconds(20));
    r.take(
        [&](const T& s, const dds_sample_info_t&) {
          if (go && !on_sample(s)) go = false;
        },
        1024);
  }
}

// Waits (up to `timeout`) for the first sample; the samples seen are consumed.
template <class T>
bool wait_first_sample(dds::Reader<T>& r, std::chrono::milliseconds timeout) {
  bool got = false;
  poll_for(r, timeout, [&](const T&) {
    got = true;
    return false;
  });
  return got;
}

}  // namespace s2d::test
