// Runs s2d-sim as a child process for a test and always stops it: SIGTERM, then SIGKILL if it does
// not exit within 3 s. stdout/stderr go to files the test can read.
#pragma once
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace s2d::test {

inline std::string sim_binary() {
  return std::string(S2D_BINARY_DIR) + "/bin/s2d-sim";
}

class SimProcess {
 public:
  explicit SimProcess(const std::vector<std::string>& args) {
    const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter()++);
    out_path_ = ::testing::TempDir() + "s2d_sim_out_" + tag + ".txt";
    err_path_ = ::testing::TempDir() + "s2d_sim_err_" + tag + ".txt";
    std::vector<std::string> argv_s{sim_binary()};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int rc = posix_spawn(&pid_, argv[0], &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) pid_ = -1;
  }
  ~SimProcess() { stop(); }
  SimProcess(const SimProcess&) = delete;
  SimProcess& operator=(const SimProcess&) = delete;

  bool started() const { return pid_ > 0; }

  // Waits for the child to exit by itself; returns its exit code, or -1 on timeout / signal.
  int wait_exit(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return exit_code_;
      }
      if (std::chrono::steady_clock::now() > until) return -1;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return exit_code_;
  }

  // SIGTERM, then SIGKILL; returns the exit code (-1 if killed by a signal).
  int stop() {
    if (pid_ <= 0) return exit_code_;
    ::kill(pid_, SIGTERM);
    if (wait_exit(std::chrono::milliseconds(3000)) == -1 && pid_ > 0) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      ::waitpid(pid_, &status, 0);
      pid_ = -1;
      exit_code_ = -1;
    }
    return exit_code_;
  }

  std::string stdout_text() const { return slurp(out_path_); }
  std::string stderr_text() const { return slurp(err_path_); }

 private:
  static int& counter() {
    static int n = 0;
    return n;
  }
  static std::string slurp(const std::string& path) {
    std::ifstream f(path);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
  }
  pid_t pid_ = -1;
  int exit_code_ = -1;
  std::string out_path_, err_path_;
};

}  // namespace s2d::test
