// RecordedSource: a loader thread reads the trial in time windows (so the plots fill in while it
// loads and the transient sample structs stay small) into the preallocated columns.
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <limits>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <thread>

#include "agent/nav/line/line_detect.hpp"
#include "console/model/trial_source.hpp"
#include "db/schema/trace_columns.hpp"
#include "db/store/trial_store.hpp"
#include "shared/core/error.hpp"

namespace s2d::console {

double TrialData::t_first() const {
  const auto t = telemetry.time();
  return t.empty() ? 0.0 : t.front();
}
double TrialData::t_last() const {
  const auto t = telemetry.time();
  return t.empty() ? 0.0 : t.back();
}

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

template <class Sample>
std::vector<StreamColumns::Column> columns_of(std::span<const db::TraceColumn<Sample>> cols) {
  std::vector<StreamColumns::Column> out;
  for (const auto& c : cols) {
    if (c.type == db::ColumnType::time_s) continue;
    out.push_back({c.name, c.type == db::ColumnType::real, 0});
  }
  return out;
}

// Reads a stream window by window into `dst`: windows grow while empty and shrink towards
// ~16k rows once the rate is known. Stops at capacity (a trial still being recorded has more).
template <class Sample, class Read>
void load_stream(StreamColumns& dst, std::span<const db::TraceColumn<Sample>> cols, Read read,
                 const std::atomic<bool>& stop) {
  const std::size_t cap = dst.capacity();
  std::size_t n = 0;
  double from = -std::numeric_limits<double>::infinity();
  double window_s = 8.0, to = window_s;
  while (n < cap && !stop.load()) {
    const bool last = !std::isfinite(to) || to > 1e9;
    const std::vector<Sample> rows = read(db::TimeRange{from, last ? std::numeric_limits<double>::infinity() : to});
    for (const Sample& s : rows) {
      if (n >= cap) break;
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
      ++n;
    }
    dst.publish(n);
    if (last) break;
    from = std::nextafter(to, std::numeric_limits<double>::infinity());
    if (rows.empty()) {
      window_s *= 8;
    } else if (rows.size() > 1 && rows.back().t_s > rows.front().t_s) {
      const double rate = (rows.size() - 1) / (rows.back().t_s - rows.front().t_s);
      window_s = std::clamp(16384.0 / rate, 0.5, 1e6);
    }
    to = from + window_s;
  }
}

// Copies the stream's column chunks into `dst` (memcpy per chunk: they are the arrays' own types except
// integers, widened from i16 as stored) and publishes each block of rows once all its columns are in.
// Returns false if the trial has no chunks yet (still being recorded): read its rows then.
template <class Sample>
bool load_chunks(StreamColumns& dst, std::span<const db::TraceColumn<Sample>> cols, const db::TrialStore& store,
                 std::int64_t id, db::SampleStream stream, const std::atomic<bool>& stop) {
  // Descriptor index -> destination column (-1: the time key).
  std::vector<int> to_dst(cols.size(), -1);
  for (std::size_t i = 0, k = 0; i < cols.size(); ++i)
    if (cols[i].type != db::ColumnType::time_s) to_dst[i] = static_cast<int>(k++);
  const std::size_t cap = dst.capacity();
  std::size_t published = 0, block_end = 0;
  const bool had = store.read_chunks(id, stream, [&](const db::ColumnChunk& ch) {
    if (stop.load()) throw std::runtime_error("loading stopped");
    if (ch.first_row >= block_end) {  // a new block: every column of the previous one is in
      published = block_end;
      dst.publish(std::min(published, cap));
      block_end = ch.first_row + ch.n_rows;
    }
    if (ch.first_row >= cap) return;
    const std::size_t n = std::min(ch.n_rows, cap - ch.first_row);
    const int k = to_dst[static_cast<std::size_t>(ch.column)];
    if (k < 0) {
      if (ch.encoding != db::ChunkEncoding::f64le) throw std::runtime_error("time chunk is not f64le");
      std::memcpy(dst.time_data() + ch.first_row, ch.data.data(), n * sizeof(double));
      return;
    }
    const auto& col = dst.columns()[static_cast<std::size_t>(k)];
    if (col.real && ch.encoding == db::ChunkEncoding::f32le) {
      std::memcpy(dst.real_data(col.slot) + ch.first_row, ch.data.data(), n * sizeof(float));
    } else if (!col.real && ch.encoding == db::ChunkEncoding::i16le) {
      std::memcpy(dst.integer_data(col.slot) + ch.first_row, ch.data.data(), n * sizeof(std::int16_t));
    } else {
      throw std::runtime_error(fmt::format("chunk of {} has an unexpected encoding", col.name));
    }
  });
  if (had) dst.publish(std::min(block_end, cap));
  return had;
}

// The recorded ROI frame is rows [first, last) of the camera image (agent/trial/lockstep.cpp crops
// it with line_roi_rows). The pipeline is run on it as the agent ran it: the crop is put back at its
// rows of a full-height image (the camera height is the one whose ROI has the crop's height), so the
// same rows are read; the result is given in the crop's own pixels. The drawn line is this detection
// and not the recorded line_offset_m/line_slope: those are normalised and steering values of a loop
// iteration, not the frame's pixel geometry, and the loop and camera rates differ.
RoiLine detect_on_crop(const cv::Mat& bgr, const LinePipelineParams& lp) {
  RoiLine out;
  int height = 0, r0 = 0;
  for (int h = bgr.rows; h <= 16 * bgr.rows && height == 0; ++h) {
    const auto [a, b] = line_roi_rows(h, lp);
    if (b - a == bgr.rows) height = h, r0 = a;
  }
  if (height == 0) {
    out.status = "the frame's height fits no camera image's region of interest";
    return out;
  }
  cv::Mat full(height, bgr.cols, CV_8UC1, cv::Scalar(255));
  cv::Mat band = full.rowRange(r0, r0 + bgr.rows);
  cv::cvtColor(bgr, band, cv::COLOR_BGR2GRAY);
  const LineMeasurement m = detect_line(full, lp);
  out.valid = m.valid;
  out.status = to_string(m.status);
  out.lookahead_u_px = m.lookahead_u_px;
  out.lookahead_v_px = m.lookahead_v_px - r0;
  out.slope = m.slope;
  out.roi_first_row = 0;
  out.roi_last_row = bgr.rows;
  out.offset = m.offset;
  return out;
}

class RecordedSource final : public TrialSource {
 public:
  RecordedSource(const std::string& db_path, std::int64_t id) : t0_(Clock::now()) {
    store_.emplace(db::TrialStore::open(db_path, db::TrialStore::Access::read_only));
    d_.info = store_->trial(id);
    d_.labels = store_->current_labels(id);
    d_.context = trial_context(d_.info);
    d_.telemetry.allocate(columns_of(db::telemetry_columns()), static_cast<std::size_t>(d_.info.rows.telemetry));
    d_.truth.allocate(columns_of(db::truth_columns()), static_cast<std::size_t>(d_.info.rows.truth));
    loader_ = std::thread([this, db_path, id] { load(db_path, id); });
  }
  ~RecordedSource() override {
    stop_.store(true);
    if (loader_.joinable()) loader_.join();
  }
  const TrialData& data() const override { return d_; }
  void wait() const override {
    while (!complete()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const RoiImage* frame_at(double t_s) override;

 private:
  void load(const std::string& db_path, std::int64_t id);

  Clock::time_point t0_;
  std::optional<db::TrialStore> store_;  // the UI thread's connection (frames on demand)
  TrialData d_;
  std::atomic<bool> stop_{false};
  std::thread loader_;
  std::optional<RoiImage> image_;
};

void RecordedSource::load(const std::string& db_path, std::int64_t id) {
  try {
    const auto store = db::TrialStore::open(db_path, db::TrialStore::Access::read_only);
    d_.events = store.events(id);
    d_.events_ready.store(true, std::memory_order_release);
    if (!load_chunks<TelemetrySample>(d_.telemetry, db::telemetry_columns(), store, id, db::SampleStream::telemetry,
                                      stop_))
      load_stream<TelemetrySample>(d_.telemetry, db::telemetry_columns(),
                                   [&](db::TimeRange r) { return store.telemetry(id, r); }, stop_);
    d_.telemetry.build_indexes();
    d_.telemetry_ms = ms_since(t0_);
    {
      const auto t = d_.telemetry.time();
      std::vector<std::span<const float>> feet;
      for (const char* f : kFootNames) feet.push_back(d_.telemetry.real(fmt::format("foot_force_{}", f)));
      d_.four_foot = plot::all_above(t, feet, d_.context.contact_threshold);
      d_.dwell_ready.store(true, std::memory_order_release);
    }
    for (const auto& f : store.frames(id, {}, false)) d_.frame_t_s.push_back(f.t_s);
    d_.frames_ready.store(true, std::memory_order_release);
    if (!load_chunks<TruthSample>(d_.truth, db::truth_columns(), store, id, db::SampleStream::truth, stop_))
      load_stream<TruthSample>(d_.truth, db::truth_columns(), [&](db::TimeRange r) { return store.truth(id, r); },
                               stop_);
    d_.truth.build_indexes();
  } catch (const std::exception& e) {
    d_.error = e.what();
  }
  d_.complete_ms = ms_since(t0_);
  d_.complete.store(true, std::memory_order_release);
}

const RoiImage* RecordedSource::frame_at(double t_s) {
  if (!d_.frames_ready.load(std::memory_order_acquire) || d_.frame_t_s.empty()) return nullptr;
  const auto it = std::upper_bound(d_.frame_t_s.begin(), d_.frame_t_s.end(), t_s);
  if (it == d_.frame_t_s.begin()) return nullptr;
  const auto index = static_cast<std::size_t>(it - d_.frame_t_s.begin() - 1);
  if (image_ && image_->index == index) return &*image_;
  const double ft = d_.frame_t_s[index];
  const auto frames = store_->frames(d_.info.id, {ft, ft}, true);
  if (frames.empty()) return nullptr;
  auto out = decode_roi_frame(frames[0].data, index, ft, d_.context);
  if (!out) return nullptr;
  image_ = std::move(*out);
  return &*image_;
}

}  // namespace

std::optional<RoiImage> decode_roi_frame(const std::vector<std::uint8_t>& bytes, std::size_t index, double t_s,
                                         const TrialContext& context) {
  if (bytes.empty()) return std::nullopt;
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8UC1, const_cast<std::uint8_t*>(bytes.data()));
  const cv::Mat img = cv::imdecode(raw, cv::IMREAD_COLOR);
  if (img.empty()) return std::nullopt;
  cv::Mat rgba;
  cv::cvtColor(img, rgba, cv::COLOR_BGR2RGBA);
  RoiImage out;
  out.index = index;
  out.t_s = t_s;
  out.width = rgba.cols;
  out.height = rgba.rows;
  out.rgba.assign(rgba.data, rgba.data + rgba.total() * rgba.elemSize());
  if (context.line_pipeline) out.line = detect_on_crop(img, *context.line_pipeline);
  return out;
}

std::unique_ptr<TrialSource> open_recorded(const std::string& db_path, std::int64_t trial_id) {
  return std::make_unique<RecordedSource>(db_path, trial_id);
}

}  // namespace s2d::console
