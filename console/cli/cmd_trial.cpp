// `s2d trial start|estop|clear`: commands the agent over DDS as the console does — holding the lease
// with heartbeats while a trial runs. `start --wait` prints the finished event's JSON (the keys of
// `s2d run --json`).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "agent/trial/trial_options.hpp"
#include "console/cli/cli_util.hpp"
#include "console/dds/stop_signal.hpp"
#include "console/dds/trial_client.hpp"
#include "console/dds/trial_request.hpp"
#include "shared/dds/dds.hpp"

namespace s2d::cli {
namespace {

// Exit codes of `s2d trial` beyond the shared ones (0 ok, 1 failed outcome, 2 usage).
constexpr int kExitRejected = 3;     // the agent refused the command (reason on stderr)
constexpr int kExitAborted = 4;      // the trial ended aborted (stale sensor, heartbeat, stop, e-stop)
constexpr int kExitNoAnswer = 5;     // no agent answered, or the trial's end did not come in time
constexpr int kExitAgentLost = 6;    // the agent went silent mid-trial (no status or event for 5 s)
constexpr double kAgentLostS = 5.0;  // the agent's status comes at ~2 Hz

const char* kExitHelp =
    "Exit codes: 0 finished with success (or command acknowledged), 1 finished without success, "
    "2 bad usage, 3 rejected by the agent, 4 aborted, 5 no answer in time (no agent, or no end event), "
    "6 the agent went silent mid-trial.";

struct TrialArgs {
  int domain = -1;
  std::string console_id;
  double agent_timeout_s = 10;
  double timeout_s = 0;  // 0 = the kind's default duration + 30 s
  bool wait = false;
  trial::TrialOptions trial;
  double max_duration_s = 0;
};

std::string default_console_id() {
  char host[64] = "host";
  gethostname(host, sizeof host - 1);
  return fmt::format("s2d-cli-{}-{}", host, getpid()).substr(0, 63);
}

std::chrono::milliseconds ms(double s) {
  return std::chrono::milliseconds(static_cast<std::int64_t>(s * 1000.0));
}

void validate_common(TrialArgs& a) {
  require_range("--domain", a.domain, 0, 232);
  require_range("--agent-timeout-s", a.agent_timeout_s, 0.1, 3600);
  if (a.console_id.empty()) a.console_id = default_console_id();
  if (a.console_id.size() > 63)
    throw UsageError(fmt::format("--console-id '{}' is longer than 63 characters", a.console_id));
}

// Validates the options here, with the same rules as `s2d run`, and builds the start command.
console::TrialRequest build_request(TrialArgs& a) {
  auto& t = a.trial;
  if (t.rate_hz) require_range("--rate", *t.rate_hz, 0.5, 1000.0);
  if (t.speed_mps) require_range("--speed", *t.speed_mps, 0.01, 3.8);
  if (t.margin_deg) require_range("--margin", *t.margin_deg, 0.1, 89.0);
  if (a.max_duration_s != 0) require_range("--max-duration", a.max_duration_s, 0.1, 600.0);
  for (const auto& f : t.param_files) require_readable_file("--params", f);
  (void)trial::resolve_params(t);  // every value and setting checked against the parameter model
  console::TrialRequest r;
  r.kind = t.kind;
  r.seed = t.seed;
  r.cadence = t.cadence;
  r.rate_hz = t.rate_hz;
  r.speed_mps = t.speed_mps;
  r.margin_deg = t.margin_deg;
  r.maneuver = t.maneuver;
  for (const auto& f : t.param_files) {
    auto s = console::settings_from_params_file(f);
    r.settings.insert(r.settings.end(), s.begin(), s.end());
  }
  r.settings.insert(r.settings.end(), t.settings.begin(), t.settings.end());
  if (a.max_duration_s > 0) r.max_duration_s = a.max_duration_s;
  return r;
}

int outcome_code(const console::AgentEvent& end) {
  if (end.kind == "aborted") return kExitAborted;
  const auto j = nlohmann::json::parse(end.json, nullptr, false);
  const bool success =
      j.is_object() && j.contains("success") && j["success"].is_boolean() && j["success"].get<bool>();
  return success ? kExitOk : kExitFailure;
}

// The exit code: by outcome with --wait, else whether the agent accepted and ended the trial.
int start(TrialArgs& a) {
  validate_common(a);
  const console::TrialRequest req = build_request(a);
  if (a.timeout_s != 0) require_range("--timeout-s", a.timeout_s, 0.1, 86400);
  const double end_timeout_s =
      a.timeout_s > 0
          ? a.timeout_s
          : (req.max_duration_s ? *req.max_duration_s : trial::default_max_duration_s(req.kind)) + 30.0;
  console::install_stop_signals();
  dds::Participant pp(a.domain);
  console::TrialClient client(pp, a.console_id);
  if (!client.wait_for_agent(ms(a.agent_timeout_s))) {
    std::fprintf(stderr, "s2d: no agent on domain %d answered within %g s\n", a.domain, a.agent_timeout_s);
    return kExitNoAnswer;
  }
  const auto seq = client.send("start", console::start_config_json(req));
  const auto answer = client.wait_answer(seq, {"accepted", "rejected"}, ms(a.agent_timeout_s));
  if (!answer) {
    std::fprintf(stderr, "s2d: the agent did not answer the start command within %g s\n", a.agent_timeout_s);
    return kExitNoAnswer;
  }
  if (answer->kind == "rejected") {
    std::fprintf(stderr, "s2d: trial rejected: %s\n", answer->detail.c_str());
    return kExitRejected;
  }
  if (!a.wait) {
    std::printf("trial %llu accepted: %s\n", static_cast<unsigned long long>(answer->trial_uid),
                answer->detail.c_str());
    std::fflush(stdout);
  }
  // Hold the lease (heartbeats) until the trial ends; Ctrl-C sends stop.
  const auto until = std::chrono::steady_clock::now() + ms(end_timeout_s);
  std::optional<console::AgentEvent> end;
  bool stop_sent = false;
  while (!end && std::chrono::steady_clock::now() < until) {
    end = client.wait_trial_end(answer->trial_uid, std::chrono::milliseconds(100));
    if (!end && client.seconds_since_agent_heard() > kAgentLostS) {
      std::fprintf(stderr, "s2d: the agent went silent during trial %llu (no status or event for %g s)\n",
                   static_cast<unsigned long long>(answer->trial_uid), kAgentLostS);
      return kExitAgentLost;
    }
    if (!end && !stop_sent && console::stop_requested()) {
      client.send("stop");
      stop_sent = true;
    }
  }
  if (!end) {
    std::fprintf(stderr, "s2d: trial %llu did not end within %g s\n",
                 static_cast<unsigned long long>(answer->trial_uid), end_timeout_s);
    return kExitNoAnswer;
  }
  if (a.wait) {
    std::cout << end->json << "\n";
    if (end->kind == "aborted") std::fprintf(stderr, "s2d: trial aborted: %s\n", end->detail.c_str());
    return outcome_code(*end);
  }
  std::printf("trial %llu %s: %s\n", static_cast<unsigned long long>(end->trial_uid), end->kind.c_str(),
              end->detail.c_str());
  return kExitOk;
}

// estop / clear: send, print the agent's answer.
int simple_command(TrialArgs& a, const std::string& kind) {
  validate_common(a);
  if (a.timeout_s != 0) require_range("--timeout-s", a.timeout_s, 0.1, 3600);
  dds::Participant pp(a.domain);
  console::TrialClient client(pp, a.console_id);
  const double t = a.timeout_s > 0 ? a.timeout_s : a.agent_timeout_s;
  if (!client.wait_for_agent(ms(t))) {
    std::fprintf(stderr, "s2d: no agent on domain %d answered within %g s\n", a.domain, t);
    return kExitNoAnswer;
  }
  const auto seq = client.send(kind);
  const auto answer = client.wait_answer(seq, {}, ms(t));
  if (!answer) {
    std::fprintf(stderr, "s2d: the agent did not answer '%s' within %g s\n", kind.c_str(), t);
    return kExitNoAnswer;
  }
  std::printf("%s: %s\n", answer->kind.c_str(), answer->detail.c_str());
  return answer->kind == "rejected" ? kExitRejected : kExitOk;
}

void add_common(CLI::App* c, TrialArgs& a) {
  c->add_option("--domain", a.domain, "DDS domain id, 0..232 (0 = a real Go2)")->required();
  c->add_option("--console-id", a.console_id, "who this console is to the agent (default s2d-cli-HOST-PID)");
  c->add_option("--agent-timeout-s", a.agent_timeout_s,
                "how long to wait for the agent to answer (default 10)");
  c->footer(kExitHelp);
}

const CommandRegistration reg(61, [](CLI::App& app, CommandResult& result) {
  auto a = std::make_shared<TrialArgs>();
  auto* trial = app.add_subcommand("trial", "Command the agent over DDS: start a trial, e-stop, clear");
  trial->require_subcommand(1);

  auto* s = trial->add_subcommand("start", "Start a trial on the agent and hold the lease until it ends");
  add_common(s, *a);
  auto& t = a->trial;
  s->add_option_function<std::string>(
       "--kind", [&t](const std::string& k) { t.kind = trial::trial_kind(k); },
       "Trial kind: e2e | line | corridor | stair")
      ->required()
      ->check(CLI::IsMember(trial::trial_kinds()));
  s->add_option("--seed", t.seed, "Trial seed (default 1)");
  s->add_option("--cadence", t.cadence, "Stair climb cadence: settle | continuous")
      ->check(CLI::IsMember({"settle", "continuous"}));
  s->add_option("--rate", t.rate_hz, "Imposed control-loop rate, Hz");
  s->add_option("--speed", t.speed_mps, "Stair climb speed VX_UP, m/s");
  s->add_option("--margin", t.margin_deg, "Stair recovery margin PITCH_RECOVERY, deg");
  s->add_option("--maneuver", t.maneuver, "Corridor maneuver: split | inplace")
      ->check(CLI::IsMember({"split", "inplace"}));
  s->add_option("--params", t.param_files, "Parameter override file (JSON, repeatable; sent as settings)");
  s->add_option("--set", t.settings, "Parameter override section.key=value (repeatable)");
  s->add_option("--max-duration", a->max_duration_s,
                "Stop the trial after this many seconds (agent default per kind)");
  s->add_flag("--wait", a->wait,
              "Print the finished event's JSON (keys of `s2d run --json`); exit by outcome. Without it: "
              "one line when accepted and one when it ends (the lease is held either way)");
  s->add_option("--timeout-s", a->timeout_s,
                "Give up waiting for the end after this long (default: duration + 30 s)");
  s->callback([a, &result] { result.exit_code = start(*a); });

  auto* e =
      trial->add_subcommand("estop", "E-stop: the robot stops at once and the latch holds until cleared");
  add_common(e, *a);
  e->add_option("--timeout-s", a->timeout_s,
                "Wait this long for the agent's answer (default: --agent-timeout-s)");
  e->callback([a, &result] { result.exit_code = simple_command(*a, "estop"); });

  auto* c = trial->add_subcommand("clear", "Clear a latched e-stop");
  add_common(c, *a);
  c->add_option("--timeout-s", a->timeout_s,
                "Wait this long for the agent's answer (default: --agent-timeout-s)");
  c->callback([a, &result] { result.exit_code = simple_command(*a, "clear"); });
  trial->footer(kExitHelp);
});

}  // namespace
}  // namespace s2d::cli
