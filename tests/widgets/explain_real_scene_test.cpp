// The Explain panel's texts on a real scene nobody here modelled (issue 16: Explain was
// tested on the project's own examples only): hospital_floor1_walls with a roadmap of its
// own, a query across the floor with obstacles on the way, every plan stage at up to 120
// steps and every roadmap stage at 40: each text has a title, words, a thesis section and no
// NaN or infinity, and a search step's g, h and f are the record's.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "vtp/camera/camera_controller.h"
#include "vtp/flight/flight.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/smoothing/smoother.h"
#include "vtp/widgets/explain.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {
namespace {

void expectReadable(const Explanation& e, const std::string& where) {
  EXPECT_FALSE(e.title.empty()) << where;
  EXPECT_GT(e.text.size(), 40u) << where << ": " << e.text;
  EXPECT_FALSE(e.source.empty()) << where;
  for (const char* bad : {"nan", "inf ", "inf,", "inf.", "-inf", "1.79769e+308"})
    EXPECT_EQ(e.text.find(bad), std::string::npos) << where << ": " << e.text;
}

std::string f3(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

TEST(ExplainOnARealScene, EveryStageOfAPlanAcrossTheHospitalFloor) {
  const std::string path = std::string(VTP_SCENES_DIR) + "/hospital_floor1_walls.dae";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
  const TriangleMesh mesh = loadScene(path);
  const RayScene scene(mesh);
  SamplerParams params;
  params.coverage = 0.8;
  auto map = std::make_shared<Roadmap>(buildRoadmap(scene, mesh, params, 0.1, 32, 2));
  ASSERT_GT(map->spheres.size(), 500u);
  const Planner planner(*map, scene);

  // Start and goal: the two sphere centres of the largest component farthest apart along
  // the floor's long axis; the focus midway; two obstacles on the straight line.
  std::vector<std::size_t> count(map->componentCount, 0);
  for (const std::uint32_t c : map->component)
    ++count[c];
  const auto biggest =
      static_cast<std::uint32_t>(std::max_element(count.begin(), count.end()) - count.begin());
  const Vec3 ext = map->domain.size();
  const int axis = ext.x >= ext.z ? 0 : 2;
  const auto along = [&](const Vec3& p) { return axis == 0 ? p.x : p.z; };
  std::uint32_t lo = 0, hi = 0;
  bool first = true;
  for (const Portal& p : map->portals) {
    if (map->component[static_cast<std::size_t>(&p - map->portals.data())] != biggest) continue;
    for (const std::uint32_t s : {p.sphereA, p.sphereB}) {
      if (first || along(map->spheres[s].center) < along(map->spheres[lo].center)) lo = s;
      if (first || along(map->spheres[s].center) > along(map->spheres[hi].center)) hi = s;
      first = false;
    }
  }
  Query q;
  q.start = map->spheres[lo].center;
  q.goal = map->spheres[hi].center;
  q.focus = map->spheres[(lo + hi) / 2].center;
  q.cameraRadius = 0.1;
  q.alpha = 2.0;
  for (const double t : {0.35, 0.65})
    q.obstacles.push_back({lerp(q.start, q.goal, t), 0.4});

  auto plan = std::make_shared<PlanRecords>();
  plan->query = q;
  for (const Ball& b : q.obstacles)
    plan->obstacles.push_back(Obstacle{b, {}, {}});
  plan->result = planner.plan(q, &plan->search);
  ASSERT_EQ(plan->result.status, PlanResult::Status::Ok) << plan->result.reason;
  SmoothingParams sp;
  sp.alwaysMap = true;
  plan->smoothed =
      smoothPath(plan->result.coarse, smoothingContext(planner, q), sp, &plan->smoothing);
  const MotionValidator validator(scene, map->domain, q.cameraRadius);
  CameraParams cp;
  cp.validator = &validator;
  cp.keepOut = q.obstacles;
  plan->frames = followPath(plan->smoothed.points, q.focus, cp);

  RoadmapView base;
  base.setScene(mesh, map->domain, "hospital");
  base.setRoadmap(map);
  PlanView view(base);
  view.setShown(true);
  view.setPlan(plan);
  int explained = 0;
  for (const PlanStage stage : kPlanStages) {
    view.setStage(stage);
    const int last = view.lastStep();
    const int stride = std::max(1, last / 120);
    for (int k = 0; k <= last; k += stride) {
      view.setStep(k);
      const std::string where =
          "stage " + std::to_string(static_cast<int>(stage)) + " step " + std::to_string(k);
      const Explanation e = explainPlanStep(*map, *plan, stage, k, view.shownEdgeTest());
      expectReadable(e, where);
      ++explained;
      if (stage == PlanStage::Search && k >= 1 &&
          static_cast<std::size_t>(k) <= plan->search.expansions.size()) {
        const auto& x = plan->search.expansions[static_cast<std::size_t>(k - 1)];
        EXPECT_NE(e.text.find("g = " + f3(x.g)), std::string::npos) << where << ": " << e.text;
        EXPECT_NE(e.text.find("f = g + h = " + f3(x.f)), std::string::npos) << where;
      }
    }
  }
  for (const RoadmapStage stage : kRoadmapStages) {
    base.setStage(stage);
    const int last = base.lastStep();
    for (int k = 0; k <= last; k += std::max(1, last / 40)) {
      const Explanation e = explainRoadmapStep(*map, stage, k);
      expectReadable(e, std::string(stageName(stage)) + " step " + std::to_string(k));
      ++explained;
    }
  }
  std::printf(
      "hospital_floor1_walls: %zu spheres, %zu expansions, %zu edge tests, %zu "
      "smoothing steps; %d explanations read\n",
      map->spheres.size(), plan->search.expansions.size(), plan->search.edgeTests.size(),
      plan->smoothing.steps.size(), explained);
  EXPECT_GT(plan->search.edgeTests.size(), 0u);
}

}  // namespace
}  // namespace vtp
