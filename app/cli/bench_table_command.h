#pragma once
// `vtp bench-table SCENE --map MAP`: the accuracy of a roadmap's visibility table. On N
// seeded random sphere pairs, each estimate against a brute force of B exactly uniform rays
// (rejection sampling in both balls, a generator of its own): the table's value, and the
// value the pair rule alone gives (every pair by its own K rays with the k0 early stop, the
// table before blocks, computed ray for ray for the same pairs). Prints the mean absolute
// error, the 99th and 99.9th percentiles and the largest error of both (docs/visibility.md).

#include <cstdint>
#include <iosfwd>
#include <string>

namespace vtp::cli {

struct BenchTableOptions {
  std::string scene;
  std::string mapPath;
  std::uint32_t pairs = 2000;
  std::uint32_t brute = 1024;
  int threads = 0;
  std::uint64_t seed = 1;
  bool json = false;
};

int runBenchTable(const BenchTableOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
