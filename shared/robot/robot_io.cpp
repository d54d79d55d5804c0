#include "shared/robot/robot_io.hpp"

namespace s2d {

const char* to_string(SportCommandKind k) {
  switch (k) {
    case SportCommandKind::move: return "move";
    case SportCommandKind::stop_move: return "stop";
    case SportCommandKind::stand_up: return "stand";
    case SportCommandKind::balance_stand: return "balance";
    case SportCommandKind::damp: return "damp";
  }
  return "?";
}

}  // namespace s2d
