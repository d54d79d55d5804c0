// Where a real-time trial's outputs go (the agent app wires them to DDS; tests and the benchmark may
// collect or drop them). telemetry() and truth() are called on the control-loop thread and roi() on
// the camera thread: implementations must not block. event() may be called from either.
#pragma once
#include "shared/msg/s2d_convert.hpp"

namespace s2d::runtime {

class RuntimeSink {
 public:
  virtual ~RuntimeSink() = default;
  virtual void telemetry(const msg::TelemetryWire& t) = 0;
  virtual void roi(const msg::RoiImageWire& r) = 0;
  virtual void event(const TrialEvent& e) = 0;
  virtual void truth(const msg::TruthWire&) {}
};

// Drops everything (benchmarks of the loop alone).
class NullSink final : public RuntimeSink {
 public:
  void telemetry(const msg::TelemetryWire&) override {}
  void roi(const msg::RoiImageWire&) override {}
  void event(const TrialEvent&) override {}
};

}  // namespace s2d::runtime
