#include "console/dds/trial_track.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>


namespace s2d::console {

void count_refusal(HostileCounts& c, Refusal r) {
  switch (r) {
    case Refusal::none:
      break;
    case Refusal::non_finite_time:
      ++c.non_finite_time;
      break;
    case Refusal::out_of_order:
      ++c.out_of_order;
      break;
    case Refusal::oversized_image:
      ++c.oversized_image;
      break;
    case Refusal::malformed_image:
      ++c.malformed_image;
      break;
  }
}

namespace {

// The store's rule (db check): the bytes begin with their encoding's signature.
bool starts_like_encoding(const s2d_msg_RoiImage& m) {
  static constexpr std::uint8_t kJpeg[] = {0xFF, 0xD8, 0xFF};
  static constexpr std::uint8_t kPng[] = {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A};
  auto starts = [&](const std::uint8_t* sig, std::uint32_t n) {
    return m.data._length >= n && std::memcmp(m.data._buffer, sig, n) == 0;
  };
  if (std::strcmp(m.encoding, "jpeg") == 0) return starts(kJpeg, sizeof kJpeg);
  if (std::strcmp(m.encoding, "png") == 0) return starts(kPng, sizeof kPng);
  return false;
}

}  // namespace

bool finite_time(double t_s, std::int64_t stamp_ns) {
  return std::isfinite(t_s) && t_s >= 0.0 && stamp_ns > 0;
}

SeqVerdict classify(const SeqCursor& c, std::int64_t seq, double t_s) {
  if (seq > c.last_seq) return t_s > c.last_t_s ? SeqVerdict::next : SeqVerdict::repeat;
  if (c.last_seq - seq >= SeqCursor::kWindow || c.seen[static_cast<std::size_t>(seq % SeqCursor::kWindow)])
    return SeqVerdict::repeat;
  return t_s < c.last_t_s ? SeqVerdict::late : SeqVerdict::repeat;
}

void accept(SeqCursor& c, SeqVerdict v, std::int64_t seq, double t_s) {
  const auto slot = [](std::int64_t s) { return static_cast<std::size_t>(s % SeqCursor::kWindow); };
  if (v == SeqVerdict::late) {
    c.seen[slot(seq)] = true;
    --c.missing;
    ++c.late;
    return;
  }
  if (seq - c.last_seq > SeqCursor::kWindow) {
    std::fill(c.seen.begin(), c.seen.end(), false);
  } else {
    for (std::int64_t s = c.last_seq + 1; s < seq; ++s) c.seen[slot(s)] = false;
  }
  c.missing += seq - c.last_seq - 1;
  c.seen[slot(seq)] = true;
  c.last_seq = seq;
  c.last_t_s = t_s;
}

Refusal check_telemetry(const TrialTrack& t, const s2d_msg_Telemetry& m, SeqVerdict& order) {
  if (!finite_time(m.t_s, m.stamp_ns)) return Refusal::non_finite_time;
  order = classify(t.telemetry_order, m.seq, m.t_s);
  return order == SeqVerdict::repeat ? Refusal::out_of_order : Refusal::none;
}

Refusal check_frame(const TrialTrack& t, const s2d_msg_RoiImage& m, const DdsRecorderOptions& o,
                    SeqVerdict& order) {
  if (!finite_time(m.t_s, m.stamp_ns)) return Refusal::non_finite_time;
  if (m.data._length > o.max_roi_bytes || m.width_px > o.max_roi_side_px || m.height_px > o.max_roi_side_px)
    return Refusal::oversized_image;
  if (m.data._buffer == nullptr || m.width_px == 0 || m.height_px == 0 || !starts_like_encoding(m))
    return Refusal::malformed_image;
  order = classify(t.frame_order, m.seq, m.t_s);
  return order == SeqVerdict::repeat ? Refusal::out_of_order : Refusal::none;
}

double trial_silence_s(const std::string& config_json, double option_s) {
  const auto j = nlohmann::json::parse(config_json, nullptr, false);
  if (j.is_object() && j.contains("rate_hz") && j["rate_hz"].is_number()) {
    const double rate_hz = j["rate_hz"].get<double>();
    if (std::isfinite(rate_hz) && rate_hz > 0.0) return std::max(option_s, 3.0 / rate_hz);
  }
  return option_s;
}

}  // namespace s2d::console
