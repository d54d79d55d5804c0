#include "tests/sim/sim_fixtures.hpp"

#include <cmath>

namespace s2d::test {

std::string assets(const std::string& file) { return std::string(S2D_ASSETS_DIR) + "/" + file; }

sim::SimModel model(const std::string& course) {
  return sim::load_sim_model(assets("course.json"), course, assets("robot.json"));
}

sim::SimModel model_at(const std::string& course, Vec2 position_m, double yaw_deg) {
  sim::SimModel m = model(course);
  m.course.start.pose.position_m = position_m;
  m.course.start.pose.yaw_rad = deg_to_rad(yaw_deg);
  m.course.start.jitter_lateral_m = 0.0;
  m.course.start.jitter_heading_rad = 0.0;
  return m;
}

void run_for(const sim::SimModel& m, sim::SimState& s, double seconds, const SportCommand& c,
             const std::function<void(const sim::SimState&)>& each) {
  const long n = std::lround(seconds / sim::kStep_s);
  for (long k = 0; k < n; ++k) {
    if (k % 50 == 0 && (c.kind == SportCommandKind::move || k == 0)) sim::send_command(m, s, c);
    sim::step(m, s, sim::kStep_s);
    if (each) each(s);
  }
}

SportCommand move(double vx, double vyaw) { return {SportCommandKind::move, vx, 0.0, vyaw}; }
SportCommand stop() { return {SportCommandKind::stop_move, 0.0, 0.0, 0.0}; }

}  // namespace s2d::test
