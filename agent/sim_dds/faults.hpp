// The fault schedule as queries on simulated time: is a topic silent, frozen, are ranges NaN.
#pragma once
#include "agent/sim_dds/sim_options.hpp"

namespace s2d::sim_dds {

bool is_dropped(const SimDdsOptions& o, SimTopic topic, double t_s);
// Frozen from the earliest freeze of that topic at or before t_s.
bool is_frozen(const SimDdsOptions& o, SimTopic topic, double t_s);
bool ranges_are_nan(const SimDdsOptions& o, double t_s);

}  // namespace s2d::sim_dds
