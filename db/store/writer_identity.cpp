#include "db/store/writer_identity.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace s2d::db {
namespace {

std::string boot_id() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  std::getline(in, id);
  return id;
}

// State letter and start ticks of a process, or false if it does not exist.
bool read_stat(std::int64_t pid, char* state, std::int64_t* start_ticks) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(in, line)) return false;
  // The command name (field 2) is in parentheses and may contain spaces: parse after the last ')'.
  auto close = line.rfind(')');
  if (close == std::string::npos) return false;
  std::istringstream rest(line.substr(close + 1));
  std::string field;
  rest >> *state;  // field 3
  for (int f = 4; f < 22 && rest >> field; ++f) {
  }
  return static_cast<bool>(rest >> *start_ticks);  // field 22
}

}  // namespace

WriterIdentity current_writer() {
  WriterIdentity w;
  w.pid = getpid();
  char state = 0;
  read_stat(w.pid, &state, &w.start_ticks);
  w.boot_id = boot_id();
  return w;
}

bool writer_alive(const WriterIdentity& w) {
  if (w.pid <= 0 || w.boot_id != boot_id()) return false;
  char state = 0;
  std::int64_t ticks = 0;
  if (!read_stat(w.pid, &state, &ticks)) return false;
  return ticks == w.start_ticks && state != 'Z' && state != 'X';
}

}  // namespace s2d::db
