#include "agent/sim/sim_trace.hpp"

#include <fmt/format.h>

#include <cmath>

namespace s2d::sim {

const char* to_string(SportMode mode) {
  switch (mode) {
    case SportMode::damping: return "damping";
    case SportMode::locked_stand: return "locked_stand";
    case SportMode::balance_stand: return "balance_stand";
    case SportMode::locomotion: return "locomotion";
    case SportMode::fallen: return "fallen";
  }
  return "?";
}

std::vector<TraceRow> run_script(const SimModel& m, const std::vector<ScriptRow>& script, const ScriptRun& run,
                                 std::vector<TrialEvent>* events) {
  SimState s = init_state(m, run.seed);
  std::vector<TraceRow> rows;
  const long n_steps = std::lround(run.duration_s / kStep_s);
  const long row_every = std::max(1L, std::lround(1.0 / (run.rate_hz * kStep_s)));
  const long resend_every = run.resend_hz > 0 ? std::max(1L, std::lround(1.0 / (run.resend_hz * kStep_s))) : 0;
  std::size_t next = 0;
  int active = -1;
  long active_since = 0;
  rows.push_back({s.sensors, truth(m, s), s.mode, s.stepping});
  for (long k = 1; k <= n_steps; ++k) {
    const double t = k * kStep_s;
    while (next < script.size() && script[next].t_s <= t + 1e-9) {
      active = static_cast<int>(next++);
      active_since = k;
      send_command(m, s, script[active].command);
    }
    if (active >= 0 && resend_every > 0 && script[active].command.kind == SportCommandKind::move &&
        (k - active_since) % resend_every == 0 && k != active_since) {
      send_command(m, s, script[active].command);
    }
    step(m, s, kStep_s);
    if (events) events->insert(events->end(), s.events.begin(), s.events.end());
    s.events.clear();
    if (k % row_every == 0) rows.push_back({s.sensors, truth(m, s), s.mode, s.stepping});
  }
  return rows;
}

void write_trace_csv(std::ostream& out, const std::vector<TraceRow>& rows) {
  out << "t_s,imu_pitch_deg,imu_roll_deg,imu_yaw_deg,gyro_x_rps,gyro_y_rps,gyro_z_rps,"
         "foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl,range_front_m,range_left_m,range_right_m,"
         "odom_x_m,odom_y_m,truth_x_m,truth_y_m,truth_z_m,truth_yaw_deg,truth_pitch_deg,truth_roll_deg,"
         "truth_vx_mps,truth_on_top,truth_contact,truth_penetration_m,truth_fall,truth_far_edge_m,"
         "truth_level_fr,truth_level_fl,truth_level_rr,truth_level_rl,mode,stepping\n";
  for (const auto& r : rows) {
    const auto& s = r.sensors;
    const auto& t = r.truth;
    out << fmt::format(
        "{:.3f},{:.3f},{:.3f},{:.3f},{:.4f},{:.4f},{:.4f},{:.2f},{:.2f},{:.2f},{:.2f},{:.3f},{:.3f},{:.3f},{:.4f},{:.4f},"
        "{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{:.4f},{},{:.4f},{},{},{},{},{},{}\n",
        t.t_s, rad_to_deg(s.imu_rpy_rad[1]), rad_to_deg(s.imu_rpy_rad[0]), rad_to_deg(s.imu_rpy_rad[2]), s.gyro_rps[0],
        s.gyro_rps[1], s.gyro_rps[2], s.foot_force[0], s.foot_force[1], s.foot_force[2], s.foot_force[3],
        s.range_front_m, s.range_left_m, s.range_right_m, s.odom_position_m[0], s.odom_position_m[1], t.x_m, t.y_m,
        t.z_m, t.yaw_deg, t.pitch_deg, t.roll_deg, t.vx_mps, int(t.on_top), int(t.contact), t.penetration_m,
        int(t.fall), t.far_edge_m, int(t.foot_level[0]), int(t.foot_level[1]), int(t.foot_level[2]),
        int(t.foot_level[3]), to_string(r.mode), r.stepping ? 1 : 0);
  }
}

}  // namespace s2d::sim
