// The console's DDS link under its target load: telemetry at 500 Hz plus ROI
// JPEGs (~20-40 kB) at 30 Hz from a separate publisher process over loopback into the DdsRecorder and
// its SQLite file, for --duration-s (default 600 s = 10 minutes). Reports per stream the samples sent,
// received and lost (by seq), the one-way latency p50/p99/max (stamp_ns -> taken), the rows committed
// and the recorder process's CPU. Not a ctest test.
//   CYCLONEDDS_URI=file://$PWD/assets/cyclonedds-loopback.xml
//   build/tests/dds_record/bench_dds_link [--duration-s 600] [--domain 179] [--db FILE] [--keep-db]
//                                         [--scheduling realtime|normal] [--delivery-probe]
//                                         [--keep-cpus-awake]
// --scheduling realtime (the default) runs the link's latency-critical threads SCHED_FIFO, as a
// deployment should: the publisher's writing thread and Cyclone's receive threads in both processes
// (the recorder takes the streams in listeners on its receive threads; its own thread and the store's
// writer threads run SCHED_OTHER by design). Without the permission (root, CAP_SYS_NICE or
// RLIMIT_RTPRIO) it falls back to normal scheduling and says so.
// --delivery-probe adds a listener reader per stream to split the latency (see DeliveryProbe).
// --keep-cpus-awake runs SCHED_IDLE spinners in the recorder's process for the run (shared/dds/keep_awake.hpp).
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <string>
#include <thread>

#include "console/dds/dds_recorder.hpp"
#include "console/dds/latency_histogram.hpp"
#include "shared/dds/keep_awake.hpp"
#include "shared/dds/topics.hpp"
#include "shared/msg/s2d_convert.hpp"
#include "tests/dds_record/child_process.hpp"

using namespace s2d;
namespace topics = s2d::dds::topics;

namespace {

struct BenchConfig {
  double duration_s = 600.0;
  int domain = 179;
  double telemetry_hz = 500.0;
  double roi_hz = 30.0;
  std::string db;
  bool keep_db = false;
  bool realtime = true;         // --scheduling realtime|normal
  bool keep_cpus_awake = false;  // --keep-cpus-awake
  bool delivery_probe = false;  // --delivery-probe
};
BenchConfig g_cfg;
std::string g_self;

// Eight distinct camera-like JPEGs of 20-40 kB (smooth shading plus sensor noise).
std::vector<std::vector<std::uint8_t>> make_jpegs(int& width, int& height) {
  width = 320;
  height = 240;
  std::vector<std::vector<std::uint8_t>> out;
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.0f, 9.0f);
  for (int k = 0; k < 8; ++k) {
    cv::Mat img(height, width, CV_8UC3);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x)
        for (int c = 0; c < 3; ++c)
          img.at<cv::Vec3b>(y, x)[c] =
              cv::saturate_cast<std::uint8_t>(90 + 0.3 * x + 0.2 * y + 20 * c + 8 * k + noise(rng));
    std::vector<std::uint8_t> jpeg;
    for (int q = 95; q >= 30; q -= 5) {
      cv::imencode(".jpg", img, jpeg, {cv::IMWRITE_JPEG_QUALITY, q});
      if (jpeg.size() <= 40 * 1024) break;
    }
    out.push_back(std::move(jpeg));
  }
  return out;
}

// The publisher process: the agent's side of the link.
int run_publisher(const BenchConfig& c) {
  int w = 0, h = 0;
  const auto jpegs = make_jpegs(w, h);
  dds::Participant pp(c.domain);
  dds::Writer<s2d_msg_Telemetry> tel(pp, s2d_msg_Telemetry_desc, topics::kTelemetry, topics::telemetry_qos());
  dds::Writer<s2d_msg_RoiImage> roi(pp, s2d_msg_RoiImage_desc, topics::kRoi, topics::roi_qos());
  dds::Writer<s2d_msg_TrialEvent> ev(pp, s2d_msg_TrialEvent_desc, topics::kTrialEvent,
                                     topics::trial_event_qos());
  // After the participant exists, so Cyclone's other threads (timed events, discovery) stay normal.
  dds::RealtimeResult recv_rt;
  if (c.realtime) {
    dds::make_current_thread_realtime();  // reported below as the thread's actual policy
    recv_rt = dds::make_receive_threads_realtime();
  }
  while (tel.matched_readers() == 0 || roi.matched_readers() == 0 || ev.matched_readers() == 0)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::size_t jpeg_bytes = 0;
  for (const auto& j : jpegs) jpeg_bytes += j.size();
  std::cout << "ready " << jpeg_bytes / jpegs.size() << " " << (dds::thread_is_realtime() ? 1 : 0) << " "
            << recv_rt.raised << " " << recv_rt.refused << std::endl;
  std::string go;
  if (!std::getline(std::cin, go)) return 4;

  constexpr std::uint64_t kUid = 500030;
  auto send_event = [&](const char* kind, double t_s, const std::string& json) {
    msg::TrialEventWire e;
    e.trial_uid = kUid;
    e.stamp_ns = dds::wall_clock_ns();
    e.event = event_from_text(t_s, kind, "bench");
    e.json = json;
    ev.write(msg::to_msg(e));
  };
  send_event("started", 0.0, "{\"kind\":\"stair\",\"seed\":1,\"rate_hz\":500}");
  // The recorder holds stream samples that come before their trial's `started` and replays them
  // once it has opened the trial; waiting until the event is acknowledged and the trial open keeps
  // the measurement to the link itself.
  dds_wait_for_acks(ev.get(), DDS_SECS(5));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const auto start = std::chrono::steady_clock::now();
  const auto tel_period = std::chrono::duration<double>(1.0 / c.telemetry_hz);
  const long n_tel = static_cast<long>(c.duration_s * c.telemetry_hz);
  const double roi_period_s = 1.0 / c.roi_hz;
  long roi_sent = 0, tel_sent = 0, late_ticks = 0;
  for (long i = 0; i < n_tel; ++i) {
    const auto due = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(tel_period * i);
    if (std::chrono::steady_clock::now() > due + std::chrono::milliseconds(1)) ++late_ticks;
    std::this_thread::sleep_until(due);
    const double t_s = static_cast<double>(i) / c.telemetry_hz;
    msg::TelemetryWire tw;
    tw.trial_uid = kUid;
    tw.seq = static_cast<std::uint32_t>(i);
    tw.sample.t_s = t_s;
    tw.sample.upper_state = UpperState::STAIR_TRAVERSAL;
    tw.sample.imu_pitch_deg = static_cast<float>(10.0 * std::sin(t_s));
    tw.sample.foot_force = {30, 31, 32, 33};
    tw.sample.loop_period_s = static_cast<float>(1.0 / c.telemetry_hz);
    tw.stamp_ns = dds::wall_clock_ns();
    tel_sent += tel.write(msg::to_msg(tw)) ? 1 : 0;
    if (t_s >= static_cast<double>(roi_sent) * roi_period_s) {
      msg::RoiImageWire r;
      r.trial_uid = kUid;
      r.seq = static_cast<std::uint32_t>(roi_sent);
      r.t_s = t_s;
      r.width_px = w;
      r.height_px = h;
      r.encoding = "jpeg";
      r.data = jpegs[static_cast<std::size_t>(roi_sent) % jpegs.size()];
      r.stamp_ns = dds::wall_clock_ns();
      roi.write(msg::to_msg(r));
      ++roi_sent;
    }
  }
  send_event("finished", static_cast<double>(n_tel) / c.telemetry_hz, "{\"success\":true}");
  dds_wait_for_acks(ev.get(), DDS_SECS(10));
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  const double cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
                       static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
  std::cout << "sent " << tel_sent << " " << roi_sent << " " << late_ticks << " " << cpu_s << std::endl;
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return 0;
}

// --delivery-probe: a second reader per stream in the recorder's participant whose listener runs on
// Cyclone's receive thread at delivery. It splits the one-way latency into the writer's call
// (stamp_ns -> Cyclone's source timestamp, taken inside dds_write), the way to delivery into the
// reader cache, and what the recorder adds (its own listener runs on the same receive thread, so
// about the other reader's delivery and take).
struct ProbeStream {
  std::mutex m;
  console::LatencyHistogram to_write_call;  // stamp_ns -> source_timestamp
  console::LatencyHistogram to_delivery;    // stamp_ns -> delivered on the receive thread
};

template <class T>
void probe_on_data(dds_entity_t reader, void* arg) {
  auto* st = static_cast<ProbeStream*>(arg);
  constexpr int kBatch = 16;
  void* buf[kBatch] = {nullptr};
  dds_sample_info_t info[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(reader, buf, info, kBatch, kBatch);
    if (n <= 0) break;
    const std::int64_t now_ns = dds::wall_clock_ns();
    {
      std::lock_guard lock(st->m);
      for (int i = 0; i < n; ++i) {
        if (!info[i].valid_data) continue;
        const std::int64_t stamp_ns = static_cast<const T*>(buf[i])->stamp_ns;
        st->to_write_call.add(info[i].source_timestamp - stamp_ns);
        st->to_delivery.add(now_ns - stamp_ns);
      }
    }
    dds_return_loan(reader, buf, n);
    if (n < kBatch) break;
  }
}

class DeliveryProbe {
 public:
  explicit DeliveryProbe(const dds::Participant& pp)
      : tel_(make_reader<s2d_msg_Telemetry>(pp, s2d_msg_Telemetry_desc, topics::kTelemetry, &tel_st_)),
        roi_(make_reader<s2d_msg_RoiImage>(pp, s2d_msg_RoiImage_desc, topics::kRoi, &roi_st_)) {}
  ~DeliveryProbe() { stop(); }
  void stop() {  // no callback runs once the readers are gone
    tel_ = dds::Entity();
    roi_ = dds::Entity();
  }
  ProbeStream& telemetry() { return tel_st_; }
  ProbeStream& roi() { return roi_st_; }

 private:
  template <class T>
  static dds::Entity make_reader(const dds::Participant& pp, const dds_topic_descriptor_t& desc,
                                 const char* topic, ProbeStream* st) {
    dds_listener_t* l = dds_create_listener(st);
    dds_lset_data_available(l, &probe_on_data<T>);
    dds::Qos q(dds::best_effort(4096));
    dds::Entity r(dds::check(dds_create_reader(pp.get(), dds::make_topic(pp, desc, topic), q.get(), l),
                             "dds_create_reader (delivery probe)"));
    dds_delete_listener(l);
    return r;
  }
  ProbeStream tel_st_, roi_st_;
  dds::Entity tel_, roi_;
};

double process_cpu_s() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

void BM_DdsLinkTelemetry500HzRoi30Hz(benchmark::State& state) {
  const BenchConfig& c = g_cfg;
  for (auto _ : state) {
    std::filesystem::remove(c.db);
    std::filesystem::remove(c.db + "-wal");
    std::filesystem::remove(c.db + "-shm");
    test::ChildProcess pub({g_self, "--publisher", "--domain", std::to_string(c.domain), "--duration-s",
                            std::to_string(c.duration_s), "--telemetry-hz", std::to_string(c.telemetry_hz),
                            "--roi-hz", std::to_string(c.roi_hz), "--scheduling",
                            c.realtime ? "realtime" : "normal"});
    std::unique_ptr<dds::KeepCpusAwake> awake;
    if (c.keep_cpus_awake) awake = std::make_unique<dds::KeepCpusAwake>();
    dds::Participant pp(c.domain);
    // The receive threads exist now; the recorder's threads inherit this thread's scheduling.
    dds::RealtimeResult recv_rt;
    if (c.realtime) {
      recv_rt = dds::make_receive_threads_realtime();
      dds::make_current_thread_realtime();  // reported below as the thread's actual policy
    }
    const bool recorder_rt = dds::thread_is_realtime();
    std::unique_ptr<DeliveryProbe> probe;
    if (c.delivery_probe) probe = std::make_unique<DeliveryProbe>(pp);
    console::DdsRecorderOptions o;
    o.db_path = c.db;
    o.agent_silence_s = 5.0;
    console::DdsRecorder rec(pp, o);
    const auto ready = pub.read_line(std::chrono::seconds(30));
    if (!ready || ready->rfind("ready", 0) != 0) {
      state.SkipWithError("the publisher did not start");
      return;
    }
    double jpeg_bytes = 0;
    int pub_writer_rt = 0, pub_recv_raised = 0, pub_recv_refused = 0;
    std::sscanf(ready->c_str(), "ready %lf %d %d %d", &jpeg_bytes, &pub_writer_rt, &pub_recv_raised,
                &pub_recv_refused);
    while (rec.stats().telemetry_writers == 0 || rec.stats().roi_writers == 0 ||
           rec.stats().event_writers == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const double cpu0 = process_cpu_s() - (awake ? awake->cpu_s() : 0.0);  // spinners left out
    const auto t0 = std::chrono::steady_clock::now();
    pub.write_line("go");
    std::optional<std::string> sent;
    while (!(sent = pub.read_line(std::chrono::seconds(5)))) {
      if (!pub.running()) break;
    }
    while (rec.stats().closed_trials < 1) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_s = process_cpu_s() - (awake ? awake->cpu_s() : 0.0) - cpu0;
    rec.stop();
    if (probe) probe->stop();
    pub.wait(std::chrono::seconds(10));
    long tel_sent = 0, roi_sent = 0, late = 0;
    double pub_cpu_s = 0;
    if (sent) std::sscanf(sent->c_str(), "sent %ld %ld %ld %lf", &tel_sent, &roi_sent, &late, &pub_cpu_s);
    const auto s = rec.stats();
    const auto tr = rec.trials().at(0);
    state.counters["telemetry_sent"] = static_cast<double>(tel_sent);
    state.counters["telemetry_received"] = static_cast<double>(tr.received.telemetry);
    state.counters["telemetry_lost"] = static_cast<double>(tel_sent - tr.received.telemetry);
    state.counters["telemetry_seq_gaps"] = static_cast<double>(tr.telemetry_seq_gaps);
    state.counters["roi_sent"] = static_cast<double>(roi_sent);
    state.counters["roi_received"] = static_cast<double>(tr.received.frames);
    state.counters["roi_lost"] = static_cast<double>(roi_sent - tr.received.frames);
    state.counters["tel_p50_us"] = s.telemetry_latency.p50_us;
    state.counters["tel_p99_us"] = s.telemetry_latency.p99_us;
    state.counters["tel_max_us"] = s.telemetry_latency.max_us;
    state.counters["roi_p50_us"] = s.roi_latency.p50_us;
    state.counters["roi_p99_us"] = s.roi_latency.p99_us;
    state.counters["roi_max_us"] = s.roi_latency.max_us;
    state.counters["telemetry_late"] = static_cast<double>(tr.telemetry_late);
    state.counters["roi_late"] = static_cast<double>(tr.frame_late);
    state.counters["committed_telemetry"] = static_cast<double>(tr.committed.telemetry);
    state.counters["committed_frames"] = static_cast<double>(tr.committed.frames);
    state.counters["committed_events"] = static_cast<double>(tr.committed.events);
    state.counters["recorder_cpu_pct"] = 100.0 * cpu_s / wall_s;
    state.counters["realtime_threads"] =
        (pub_writer_rt ? 1 : 0) + (recorder_rt ? 1 : 0) + pub_recv_raised + recv_rt.raised;
    std::printf(
        "\nDDS link over loopback, %.0f s (wall %.1f s), telemetry %.0f Hz + ROI %.0f Hz (JPEG %.1f kB "
        "mean):\n"
        "  telemetry: sent %ld, received %lld, lost %lld (seq gaps %lld); latency p50 %.0f us, p99 %.0f us, "
        "max %.0f us\n"
        "  ROI:       sent %ld, received %lld, lost %lld (seq gaps %lld); latency p50 %.0f us, p99 %.0f us, "
        "max %.0f us\n"
        "  events: received %lld; committed rows: telemetry %lld, frames %lld, events %lld; dropped "
        "%lld/%lld\n"
        "  arrived after a later sample (recorded): telemetry %lld, ROI %lld; hostile %lld (out of order "
        "%lld)\n"
        "  publisher late ticks (>1 ms) %ld; CPU: recorder process %.1f%% of a core, publisher "
        "%.1f%%\n"
        "  scheduling (%s requested): publisher writing thread %s, thread creating the recorder %s; "
        "Cyclone receive threads (the recorder's stream listeners) SCHED_FIFO: publisher %d of %d, "
        "recorder %d of %d; CPUs kept awake: %s\n",
        c.duration_s, wall_s, c.telemetry_hz, c.roi_hz, jpeg_bytes / 1000.0, tel_sent,
        static_cast<long long>(tr.received.telemetry),
        static_cast<long long>(tel_sent - tr.received.telemetry),
        static_cast<long long>(tr.telemetry_seq_gaps), s.telemetry_latency.p50_us, s.telemetry_latency.p99_us,
        s.telemetry_latency.max_us, roi_sent, static_cast<long long>(tr.received.frames),
        static_cast<long long>(roi_sent - tr.received.frames), static_cast<long long>(tr.frame_seq_gaps),
        s.roi_latency.p50_us, s.roi_latency.p99_us, s.roi_latency.max_us,
        static_cast<long long>(tr.received.events), static_cast<long long>(tr.committed.telemetry),
        static_cast<long long>(tr.committed.frames), static_cast<long long>(tr.committed.events),
        static_cast<long long>(tr.dropped.telemetry), static_cast<long long>(tr.dropped.frames),
        static_cast<long long>(tr.telemetry_late), static_cast<long long>(tr.frame_late),
        static_cast<long long>(s.hostile.total()), static_cast<long long>(s.hostile.out_of_order), late,
        100.0 * cpu_s / wall_s, 100.0 * pub_cpu_s / wall_s, c.realtime ? "realtime" : "normal",
        pub_writer_rt ? "SCHED_FIFO" : "normal", recorder_rt ? "SCHED_FIFO" : "normal", pub_recv_raised,
        pub_recv_raised + pub_recv_refused, recv_rt.raised, recv_rt.raised + recv_rt.refused,
        awake ? "yes (their CPU not counted above)" : "no");
    if (probe) {
      for (auto [name, st] : {std::pair<const char*, ProbeStream*>{"telemetry", &probe->telemetry()},
                              std::pair<const char*, ProbeStream*>{"ROI", &probe->roi()}}) {
        const auto w = st->to_write_call.summary();
        const auto d = st->to_delivery.summary();
        std::printf(
            "  delivery probe, %-9s (%lld): stamp->write call p50 %.0f p99 %.0f max %.0f us; "
            "stamp->delivered on the receive thread p50 %.0f p99 %.0f max %.0f us\n",
            name, static_cast<long long>(d.count), w.p50_us, w.p99_us, w.max_us, d.p50_us, d.p99_us,
            d.max_us);
      }
    }
    std::fflush(stdout);
    if (!c.keep_db) {
      std::filesystem::remove(c.db);
      std::filesystem::remove(c.db + "-wal");
      std::filesystem::remove(c.db + "-shm");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  g_self = std::filesystem::canonical("/proc/self/exe").string();
  g_cfg.db =
      (std::filesystem::temp_directory_path() / ("s2d_bench_dds_link_" + std::to_string(getpid()) + ".s2d"))
          .string();
  bool publisher = false;
  std::vector<char*> rest{argv[0]};
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) {
        std::fprintf(stderr, "bench_dds_link: %s needs a value\n", k.c_str());
        std::exit(2);
      }
      return argv[++a];
    };
    if (k == "--publisher")
      publisher = true;
    else if (k == "--duration-s")
      g_cfg.duration_s = std::stod(value());
    else if (k == "--domain")
      g_cfg.domain = std::stoi(value());
    else if (k == "--telemetry-hz")
      g_cfg.telemetry_hz = std::stod(value());
    else if (k == "--roi-hz")
      g_cfg.roi_hz = std::stod(value());
    else if (k == "--db")
      g_cfg.db = value();
    else if (k == "--keep-db")
      g_cfg.keep_db = true;
    else if (k == "--delivery-probe")
      g_cfg.delivery_probe = true;
    else if (k == "--keep-cpus-awake")
      g_cfg.keep_cpus_awake = true;
    else if (k == "--scheduling") {
      const std::string v = value();
      if (v != "realtime" && v != "normal") {
        std::fprintf(stderr, "bench_dds_link: --scheduling must be realtime or normal, not '%s'\n",
                     v.c_str());
        return 2;
      }
      g_cfg.realtime = v == "realtime";
    } else
      rest.push_back(argv[a]);
  }
  if (!(g_cfg.duration_s > 0 && g_cfg.duration_s <= 86400) ||
      !(g_cfg.telemetry_hz > 0 && g_cfg.telemetry_hz <= 10000) ||
      !(g_cfg.roi_hz > 0 && g_cfg.roi_hz <= 1000) || g_cfg.domain < 0 || g_cfg.domain > 232) {
    std::fprintf(stderr,
                 "bench_dds_link: --duration-s (0, 86400], --telemetry-hz (0, 10000], --roi-hz (0, 1000], "
                 "--domain 0..232\n");
    return 2;
  }
  if (publisher) return run_publisher(g_cfg);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RegisterBenchmark("BM_DdsLinkTelemetry500HzRoi30Hz", BM_DdsLinkTelemetry500HzRoi30Hz)
      ->Iterations(1)
      ->UseRealTime()
      ->Unit(benchmark::kSecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
