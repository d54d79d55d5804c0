// One-way latency of a DDS stream: from the sender's stamp_ns (its wall clock when it published) to
// the moment the receiver took the sample. 1 µs buckets up to 50 ms; beyond that only the count and
// the maximum are kept. Negative latencies (the two clocks disagree) are counted apart.
#pragma once
#include <cstdint>
#include <vector>

namespace s2d::console {

struct LatencySummary {
  std::int64_t count = 0;     // samples measured
  double p50_us = 0.0;        // median one-way latency, µs (bucket upper edge)
  double p99_us = 0.0;        // 99th percentile, µs
  double max_us = 0.0;        // largest seen, µs
  std::int64_t negative = 0;  // stamps later than the receive time (clock skew), not in the quantiles
};

class LatencyHistogram {
 public:
  LatencyHistogram();
  void add(std::int64_t latency_ns);
  LatencySummary summary() const;
  double quantile_us(double q) const;  // q in [0, 1]; 0 if empty

 private:
  static constexpr int kBuckets = 50000;  // 1 µs each
  std::vector<std::uint32_t> buckets_;
  std::int64_t overflow_ = 0;  // beyond the last bucket
  std::int64_t count_ = 0;
  std::int64_t negative_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace s2d::console
