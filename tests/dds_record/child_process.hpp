// A child process for the multi-process DDS tests: spawned with pipes on stdin and stdout, read line
// by line with a timeout, killed with a signal, reaped with a timeout. The destructor kills and reaps a
// child that is still running, and the child gets SIGKILL if the test process dies (PR_SET_PDEATHSIG),
// so neither a failing nor a killed test leaves a process behind.
#pragma once
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace s2d::test {

class ChildProcess {
 public:
  // argv[0] is the program's path. extra_env entries ("NAME=value") are added to this environment.
  explicit ChildProcess(const std::vector<std::string>& argv, const std::vector<std::string>& extra_env = {},
                        bool capture_stdout = true);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  int pid() const { return pid_; }
  void write_line(const std::string& line);
  // The next line of the child's stdout (without '\n'); nullopt on timeout or end of file.
  std::optional<std::string> read_line(std::chrono::milliseconds timeout);
  // Waits for a line equal to `line`, discarding others; false on timeout.
  bool wait_for_line(const std::string& line, std::chrono::milliseconds timeout);
  std::string output_so_far() const { return seen_; }
  void kill(int sig);
  // The exit status (WEXITSTATUS, or 128 + signal); nullopt if still running after the timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  bool running();

 private:
  int pid_ = -1;
  int in_fd_ = -1;   // our end of the child's stdin
  int out_fd_ = -1;  // our end of the child's stdout
  std::string buffer_;
  std::string seen_;
  std::optional<int> status_;
};

}  // namespace s2d::test
