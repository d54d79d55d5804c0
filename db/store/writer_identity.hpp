// Who is recording a trial. A trial left 'running' by a process that no longer exists was interrupted
// (killed, crashed, power lost); the store marks it so when it is next opened for writing. The
// identity is the pid plus the process's start time and the kernel's boot id, so a recycled pid or a
// reboot never makes a dead writer look alive. WAL stores are single-host, so pids are comparable.
#pragma once
#include <cstdint>
#include <string>

namespace s2d::db {

struct WriterIdentity {
  std::int64_t pid = 0;
  std::int64_t start_ticks = 0;  // /proc/<pid>/stat field 22: start time after boot, clock ticks
  std::string boot_id;           // /proc/sys/kernel/random/boot_id
};

WriterIdentity current_writer();
// True if that process is running now (not a zombie, not a different process with the same pid).
bool writer_alive(const WriterIdentity& w);

}  // namespace s2d::db
