// Shared by the campaign tests: scratch directories, running the s2d binary, small campaigns.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace s2d::campaign::test {

// A fresh directory under the build tree, removed at the end of the test.
class ScratchDir {
 public:
  ScratchDir() {
    const std::string base = std::string(S2D_BINARY_DIR) + "/tests/campaign";
    std::filesystem::create_directories(base);
    std::string tmpl = base + "/scratch-XXXXXX";
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Run {
  int exit_code = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};

// Runs `s2d ARGS` as a user would.
inline Run s2d(const ScratchDir& dir, const std::string& args) {
  const std::string err_file = dir.file("stderr.txt");
  std::FILE* p = popen((std::string(S2D_CLI) + " " + args + " 2>" + err_file).c_str(), "r");
  Run r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = read_text(err_file);
  return r;
}

}  // namespace s2d::campaign::test
