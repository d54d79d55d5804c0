// console_record_fixture DB KIND SEED [CADENCE] [--roi]: records one lockstep trial into DB (for the
// documentation screenshot and manual checks; the tests call the same function).
#include <cstdlib>
#include <iostream>
#include <string>

#include "console_fixture.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: console_record_fixture DB KIND SEED [CADENCE] [--roi]\n";
    return 2;
  }
  const std::string cadence = argc > 4 && std::string(argv[4]) != "--roi" ? argv[4] : "settle";
  bool roi = false;
  for (int i = 4; i < argc; ++i) roi = roi || std::string(argv[i]) == "--roi";
  const auto t = s2d::console::test::record_lockstep_trial(argv[1], argv[2], std::strtoull(argv[3], nullptr, 10),
                                                           cadence, roi);
  std::cout << "trial " << t.id << ": " << t.telemetry_rows << " telemetry rows, " << t.duration_s << " s\n";
  return 0;
}
