#include "db/store/records.hpp"

namespace s2d::db {

const char* to_string(TrialStatus s) {
  switch (s) {
    case TrialStatus::running:
      return "running";
    case TrialStatus::finished:
      return "finished";
    case TrialStatus::aborted:
      return "aborted";
    case TrialStatus::interrupted:
      return "interrupted";
  }
  return "?";
}

std::optional<TrialStatus> parse_trial_status(std::string_view s) {
  for (auto v :
       {TrialStatus::running, TrialStatus::finished, TrialStatus::aborted, TrialStatus::interrupted}) {
    if (s == to_string(v)) return v;
  }
  return std::nullopt;
}

const char* to_string(TrialOrigin o) {
  return o == TrialOrigin::simulation ? "simulation" : "hardware";
}

std::optional<TrialOrigin> parse_trial_origin(std::string_view s) {
  if (s == "simulation") return TrialOrigin::simulation;
  if (s == "hardware") return TrialOrigin::hardware;
  return std::nullopt;
}

}  // namespace s2d::db
