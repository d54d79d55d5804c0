// blind_store_fixture DB VIDEO_DIR [N]: a store for trying blind coding by hand: N (default 6)
// trials with distinct conditions in campaign dose_cell_study, each but the last with a bar video.
#include <cstdio>
#include <exception>
#include <string>

#include "blind_fixture.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: blind_store_fixture DB VIDEO_DIR [N]\n");
    return 2;
  }
  try {
    const int n = argc > 3 ? std::stoi(argv[3]) : 6;
    for (const auto& t : s2d::console::test::make_blind_store(argv[1], argv[2], n))
      std::printf("trial %lld %s %s %g Hz seed %lld%s\n", static_cast<long long>(t.id), t.kind.c_str(),
                  t.cadence.c_str(), t.rate_hz, static_cast<long long>(t.seed), t.has_video ? " video" : "");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "blind_store_fixture: %s\n", e.what());
    return 1;
  }
  return 0;
}
