#include "blind_fixture.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>

#include "db/recording/recorder.hpp"
#include "db/store/sqlite_util.hpp"
#include "db/store/trial_store.hpp"

namespace s2d::console::test {

void write_bar_video(const std::string& path, int frames, double fps) {
  cv::VideoWriter w(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), fps, cv::Size(kVideoW, kVideoH));
  if (!w.isOpened()) throw std::runtime_error("OpenCV cannot write MJPG into " + path);
  for (int k = 0; k < frames; ++k) {
    cv::Mat img(kVideoH, kVideoW, CV_8UC3, cv::Scalar(30, 30, 30));
    cv::rectangle(img, cv::Rect(bar_x(k), 0, kBarW, kVideoH), cv::Scalar(255, 255, 255), cv::FILLED);
    w.write(img);
  }
}

int read_bar_index(const std::vector<std::uint8_t>& rgba, int width, int height) {
  if (width != kVideoW || height != kVideoH) return -1;
  int best_k = -1;
  double best = 0;
  for (int k = 0; bar_x(k) + kBarW <= kVideoW; ++k) {
    double sum = 0;
    for (int y = 0; y < height; ++y)
      for (int x = bar_x(k) + 1; x < bar_x(k) + kBarW - 1; ++x) sum += rgba[(static_cast<std::size_t>(y) * width + x) * 4];
    const double mean = sum / (height * (kBarW - 2));
    if (mean > best) best = mean, best_k = k;
  }
  return best > 200 ? best_k : -1;
}

std::vector<BlindTrial> make_blind_store(const std::string& db_path, const std::string& video_dir, int n) {
  {
    db::TrialSpec placeholder;
    placeholder.kind = "line";
    placeholder.software_version = "test";
    placeholder.course_name = "paper";
    db::Recorder r(db_path, placeholder);
    r.finish();
  }
  {
    // Ids far from the positions "trial k of n", so that finding an id in the view means something.
    db::sql::Connection c(db_path, db::sql::OpenMode::read_write);
    c.exec("UPDATE trials SET id = 700000 WHERE id = 1", "move the placeholder trial's id");
  }
  auto store = db::TrialStore::open(db_path, db::TrialStore::Access::read_write);
  store.create_campaign("dose_cell_study", "ablation");
  std::vector<BlindTrial> out;
  for (int i = 0; i < n; ++i) {
    BlindTrial t;
    t.kind = i % 3 == 2 ? "corridor" : "stair";
    t.cadence = i % 2 ? "continuous" : "settle";
    t.rate_hz = 13.7 + 4.1 * i;       // 13.7, 17.8, 21.9, ...
    t.margin_deg = 3.125 + 1.25 * i;  // 3.125, 4.375, ...
    t.seed = 910001 + 37 * i;
    db::TrialSpec spec;
    spec.kind = t.kind;
    spec.config_json = fmt::format(R"({{"cadence": "{}", "rate_hz": {}, "recovery_margin_deg": {}}})", t.cadence,
                                   t.rate_hz, t.margin_deg);
    spec.seed = t.seed;
    spec.software_version = "test";
    spec.course_name = "paper";
    spec.campaign = "dose_cell_study";
    spec.cell_key = fmt::format("rate_hz={},cadence={}", t.rate_hz, t.cadence);
    db::Recorder r(db_path, spec);
    TelemetrySample s;
    for (int k = 0; k < 10; ++k) {
      s.t_s = 0.1 * k;
      s.imu_pitch_deg = static_cast<float>(k);
      r.record(s);
    }
    r.finish();
    t.id = r.trial_id();
    t.has_video = i + 1 < n;
    if (t.has_video) {
      const std::string file = fmt::format("{}/cam_{}.avi", video_dir, i);
      write_bar_video(file, kVideoFrames, 10.0);
      db::VideoAttachment v;
      v.trial_id = t.id;
      v.path = file;
      v.resolved_path = std::filesystem::absolute(file).string();
      v.offset_s = -0.5;
      v.n_frames = kVideoFrames;
      v.fps = 10.0;
      store.attach_video(v);
    }
    out.push_back(t);
  }
  store.add_label(out[0].id, "operator", "op", "overshoot", "");
  store.add_label(out[0].id, "blind_coder", "zed_other", "fall", "");
  return out;
}

}  // namespace s2d::console::test
