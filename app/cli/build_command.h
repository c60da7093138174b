#pragma once
// `vtp build`: the roadmap of SPEC 2 for a scene, written to a roadmap file (SPEC 2.5).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace vtp::cli {

struct BuildOptions {
  std::string scene;  // SCENE_OR_SCENARIO
  std::string outPath;
  // Unset: the scenario file's value, else the defaults of SamplerParams (r_min 0.05,
  // r_max 2, coverage 0.95, seed 1), K = 32 and camera radius 0.1.
  std::optional<double> rMin;
  std::optional<double> rMax;
  std::optional<double> coverage;
  std::optional<std::uint64_t> seed;
  int rejectionBudget = 20000;
  std::optional<int> visibilityRays;
  int threads = 0;  // 0: all cores
  std::optional<double> cameraRadius;
  bool json = false;
};

// Returns kExitOk, or kExitError after a message on err.
int runBuild(const BuildOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
