// Small helpers of the DDS recording tests: a fresh database path, polling with a deadline, the
// loopback configuration for child processes.
#pragma once
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

namespace s2d::test {

// A fresh path under the test's temporary folder (the file does not exist).
inline std::string fresh_db_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("s2d_dds_record_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const auto p = dir / (name + ".s2d");
  std::filesystem::remove(p);
  std::filesystem::remove(p.string() + "-wal");
  std::filesystem::remove(p.string() + "-shm");
  return p.string();
}

template <class Pred>
bool wait_until(Pred pred, std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace s2d::test
