#include "shared/trace/trace.hpp"

namespace s2d {

const char* to_string(UpperState s) {
  switch (s) {
    case UpperState::LINE_FOLLOW: return "LINE_FOLLOW";
    case UpperState::OBSTACLE_DETECTED: return "OBSTACLE_DETECTED";
    case UpperState::AVOIDANCE: return "AVOIDANCE";
    case UpperState::NARROW_CORRIDOR: return "NARROW_CORRIDOR";
    case UpperState::LINE_REACQUIRE: return "LINE_REACQUIRE";
    case UpperState::STAIR_TRAVERSAL: return "STAIR_TRAVERSAL";
    case UpperState::EXIT: return "EXIT";
  }
  return "?";
}

}  // namespace s2d
