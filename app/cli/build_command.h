#pragma once
// `vtp build`: the roadmap of SPEC 2 for a scene, written to a roadmap file (SPEC 2.5).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include "vtp/roadmap/roadmap.h"

namespace vtp::cli {

struct BuildOptions {
  std::string scene;  // SCENE_OR_SCENARIO
  std::string outPath;
  // Unset: the scenario file's value, else defaults that follow the scene's size
  // (scene_scale.h: r_min 0.25 u, r_max 2 u, camera radius 0.1 u with u = 1 for metre
  // scenes), coverage 0.9, seed 1, K = 32.
  std::optional<double> rMin;
  std::optional<double> rMax;
  std::optional<double> coverage;
  std::optional<std::uint64_t> seed;
  int rejectionBudget = 20000;
  std::uint32_t maxSpheres = kDefaultMaxSpheres;
  std::optional<int> visibilityRays;
  int threads = 0;  // 0: all cores
  std::optional<double> cameraRadius;
  bool json = false;
  double scale = 1.0;  // the scene's coordinates are multiplied by this first
};

// Returns kExitOk, or kExitError after a message on err.
int runBuild(const BuildOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
