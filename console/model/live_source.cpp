#include "console/model/live_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "db/schema/trace_columns.hpp"

namespace s2d::console {
namespace {

constexpr std::size_t kRecentFrames = 64;  // ~2 s of 30 Hz ROI kept encoded for the ROI panel

template <class Sample>
std::vector<StreamColumns::Column> columns_of(std::span<const db::TraceColumn<Sample>> cols) {
  std::vector<StreamColumns::Column> out;
  for (const auto& c : cols) {
    if (c.type == db::ColumnType::time_s) continue;
    out.push_back({c.name, c.type == db::ColumnType::real, 0});
  }
  return out;
}

// Writes sample `s` as row `n` of `dst` (descriptor order, as the loader does).
template <class Sample>
void write_row(StreamColumns& dst, std::span<const db::TraceColumn<Sample>> cols, const Sample& s, std::size_t n) {
  dst.time_data()[n] = s.t_s;
  std::size_t k = 0;
  for (const auto& c : cols) {
    if (c.type == db::ColumnType::time_s) continue;
    const auto& col = dst.columns()[k++];
    const double v = c.get(s);
    if (col.real)
      dst.real_data(col.slot)[n] = static_cast<float>(v);
    else
      dst.integer_data(col.slot)[n] = static_cast<std::int16_t>(v);
  }
}

}  // namespace

LiveSource::LiveSource(db::TrialInfo info, std::size_t capacity_rows) {
  d_.info = std::move(info);
  d_.context = trial_context(d_.info);
  d_.telemetry.allocate(columns_of(db::telemetry_columns()), capacity_rows);
  truth_capacity_ = capacity_rows / 4 + 1024;  // truth comes at 50 Hz against 500 Hz telemetry at most
  d_.truth.allocate(columns_of(db::truth_columns()), truth_capacity_);
  stamps_ = std::make_unique_for_overwrite<std::int64_t[]>(capacity_rows);
  d_.events_ready.store(true, std::memory_order_release);
  d_.frames_ready.store(true, std::memory_order_release);
}

void LiveSource::add_telemetry(const TelemetrySample& s, std::int64_t stamp_ns) {
  const std::size_t n = d_.telemetry.ready();
  if (n >= d_.telemetry.capacity()) {
    std::lock_guard lock(m_);
    ++overflow_;
    return;
  }
  write_row<TelemetrySample>(d_.telemetry, db::telemetry_columns(), s, n);
  stamps_[n] = stamp_ns;
  d_.telemetry.publish(n + 1);
}

void LiveSource::add_truth(const TruthSample& s) {
  const std::size_t n = d_.truth.ready();
  if (n >= truth_capacity_) return;
  write_row<TruthSample>(d_.truth, db::truth_columns(), s, n);
  d_.truth.publish(n + 1);
}

void LiveSource::add_frame(const db::RoiFrame& f) {
  std::lock_guard lock(m_);
  frame_t_in_.push_back(f.t_s);
  recent_frames_.push_back(Held{frames_seen_++, f.t_s, f.data});
  if (recent_frames_.size() > kRecentFrames) recent_frames_.pop_front();
}

void LiveSource::add_event(const TrialEvent& e) {
  std::lock_guard lock(m_);
  events_in_.push_back(e);
}

void LiveSource::finish(db::TrialStatus status, const std::string& note) {
  d_.telemetry.build_indexes();
  d_.truth.build_indexes();
  const auto t = d_.telemetry.time();
  std::vector<std::span<const float>> feet;
  for (const char* f : kFootNames) feet.push_back(d_.telemetry.real(fmt::format("foot_force_{}", f)));
  auto dwell = plot::all_above(t, feet, d_.context.contact_threshold);
  {
    std::lock_guard lock(m_);
    dwell_ = std::move(dwell);
    end_status_ = status;
    end_note_ = note;
  }
  d_.complete.store(true, std::memory_order_release);
}

void LiveSource::wait() const {
  while (!complete()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
}

void LiveSource::poll() {
  std::lock_guard lock(m_);
  d_.events.insert(d_.events.end(), events_in_.begin(), events_in_.end());
  events_in_.clear();
  d_.frame_t_s.insert(d_.frame_t_s.end(), frame_t_in_.begin(), frame_t_in_.end());
  frame_t_in_.clear();
  if (complete() && !dwell_moved_) {
    d_.four_foot = std::move(dwell_);
    d_.info.status = end_status_;
    d_.info.status_note = end_note_;
    dwell_moved_ = true;
    d_.dwell_ready.store(true, std::memory_order_release);
  }
}

const RoiImage* LiveSource::frame_at(double t_s) {
  std::lock_guard lock(m_);
  const Held* best = nullptr;
  for (const auto& h : recent_frames_)
    if (h.t_s <= t_s) best = &h;
  if (!best) return image_ && image_->t_s <= t_s ? &*image_ : nullptr;
  if (image_ && image_->index == best->index) return &*image_;
  auto img = decode_roi_frame(best->bytes, best->index, best->t_s, d_.context);
  if (!img) return nullptr;
  image_ = std::move(*img);
  return &*image_;
}

std::int64_t LiveSource::overflow() const {
  std::lock_guard lock(m_);
  return overflow_;
}

}  // namespace s2d::console
