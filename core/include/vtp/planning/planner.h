#pragma once
// Planner: the runtime query of SPEC 3 on a prebuilt roadmap — focus sphere, start and
// goal attachment, obstacle tests per edge (one of the five strategies), shadow-frustum
// penalties, the cost length * (1 + alpha * (1 - v)), A* with the Euclidean heuristic and
// deterministic tie-breaking. Thread-safety: plan() is const and may run on many threads
// at once; the roadmap and scene must outlive the planner.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "vtp/geometry/connection_test.h"
#include "vtp/planning/path.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {

struct Query {
  Vec3 focus;
  Vec3 start;
  Vec3 goal;
  std::vector<Ball> obstacles;  // at the query's time, NOT inflated (the planner adds rc)
  Strategy strategy = Strategy::Hull;
  double alpha = 1.0;           // visibility weight >= 0
  double cameraRadius = 0.1;    // rc
};

// Add-only records of the search (SPEC 7 stage `search`, `obstacles`, `cones`).
struct SearchRecord {
  struct Expansion {
    std::uint32_t node = 0;     // search node (portal index, or start/goal pseudo nodes)
    double g = 0.0, f = 0.0;
  };
  struct EdgeTest {
    std::uint32_t from = 0, to = 0, sphere = 0;
    bool blocked = false;
    int thesisStep = 0;         // when the strategy is thesis
    double penalty = 1.0;       // 1 - covered fraction by frusta
  };
  std::vector<Expansion> expansions;
  std::vector<EdgeTest> edgeTests;
};

struct PlanResult {
  enum class Status { Ok, NoPath };
  Status status = Status::NoPath;
  std::string reason;           // for NoPath: which of start, goal, focus is the problem, or why
  CoarsePath coarse;
  std::uint64_t expanded = 0;
  std::uint64_t edgesTested = 0;
  std::uint64_t edgesBlocked = 0;
  double searchMs = 0.0;
};

class Planner {
 public:
  Planner(const Roadmap& roadmap, const RayScene& scene);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  PlanResult plan(const Query& q, SearchRecord* record = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vtp
