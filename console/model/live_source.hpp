// LiveSource: a trial as it runs, with the same TrialData as RecordedSource, fed with exactly what the
// DDS recorder hands the store (console/dds RecorderTap), so the panels draw it while it runs and on
// the agent's trial time (t_s), never receive time. One writer thread at a time (the recorder
// serialises its calls) appends rows and publishes them with release/acquire, as the loader does;
// the small parts (events, frame times) are queued under a lock and moved into data() by poll() on
// the UI thread, so the UI never reads a vector being written.
#pragma once
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "console/model/trial_source.hpp"

namespace s2d::console {

class LiveSource final : public TrialSource {
 public:
  // `info`: the trial as the store opened it (id, kind, configuration). `capacity_rows`: telemetry rows
  // the columns hold (allocated untouched, so a large capacity costs address space, not memory);
  // rows beyond it are counted in overflow(), never written.
  LiveSource(db::TrialInfo info, std::size_t capacity_rows);

  // ---- writer side (the recorder's threads, one at a time)
  void add_telemetry(const TelemetrySample& s, std::int64_t stamp_ns);
  void add_truth(const TruthSample& s);
  void add_frame(const db::RoiFrame& f);
  void add_event(const TrialEvent& e);
  // The trial closed in the store: builds the min/max indexes and the four-foot dwell, then complete.
  void finish(db::TrialStatus status, const std::string& note);

  // ---- UI side
  const TrialData& data() const override { return d_; }
  void wait() const override;
  const RoiImage* frame_at(double t_s) override;
  void poll() override;
  bool live() const override { return !complete(); }

  std::int64_t overflow() const;  // telemetry rows beyond capacity (not in the plot buffer)
  // The sender's stamp of telemetry row i (< data().telemetry.ready()), ns of the agent's wall clock.
  std::int64_t stamp_ns(std::size_t row) const { return stamps_[row]; }

 private:
  TrialData d_;
  std::unique_ptr<std::int64_t[]> stamps_;
  std::size_t truth_capacity_ = 0;
  mutable std::mutex m_;  // guards the queues below
  std::vector<TrialEvent> events_in_;
  std::vector<double> frame_t_in_;
  struct Held {
    std::size_t index;
    double t_s;
    std::vector<std::uint8_t> bytes;
  };
  std::deque<Held> recent_frames_;  // the newest encoded frames (the ROI panel shows the latest)
  std::size_t frames_seen_ = 0;
  std::int64_t overflow_ = 0;
  std::optional<RoiImage> image_;
  std::vector<plot::Interval> dwell_;
  bool dwell_moved_ = false;
  db::TrialStatus end_status_ = db::TrialStatus::running;  // set by finish, shown from the next poll
  std::string end_note_;
};

}  // namespace s2d::console
