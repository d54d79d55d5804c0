// s2d-agent: the robot-side agent. Drives a Go2 over DDS (--robot go2) or the in-process simulator
// (--robot sim); trial commands, events and streams on rt/s2d/... (README.md in this folder).
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>

#include "agent/agent_app/agent_server.hpp"
#include "agent/agent_app/bench_loop.hpp"
#include "agent/robot/sim/sim_backend.hpp"
#include "agent/trial/trial_options.hpp"
#include "shared/core/error.hpp"
#ifdef S2D_HAVE_GO2
#include "agent/robot/go2/go2_backend.hpp"
#endif

namespace {

std::atomic<bool> g_quit{false};
std::string g_iface_config;  // written for --iface, removed at exit
extern "C" void on_signal(int) {
  g_quit = true;
}

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Cli {
  std::string robot;
  int domain = 0;
  std::string iface;
  std::vector<std::string> params;
  double loop_rate_hz = 0;
  std::string camera;
  double camera_rate_hz = 15.0;
  std::string agent_id;
  std::string course_file, robot_file;
  double time_scale = 1.0;
  bool bench = false;
  double bench_seconds = 20.0;
  std::string bench_kind = "e2e";
  double lowstate_stale_ms = 100.0;
  double heartbeat_timeout_ms = 500.0;
};

// Writes a Cyclone configuration selecting one network interface and points CYCLONEDDS_URI at it.
void select_interface(const std::string& iface) {
  if (!std::regex_match(iface, std::regex("[A-Za-z0-9_.:-]{1,15}")))
    throw UsageError(fmt::format("--iface '{}': not a network interface name", iface));
  if (!std::filesystem::exists("/sys/class/net/" + iface))
    throw UsageError(fmt::format("--iface {}: no such network interface (see `ip link`)", iface));
  const auto path =
      std::filesystem::temp_directory_path() / fmt::format("s2d-agent-cyclone-{}.xml", getpid());
  std::ofstream out(path);
  out << "<CycloneDDS xmlns=\"https://cdds.io/config\"><Domain Id=\"any\"><General><Interfaces>"
      << "<NetworkInterface name=\"" << iface << "\" priority=\"default\" multicast=\"default\"/>"
      << "</Interfaces></General></Domain></CycloneDDS>\n";
  if (!out) throw UsageError(fmt::format("--iface {}: cannot write {}", iface, path.string()));
  setenv("CYCLONEDDS_URI", ("file://" + path.string()).c_str(), 1);
  g_iface_config = path.string();
  std::atexit([] { std::filesystem::remove(g_iface_config); });
}

void require_file(const char* opt, const std::string& f) {
  std::error_code ec;
  if (!f.empty() && !std::filesystem::is_regular_file(f, ec))
    throw UsageError(fmt::format("{} {}: no such file", opt, f));
}

int run(Cli& c, const CLI::App& app) {
  if (c.domain < 0 || c.domain > 232)
    throw UsageError(fmt::format("--domain {}: use 0..232 (0 on a real Go2)", c.domain));
  if (app.count("--loop-rate-hz") && !(c.loop_rate_hz >= 0.5 && c.loop_rate_hz <= 1000))
    throw UsageError(fmt::format("--loop-rate-hz {} is outside [0.5, 1000]", c.loop_rate_hz));
  if (!(c.time_scale > 0 && c.time_scale <= 100))
    throw UsageError(fmt::format("--time-scale {} is outside (0, 100]", c.time_scale));
  if (!(c.camera_rate_hz > 0 && c.camera_rate_hz <= 120))
    throw UsageError(fmt::format("--camera-rate-hz {} is outside (0, 120]", c.camera_rate_hz));
  if (!(c.bench_seconds >= 1 && c.bench_seconds <= 3600))
    throw UsageError(fmt::format("--bench-seconds {} is outside [1, 3600]", c.bench_seconds));
  if (!(c.lowstate_stale_ms >= 10 && c.lowstate_stale_ms <= 5000))
    throw UsageError(fmt::format("--lowstate-stale-ms {} is outside [10, 5000]", c.lowstate_stale_ms));
  if (!(c.heartbeat_timeout_ms >= 100 && c.heartbeat_timeout_ms <= 10000))
    throw UsageError(
        fmt::format("--heartbeat-timeout-ms {} is outside [100, 10000]", c.heartbeat_timeout_ms));
  for (const auto& f : c.params) require_file("--params", f);
  require_file("--course-file", c.course_file);
  require_file("--robot-file", c.robot_file);
  if (c.bench && c.robot != "sim") throw UsageError("--bench-loop needs --robot sim");
  if (c.robot == "sim" && !c.camera.empty()) throw UsageError("--camera applies to --robot go2 only");
  if (!c.iface.empty()) select_interface(c.iface);

  s2d::agent::AgentOptions o;
  o.agent_id = c.agent_id.empty() ? fmt::format("s2d-agent-{}", getpid()) : c.agent_id;
  o.domain = c.domain;
  o.safety.lowstate_stale_s = c.lowstate_stale_ms * 1e-3;
  o.safety.heartbeat_timeout_s = c.heartbeat_timeout_ms * 1e-3;
  o.trial_defaults.param_files = c.params;
  if (app.count("--loop-rate-hz")) o.trial_defaults.loop_rate_hz = c.loop_rate_hz;
  o.trial_defaults.course_file = c.course_file;
  o.trial_defaults.robot_file = c.robot_file;
  // The idle status shows the rate a trial would get by default.
  o.loop_rate_target_hz =
      o.trial_defaults.loop_rate_hz
          ? *o.trial_defaults.loop_rate_hz
          : s2d::nav::load_nav_params(s2d::nav::default_params_file(), c.params).loop.rate_hz;
  std::unique_ptr<s2d::robot::RobotBackend> backend;
  if (c.robot == "sim") {
    s2d::robot::SimBackendOptions so;
    so.course_file = c.course_file;
    so.robot_file = c.robot_file;
    so.time_scale = c.time_scale;
    backend = std::make_unique<s2d::robot::SimBackend>(so);
  } else {
#ifdef S2D_HAVE_GO2
    s2d::robot::Go2BackendOptions go;
    go.domain = c.domain;
    go.camera = c.camera;
    go.camera_rate_hz = c.camera_rate_hz;
    backend = s2d::robot::make_go2_backend(go);
#else
    throw UsageError("--robot go2: this build has no Go2 backend (shared/go2 was not available)");
#endif
  }

  if (c.bench) {
    s2d::dds::Participant pp(c.domain);
    s2d::agent::AgentWriters w(pp);
    s2d::agent::DdsSink sink(w);
    s2d::agent::BenchLoopOptions bo;
    bo.seconds = c.bench_seconds;
    bo.kind = s2d::trial::trial_kind(c.bench_kind);
    bo.rate_hz = app.count("--loop-rate-hz") ? c.loop_rate_hz : 500.0;
    return s2d::agent::run_bench_loop(*backend, sink, o.trial_defaults, bo);
  }

  s2d::agent::AgentServer server(o, *backend);
  std::cerr << fmt::format("s2d-agent {}: backend {}, domain {}, waiting for trial commands\n", o.agent_id,
                           backend->name(), c.domain);
  while (!g_quit) server.poll(10);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Cli c;
  CLI::App app{"s2d-agent: the robot-side agent (navigation stack, real-time loop, safety supervisor)"};
  app.add_option("--robot", c.robot, "Robot backend: go2 (DDS, Unitree topics) | sim (in-process simulator)")
      ->required()
      ->check(CLI::IsMember({"go2", "sim"}));
  app.add_option("--domain", c.domain, "DDS domain id (0 on a real Go2)");
  app.add_option("--iface", c.iface,
                 "Network interface for DDS (writes a Cyclone config; else CYCLONEDDS_URI)");
  app.add_option("--params", c.params,
                 "Parameter override file (JSON, repeatable; after assets/params.json)");
  app.add_option("--loop-rate-hz", c.loop_rate_hz,
                 "Control-loop rate, Hz (default: loop.rate_hz of the parameters)");
  app.add_option("--camera", c.camera,
                 "go2: camera DEVICE or GStreamer PIPELINE via OpenCV (default: videohub API 1001)");
  app.add_option("--camera-rate-hz", c.camera_rate_hz, "go2: camera frames requested per second");
  app.add_option("--agent-id", c.agent_id, "Name in the status (default s2d-agent-<pid>)");
  app.add_option("--course-file", c.course_file, "Course description (default: assets/course.json)");
  app.add_option("--robot-file", c.robot_file,
                 "Robot description for the simulator (default: assets/robot.json)");
  app.add_option("--time-scale", c.time_scale, "sim: simulated seconds per real second");
  app.add_option("--lowstate-stale-ms", c.lowstate_stale_ms,
                 "Abort a trial when rt/lowstate is silent this long (default 100; raise only on an "
                 "overloaded test host)");
  app.add_option("--heartbeat-timeout-ms", c.heartbeat_timeout_ms,
                 "Stop a trial when the commanding console is silent this long (default 500)");
  app.add_flag("--bench-loop", c.bench,
               "Benchmark: run one trial at --loop-rate-hz (default 500) and print loop timing");
  app.add_option("--bench-seconds", c.bench_seconds, "Benchmark duration, s");
  app.add_option("--bench-kind", c.bench_kind, "Benchmark trial kind")
      ->check(CLI::IsMember({"e2e", "line", "corridor"}));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    return run(c, app);
  } catch (const UsageError& e) {
    std::cerr << "s2d-agent: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "s2d-agent: " << e.what() << "\n";
    return 1;
  }
}
