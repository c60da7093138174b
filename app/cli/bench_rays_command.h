#pragma once
// `vtp bench-rays SCENE [--map MAP]`: raw Embree occlusion throughput of the visibility
// table's ray distribution, and the table's own rate on the same spheres in the same run.

#include <cstdint>
#include <iosfwd>
#include <string>

namespace vtp::cli {

struct BenchRaysOptions {
  std::string scene;
  std::string mapPath;  // spheres from this roadmap; empty: a quick coarse roadmap
  std::uint64_t rays = 4'000'000;
  int threads = 0;
  std::uint64_t seed = 1;
  bool json = false;
};

int runBenchRays(const BenchRaysOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
