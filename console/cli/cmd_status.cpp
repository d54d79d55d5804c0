// `s2d status`: the agent's status on a DDS domain (version, backend, lease holder, trial, loop rate,
// sensor ages). Exit 5 if no agent answered in time.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>

#include "console/cli/cli_util.hpp"
#include "console/dds/agent_status.hpp"
#include "shared/dds/dds.hpp"

namespace s2d::cli {
namespace {

constexpr int kExitNoAnswer = 5;

struct StatusArgs {
  int domain = -1;
  bool json = false;
  double timeout_s = 3;
};

std::string age(double s) {
  return s < 0 ? "never" : fmt::format("{:.3f} s", s);
}

int status(const StatusArgs& a) {
  require_range("--domain", a.domain, 0, 232);
  require_range("--timeout-s", a.timeout_s, 0.1, 3600);
  dds::Participant pp(a.domain);
  const auto s = console::read_agent_status(
      pp, std::chrono::milliseconds(static_cast<std::int64_t>(a.timeout_s * 1000)));
  if (!s) {
    std::fprintf(stderr, "s2d: no agent status on domain %d within %g s\n", a.domain, a.timeout_s);
    return kExitNoAnswer;
  }
  if (a.json) {
    std::printf("%s\n", console::to_json(*s).c_str());
    return kExitOk;
  }
  const double status_age_s = static_cast<double>(dds::wall_clock_ns() - s->stamp_ns) * 1e-9;
  std::printf("agent %s (s2d %s), robot backend %s, status %.1f s old\n", s->agent_id.c_str(),
              s->version.c_str(), s->robot_backend.c_str(), status_age_s);
  std::printf("lease: %s; e-stop %s\n", s->lease_holder.empty() ? "free" : s->lease_holder.c_str(),
              s->estop_latched ? "LATCHED" : "clear");
  if (s->trial_uid != 0)
    std::printf("trial %llu (%s), upper state %d\n", static_cast<unsigned long long>(s->trial_uid),
                s->trial_kind.c_str(), s->upper_state);
  else
    std::printf("idle\n");
  std::printf("loop: target %.1f Hz, measured %.1f Hz, worst period %.4f s\n", s->loop_rate_target_hz,
              s->loop_rate_measured_hz, s->loop_period_max_s);
  std::printf("sensor ages: lowstate %s, sportstate %s, range %s, camera %s\n",
              age(s->lowstate_age_s).c_str(), age(s->sportstate_age_s).c_str(), age(s->range_age_s).c_str(),
              age(s->camera_age_s).c_str());
  std::printf("hostile samples %u, telemetry published %u\n", s->hostile_samples, s->telemetry_published);
  return kExitOk;
}

const CommandRegistration reg(62, [](CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<StatusArgs>();
  auto* c = app.add_subcommand("status", "Print the agent's status on a DDS domain");
  c->add_option("--domain", a->domain, "DDS domain id, 0..232 (0 = a real Go2)")->required();
  c->add_flag("--json", a->json, "One JSON object");
  c->add_option("--timeout-s", a->timeout_s, "Wait this long for the agent's status (default 3)");
  c->footer("Exit codes: 0 status printed, 2 bad usage, 5 no agent status in time.");
  c->callback([a, &result] { result.exit_code = status(*a); });
});

}  // namespace
}  // namespace s2d::cli
