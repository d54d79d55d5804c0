#include "agent/trial/trace_csv.hpp"

#include <fmt/format.h>

namespace s2d::trial {

void write_trial_trace_csv(std::ostream& out, const TrialRecord& r) {
  out << "t_s,upper_state,sub_state,imu_pitch_deg,imu_roll_deg,imu_yaw_deg,gyro_x_rps,gyro_y_rps,gyro_z_rps,"
         "foot_force_fr,foot_force_fl,foot_force_rr,foot_force_rl,range_front_m,range_left_m,range_right_m,"
         "odom_x_m,odom_y_m,cmd_vx_mps,cmd_vy_mps,cmd_vyaw_rps,loop_period_s,line_offset,line_slope,line_valid,"
         "stair_min_pitch_deg,stair_margin_deg,stair_peak_events,"
         "truth_x_m,truth_y_m,truth_z_m,truth_yaw_deg,truth_pitch_deg,truth_roll_deg,truth_vx_mps,truth_level_fr,"
         "truth_level_fl,truth_level_rr,truth_level_rl,truth_on_top,truth_contact,truth_penetration_m,truth_fall,"
         "truth_far_edge_m\n";
  for (std::size_t i = 0; i < r.telemetry.size(); ++i) {
    const auto& s = r.telemetry[i];
    const auto& g = r.truth[i];
    out << fmt::format(
        "{:.4f},{},{},{:.3f},{:.3f},{:.3f},{:.4f},{:.4f},{:.4f},{:.2f},{:.2f},{:.2f},{:.2f},{:.3f},{:.3f},{:.3f},{:.4f},"
        "{:.4f},{:.3f},{:.3f},{:.3f},{:.4f},{:.4f},{:.4f},{},{:.3f},{:.3f},{},"
        "{:.4f},{:.4f},{:.4f},{:.3f},{:.3f},{:.3f},{:.3f},{},{},{},{},{},{},{:.4f},{},{:.4f}\n",
        s.t_s, to_string(s.upper_state), int(s.sub_state), s.imu_pitch_deg, s.imu_roll_deg, s.imu_yaw_deg, s.gyro_x_rps,
        s.gyro_y_rps, s.gyro_z_rps, s.foot_force[0], s.foot_force[1], s.foot_force[2], s.foot_force[3],
        s.range_front_m, s.range_left_m, s.range_right_m, s.odom_x_m, s.odom_y_m, s.cmd_vx_mps, s.cmd_vy_mps,
        s.cmd_vyaw_rps, s.loop_period_s, s.line_offset_m, s.line_slope, int(s.line_valid), s.stair_min_pitch_deg,
        s.stair_margin_deg, int(s.stair_peak_events), g.x_m, g.y_m, g.z_m, g.yaw_deg, g.pitch_deg, g.roll_deg,
        g.vx_mps, int(g.foot_level[0]), int(g.foot_level[1]), int(g.foot_level[2]), int(g.foot_level[3]),
        int(g.on_top), int(g.contact), g.penetration_m, int(g.fall), g.far_edge_m);
  }
}

}  // namespace s2d::trial
