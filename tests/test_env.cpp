// Sets the environment a test was registered with (s2d_add_test's ENV, generated per test as
// kS2dTestEnv: NAME=value entries separated by '|') before main, so the test and the processes it
// starts see it; a variable the caller already set is kept.
#include <cstdlib>
#include <sstream>
#include <string>

extern const char* const kS2dTestEnv;

namespace {

const bool kTestEnvSet = [] {
  std::istringstream in(kS2dTestEnv);
  for (std::string entry; std::getline(in, entry, '|');) {
    const auto eq = entry.find('=');
    if (eq == std::string::npos || eq == 0) continue;
    setenv(entry.substr(0, eq).c_str(), entry.substr(eq + 1).c_str(), 0);
  }
  return true;
}();

}  // namespace
