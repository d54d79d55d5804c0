// --bench-live: the live console's figures. A forked publisher process plays the agent's side of the
// link (rt/s2d/trial/event, 500 Hz telemetry, 30 Hz ROI JPEGs of ~20-40 kB) over DDS; this process is
// the console on the same domain: the LiveLink records into a temporary store and feeds the LiveSource,
// and the headless renderer draws the stair layout at ~60 frames/s following the trial. Per telemetry
// sample: stamp_ns (the publisher's wall clock when it wrote it) -> the end of the first frame whose
// build saw it and whose GL work finished (glFinish). At the end: samples sent against rows in the plot
// buffer, seq gaps, the store's committed rows. Prints what it saw.
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <thread>

#include "console/app/actions.hpp"
#include "console/app/gl_render.hpp"
#include "console/app/live_actions.hpp"
#include "console/app/live_link.hpp"
#include "console/app/run_modes.hpp"
#include "db/store/trial_store.hpp"
#include "shared/dds/dds.hpp"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"

namespace s2d::console {
namespace {

namespace topics = dds::topics;
constexpr double kTelemetryHz = 500, kRoiHz = 30;
constexpr std::uint64_t kUid = 700001;

std::vector<std::vector<std::uint8_t>> camera_jpegs(int w, int h) {
  std::vector<std::vector<std::uint8_t>> out;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 9.0f);
  for (int k = 0; k < 8; ++k) {
    cv::Mat img(h, w, CV_8UC3);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          img.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<std::uint8_t>(90 + 0.3 * x + 0.2 * y + 20 * c + 8 * k + noise(rng));
    std::vector<std::uint8_t> jpeg;
    cv::imencode(".jpg", img, jpeg, {cv::IMWRITE_JPEG_QUALITY, 80});
    out.push_back(std::move(jpeg));
  }
  return out;
}

// The agent's side, in the forked child: writes the trial and reports "sent N" on `out_fd`.
[[noreturn]] void publish(int domain, double duration_s, int out_fd) {
  int code = 0;
  try {
    const auto jpegs = camera_jpegs(320, 96);
    dds::Participant pp(domain);
    dds::Writer<s2d_msg_Telemetry> tel(pp, s2d_msg_Telemetry_desc, topics::kTelemetry, topics::telemetry_qos());
    dds::Writer<s2d_msg_RoiImage> roi(pp, s2d_msg_RoiImage_desc, topics::kRoi, topics::roi_qos());
    dds::Writer<s2d_msg_TrialEvent> ev(pp, s2d_msg_TrialEvent_desc, topics::kTrialEvent, topics::trial_event_qos());
    while (tel.matched_readers() == 0 || roi.matched_readers() == 0 || ev.matched_readers() == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    const auto send_event = [&](const char* kind, double t_s, const std::string& json) {
      msg::TrialEventWire e;
      e.trial_uid = kUid;
      e.stamp_ns = dds::wall_clock_ns();
      e.event = event_from_text(t_s, kind, "bench-live");
      e.json = json;
      ev.write(msg::to_msg(e));
    };
    send_event("started", 0.0, R"({"kind":"stair","seed":1,"rate_hz":500})");
    dds_wait_for_acks(ev.get(), DDS_SECS(5));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto start = std::chrono::steady_clock::now();
    const long n = static_cast<long>(duration_s * kTelemetryHz);
    long sent = 0, roi_sent = 0;
    for (long i = 0; i < n; ++i) {
      std::this_thread::sleep_until(start + std::chrono::microseconds(i * 2000));
      const double t_s = static_cast<double>(i) / kTelemetryHz;
      msg::TelemetryWire w;
      w.trial_uid = kUid;
      w.seq = static_cast<std::uint32_t>(i);
      w.sample.t_s = t_s;
      w.sample.upper_state = UpperState::STAIR_TRAVERSAL;
      w.sample.imu_pitch_deg = static_cast<float>(10.0 * std::sin(t_s));
      w.sample.foot_force = {30, 31, 32, 33};
      w.sample.loop_period_s = 0.002f;
      w.stamp_ns = dds::wall_clock_ns();
      sent += tel.write(msg::to_msg(w)) ? 1 : 0;
      if (t_s >= static_cast<double>(roi_sent) / kRoiHz) {
        msg::RoiImageWire r;
        r.trial_uid = kUid;
        r.seq = static_cast<std::uint32_t>(roi_sent);
        r.t_s = t_s;
        r.width_px = 320;
        r.height_px = 96;
        r.encoding = "jpeg";
        r.data = jpegs[static_cast<std::size_t>(roi_sent) % jpegs.size()];
        r.stamp_ns = dds::wall_clock_ns();
        roi.write(msg::to_msg(r));
        ++roi_sent;
      }
    }
    send_event("finished", static_cast<double>(n) / kTelemetryHz, R"({"success":true})");
    dds_wait_for_acks(ev.get(), DDS_SECS(10));
    const std::string line = fmt::format("sent {} {}\n", sent, roi_sent);
    if (write(out_fd, line.data(), line.size()) < 0) code = 3;
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench-live publisher: %s\n", e.what());
    code = 2;
  }
  _exit(code);
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one;
  in >> one;
  return one;
}

}  // namespace

int run_bench_live(const ConsoleOptions& o) {
  const int domain = o.domain.value_or(231);
  const auto db = std::filesystem::temp_directory_path() / fmt::format("s2d-bench-live-{}.sqlite", getpid());
  std::filesystem::remove(db);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("bench-live: pipe failed");
  const pid_t child = fork();  // before this process makes any DDS entity
  if (child == 0) {
    close(fds[0]);
    publish(domain, o.bench_live_s, fds[1]);
  }
  close(fds[1]);
  std::cout << fmt::format("bench-live: {} s of 500 Hz telemetry + 30 Hz ROI on domain {}, publisher pid {}, "
                           "store {}, frame {}x{}\n",
                           o.bench_live_s, domain, child, db.string(), o.width, o.height);
  std::vector<double> latency_ms;  // one per telemetry sample: stamp -> the frame that first drew it
  latency_ms.reserve(static_cast<std::size_t>(o.bench_live_s * kTelemetryHz) + 1024);
  double frame_ms_sum = 0;
  std::int64_t frames = 0, measured = 0;
  std::size_t drawn = 0;
  std::shared_ptr<LiveSource> src;
  {
    AppState s = open_app(db.string(), o.layout_dir);
    join_domain(s, domain, o.iface, "bench-live-console");
    HeadlessRenderer r(o.width, o.height);
    const auto t_begin = std::chrono::steady_clock::now();
    const auto t_end = t_begin + std::chrono::duration<double>(o.bench_live_s + 60);
    while (std::chrono::steady_clock::now() < t_end) {
      const auto frame_start = std::chrono::steady_clock::now();
      // Rows published before the frame's build are the ones this frame draws.
      const std::size_t ready = src ? src->data().telemetry.ready() : 0;
      r.frame(s, 1.0 / 60);
      r.finish();
      ++frames;
      frame_ms_sum += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - frame_start).count();
      if (!src) src = s.live.link->newest();
      if (src && drawn < ready) {
        const std::int64_t now_ns = dds::wall_clock_ns();
        for (std::size_t i = drawn; i < ready; ++i)
          latency_ms.push_back(static_cast<double>(now_ns - src->stamp_ns(i)) * 1e-6);
        measured += static_cast<std::int64_t>(ready - drawn);
        drawn = ready;
      }
      if (src && src->complete() && drawn == src->data().telemetry.ready()) break;
      std::this_thread::sleep_until(frame_start + std::chrono::microseconds(16667));
    }
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_begin).count();
    std::string line(64, '\0');
    const auto n = read(fds[0], line.data(), line.size());
    line.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
    int status = 0;
    waitpid(child, &status, 0);
    long sent = -1, roi_sent = -1;
    std::sscanf(line.c_str(), "sent %ld %ld", &sent, &roi_sent);
    const auto recs = s.live.link->recordings();
    const auto st = s.live.link->recorder_stats();
    s.live.link.reset();  // recorder stopped: the trial is closed in the store
    const std::size_t rows = src ? src->data().telemetry.ready() : 0;
    // Contiguity of what is in the plot buffer: t_s must step by exactly one period.
    std::int64_t gaps = 0;
    if (src) {
      const auto t = src->data().telemetry.time();
      for (std::size_t i = 1; i < t.size(); ++i)
        if (std::llround((t[i] - t[i - 1]) * kTelemetryHz) != 1) ++gaps;
    }
    const auto store = db::TrialStore::open(db.string(), db::TrialStore::Access::read_only);
    const auto trials = store.trials();
    const std::int64_t committed = trials.empty() ? -1 : trials.back().rows.telemetry;
    std::sort(latency_ms.begin(), latency_ms.end());
    const auto quantile = [&](double q) {
      return latency_ms.empty() ? 0.0 : latency_ms[static_cast<std::size_t>(q * static_cast<double>(latency_ms.size() - 1))];
    };
    std::cout << fmt::format(
        "bench-live: telemetry sent {}, in the plot buffer {} (missing {}), buffer gaps {}, store rows {}; ROI sent {}, "
        "taken {}\n",
        sent, rows, sent - static_cast<long>(rows), gaps, committed, roi_sent, st.taken.frames);
    std::cout << fmt::format(
        "bench-live: sample -> first frame drawing it: p50 {:.1f} ms, p99 {:.1f} ms, max {:.1f} ms over {} samples; "
        "{} frames ({:.1f}/s, {:.1f} ms each to build and draw); DDS one-way telemetry p99 {:.2f} ms; load {}\n",
        quantile(0.5), quantile(0.99), quantile(1.0), measured, frames, static_cast<double>(frames) / elapsed_s,
        frame_ms_sum / static_cast<double>(std::max<std::int64_t>(frames, 1)), st.telemetry_latency.p99_us / 1e3,
        load_average());
    (void)recs;
  }
  std::filesystem::remove(db);
  std::filesystem::remove(db.string() + "-wal");
  std::filesystem::remove(db.string() + "-shm");
  return 0;
}

}  // namespace s2d::console
