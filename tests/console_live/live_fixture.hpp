// The live console's tests: s2d-sim (the Go2 on DDS) and s2d-agent --robot go2 as child processes on a
// domain of their own, and a few helpers. Domain ids 180-199 belong to tests/console_live.
#pragma once
#include <chrono>
#include <string>

#include "console/dds/trial_client.hpp"
#include "tests/dds_record/child_process.hpp"
#include "tests/dds_record/test_util.hpp"

namespace s2d::test {

inline std::string bin(const std::string& name) { return std::string(S2D_BINARY_DIR) + "/bin/" + name; }

// The simulated Go2 serving the stair course and the agent driving it; ready once the agent's status,
// seen through `watcher`, shows a fresh lowstate stream.
struct SimAndAgent {
  SimAndAgent(int domain, int seed)
      : sim({bin("s2d-sim"), "--domain", std::to_string(domain), "--course", "stair", "--seed", std::to_string(seed)},
            {}, false),
        agent({bin("s2d-agent"), "--robot", "go2", "--domain", std::to_string(domain), "--agent-id", "agent-live"},
              {}, false) {}
  bool ready(const console::TrialClient& watcher) {
    return wait_until(
        [&] {
          const auto s = watcher.latest_status();
          return s && s->lowstate_age_s >= 0 && s->lowstate_age_s < 0.5;
        },
        std::chrono::seconds(25));
  }
  ChildProcess sim;
  ChildProcess agent;
};

}  // namespace s2d::test
