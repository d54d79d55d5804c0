// s2d-sim: the simulated Go2 impersonating a real one on DDS (see sim_node.hpp). Exit codes: 0 done,
// 2 bad command line, 1 runtime failure.
#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>

#include "agent/sim_dds/sim_node.hpp"
#include "agent/sim_dds/sim_options.hpp"
#include "shared/core/error.hpp"

namespace {
std::atomic<bool> g_stop{false};
void on_signal(int) {
  g_stop.store(true);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace s2d::sim_dds;
  SimDdsOptions o;
  try {
    o = parse_sim_dds_options(argc, argv);
  } catch (const HelpRequested&) {
    return 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "s2d-sim: %s\n", e.what());
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  try {
    const SimRunStats st = run_sim_dds(o, g_stop);
    std::fprintf(
        stderr,
        "s2d-sim: %.3f s simulated in %.3f s; published lowstate %llu, sportmodestate %llu, range_info %llu, "
        "truth %llu; sport requests %llu (%llu rejected), video requests %llu, resyncs %llu\n",
        st.sim_t_s, st.wall_s, static_cast<unsigned long long>(st.lowstate),
        static_cast<unsigned long long>(st.sportmodestate), static_cast<unsigned long long>(st.range_info),
        static_cast<unsigned long long>(st.truth), static_cast<unsigned long long>(st.sport_requests),
        static_cast<unsigned long long>(st.sport_rejected),
        static_cast<unsigned long long>(st.video_requests), static_cast<unsigned long long>(st.late_resyncs));
  } catch (const s2d::ConfigError& e) {
    // A course or robot file that does not validate is a bad input, like a bad flag.
    std::fprintf(stderr, "s2d-sim: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "s2d-sim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
