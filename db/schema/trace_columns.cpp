#include "db/schema/trace_columns.hpp"

namespace s2d::db {
namespace {

using T = TelemetrySample;
using G = TruthSample;

#define S2D_TIME(S, field)                                                                                  \
  {                                                                                                         \
#field, ColumnType::time_s, 0, 0, [](const S& s) { return s.field; },                                   \
                                                                       [](S & s, double v) { s.field = v; } \
  }
#define S2D_REAL(S, field)                                                                                   \
  {                                                                                                          \
#field, ColumnType::real, 0, 0,                                                                          \
        [](const S& s) { return double(s.field); }, [](S & s, double v) { s.field = static_cast<float>(v); } \
  }
#define S2D_INT(S, field, lo, hi)                                                                            \
  {                                                                                                          \
#field, ColumnType::integer, lo, hi,                                                                     \
        [](const S&                                                                                          \
               s) { return double(s.field); }, [](S & s,                                                     \
                                                  double v) { s.field = static_cast<decltype(s.field)>(v); } \
  }
#define S2D_ARRAY(S, name, array, i, type, lo, hi)                                         \
  {                                                                                        \
    name, ColumnType::type, lo, hi, [](const S& s) { return double(s.array[i]); },         \
        [](S& s, double v) { s.array[i] = static_cast<decltype(s.array)::value_type>(v); } \
  }

const TraceColumn<T> kTelemetry[] = {
    S2D_TIME(T, t_s),
    {"upper_state", ColumnType::upper_state, 0, 6, [](const T& s) { return double(s.upper_state); },
     [](T& s, double v) { s.upper_state = static_cast<UpperState>(v); }},
    S2D_INT(T, sub_state, 0, 255),
    S2D_REAL(T, imu_pitch_deg),
    S2D_REAL(T, imu_roll_deg),
    S2D_REAL(T, imu_yaw_deg),
    S2D_REAL(T, gyro_x_rps),
    S2D_REAL(T, gyro_y_rps),
    S2D_REAL(T, gyro_z_rps),
    S2D_ARRAY(T, "foot_force_fr", foot_force, kFR, real, 0, 0),
    S2D_ARRAY(T, "foot_force_fl", foot_force, kFL, real, 0, 0),
    S2D_ARRAY(T, "foot_force_rr", foot_force, kRR, real, 0, 0),
    S2D_ARRAY(T, "foot_force_rl", foot_force, kRL, real, 0, 0),
    S2D_REAL(T, range_front_m),
    S2D_REAL(T, range_left_m),
    S2D_REAL(T, range_right_m),
    S2D_REAL(T, odom_x_m),
    S2D_REAL(T, odom_y_m),
    S2D_REAL(T, cmd_vx_mps),
    S2D_REAL(T, cmd_vy_mps),
    S2D_REAL(T, cmd_vyaw_rps),
    S2D_REAL(T, loop_period_s),
    S2D_REAL(T, line_offset_m),
    S2D_REAL(T, line_slope),
    S2D_INT(T, line_valid, 0, 1),
    S2D_REAL(T, stair_min_pitch_deg),
    S2D_REAL(T, stair_margin_deg),
    S2D_INT(T, stair_peak_events, 0, 255),
};

const TraceColumn<G> kTruth[] = {
    S2D_TIME(G, t_s),
    S2D_REAL(G, x_m),
    S2D_REAL(G, y_m),
    S2D_REAL(G, z_m),
    S2D_REAL(G, yaw_deg),
    S2D_REAL(G, pitch_deg),
    S2D_REAL(G, roll_deg),
    S2D_REAL(G, vx_mps),
    S2D_ARRAY(G, "foot_level_fr", foot_level, kFR, integer, -1, 2),
    S2D_ARRAY(G, "foot_level_fl", foot_level, kFL, integer, -1, 2),
    S2D_ARRAY(G, "foot_level_rr", foot_level, kRR, integer, -1, 2),
    S2D_ARRAY(G, "foot_level_rl", foot_level, kRL, integer, -1, 2),
    S2D_INT(G, on_top, 0, 1),
    S2D_INT(G, contact, 0, 1),
    S2D_REAL(G, penetration_m),
    S2D_INT(G, fall, 0, 1),
    S2D_REAL(G, far_edge_m),
    S2D_ARRAY(G, "foot_x_fr_m", foot_x_m, kFR, real, 0, 0),
    S2D_ARRAY(G, "foot_x_fl_m", foot_x_m, kFL, real, 0, 0),
    S2D_ARRAY(G, "foot_x_rr_m", foot_x_m, kRR, real, 0, 0),
    S2D_ARRAY(G, "foot_x_rl_m", foot_x_m, kRL, real, 0, 0),
    S2D_ARRAY(G, "foot_y_fr_m", foot_y_m, kFR, real, 0, 0),
    S2D_ARRAY(G, "foot_y_fl_m", foot_y_m, kFL, real, 0, 0),
    S2D_ARRAY(G, "foot_y_rr_m", foot_y_m, kRR, real, 0, 0),
    S2D_ARRAY(G, "foot_y_rl_m", foot_y_m, kRL, real, 0, 0),
    S2D_ARRAY(G, "foot_z_fr_m", foot_z_m, kFR, real, 0, 0),
    S2D_ARRAY(G, "foot_z_fl_m", foot_z_m, kFL, real, 0, 0),
    S2D_ARRAY(G, "foot_z_rr_m", foot_z_m, kRR, real, 0, 0),
    S2D_ARRAY(G, "foot_z_rl_m", foot_z_m, kRL, real, 0, 0),
};

#undef S2D_TIME
#undef S2D_REAL
#undef S2D_INT
#undef S2D_ARRAY

}  // namespace

std::span<const TraceColumn<TelemetrySample>> telemetry_columns() {
  return kTelemetry;
}
std::span<const TraceColumn<TruthSample>> truth_columns() {
  return kTruth;
}

bool truth_column_optional(std::string_view name) {
  return name.starts_with("foot_x_") || name.starts_with("foot_y_") || name.starts_with("foot_z_");
}

bool telemetry_column_required(std::string_view name) {
  return name == "t_s" || name == "imu_pitch_deg" || name == "foot_force_fr" || name == "foot_force_fl" ||
         name == "foot_force_rr" || name == "foot_force_rl";
}

}  // namespace s2d::db
