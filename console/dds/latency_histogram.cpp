#include "console/dds/latency_histogram.hpp"

#include <algorithm>
#include <cmath>

namespace s2d::console {

LatencyHistogram::LatencyHistogram() : buckets_(kBuckets, 0) {}

void LatencyHistogram::add(std::int64_t latency_ns) {
  if (latency_ns < 0) {
    ++negative_;
    return;
  }
  ++count_;
  max_ns_ = std::max(max_ns_, latency_ns);
  const std::int64_t b = latency_ns / 1000;
  if (b >= kBuckets)
    ++overflow_;
  else
    ++buckets_[static_cast<std::size_t>(b)];
}

double LatencyHistogram::quantile_us(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank =
      static_cast<std::int64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::int64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += buckets_[static_cast<std::size_t>(b)];
    if (seen >= std::max<std::int64_t>(rank, 1)) return static_cast<double>(b + 1);
  }
  return static_cast<double>(max_ns_) / 1000.0;  // the quantile lies in the overflow
}

LatencySummary LatencyHistogram::summary() const {
  LatencySummary s;
  s.count = count_;
  s.p50_us = quantile_us(0.50);
  s.p99_us = quantile_us(0.99);
  s.max_us = static_cast<double>(max_ns_) / 1000.0;
  s.negative = negative_;
  return s;
}

}  // namespace s2d::console
