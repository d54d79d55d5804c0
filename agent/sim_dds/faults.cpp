#include "agent/sim_dds/faults.hpp"

namespace s2d::sim_dds {

bool is_dropped(const SimDdsOptions& o, SimTopic topic, double t_s) {
  for (const DropFault& d : o.drops)
    if (d.topic == topic && t_s >= d.start_s && t_s < d.start_s + d.duration_s) return true;
  return false;
}

bool is_frozen(const SimDdsOptions& o, SimTopic topic, double t_s) {
  for (const FreezeFault& f : o.freezes)
    if (f.topic == topic && t_s >= f.start_s) return true;
  return false;
}

bool ranges_are_nan(const SimDdsOptions& o, double t_s) {
  return o.nan_ranges_start_s >= 0 && t_s >= o.nan_ranges_start_s;
}

}  // namespace s2d::sim_dds
