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
#include <regex>
#include <string>

#include "vtp/camera/camera_controller.h"
#include "vtp/flight/flight.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/smoothing/smoother.h"
#include "vtp/smoothing/smoothing_replay.h"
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
  int explained = 0, afterRefinement = 0, exactH = 0;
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
        // After the refinement the text says whether this node's h is the exact static cost
        // the refinement settled, and that cost is the h the search used (the texts spoke
        // of a Dijkstra after many expansions, from another version of the search).
        const SearchRecord& r = plan->search;
        if (static_cast<std::uint64_t>(k) > r.refinedAfter && r.refinedAfter > 0 &&
            x.node != r.goalNode) {
          ++afterRefinement;
          const auto settled =
              std::find_if(r.settledByRefinement.begin(), r.settledByRefinement.end(),
                           [&](const SearchRecord::Settled& t) { return t.portal == x.node; });
          std::smatch m;
          if (settled != r.settledByRefinement.end()) {
            ++exactH;
            ASSERT_TRUE(
                std::regex_search(e.text, m, std::regex("its h is that exact cost, ([0-9.]+)")))
                << where << ": " << e.text;
            EXPECT_NEAR(std::stod(m[1]), settled->cost, 6e-4) << where;
            EXPECT_NEAR(x.f - x.g, settled->cost, 1e-9 * std::max(1.0, settled->cost)) << where;
          } else {
            EXPECT_NE(e.text.find("This node is not one of them"), std::string::npos)
                << where << ": " << e.text;
          }
        }
      }
    }
  }
  // Every smoothing step's numbers against the replayed path (smoothingPathAt): a skip's
  // saved length from the point and its neighbours; a subDivide's obstacle, named and met by
  // the way between the node's neighbours, and the length inside it (issue 16's review: the
  // texts said "meets an obstacle or enters a frustum" and gave no numbers).
  int skips = 0, subDivides = 0;
  for (int k = 1; k <= static_cast<int>(plan->smoothing.steps.size()); ++k) {
    const auto& st = plan->smoothing.steps[static_cast<std::size_t>(k - 1)];
    const std::vector<Vec3> pts = smoothingPathAt(plan->smoothing, k - 1);
    const auto n = static_cast<std::size_t>(st.node);
    if (n == 0 || n + 1 >= pts.size()) continue;
    const Explanation e = explainPlanStep(*map, *plan, PlanStage::Smoothing, k, -1);
    const std::string where = "smoothing step " + std::to_string(k) + ": " + e.text;
    std::smatch m;
    if (st.kind == SmoothingRecord::Step::Kind::Skip) {
      ++skips;
      const double saved = distance(pts[n - 1], pts[n]) + distance(pts[n], pts[n + 1]) -
                           distance(pts[n - 1], pts[n + 1]);
      ASSERT_TRUE(std::regex_search(e.text, m, std::regex("The path is ([0-9.]+) m shorter")))
          << where;
      EXPECT_NEAR(std::stod(m[1]), saved, 6e-4) << where;
    } else if (st.kind == SmoothingRecord::Step::Kind::SubDivide && st.depth == 1 &&
               std::regex_search(
                   e.text, m,
                   std::regex("meets obstacle O([0-9]+) \\(inflated by rc\\) along ([0-9.]+) m"))) {
      ++subDivides;
      const auto o = static_cast<std::size_t>(std::stoi(m[1]));
      ASSERT_LT(o, q.obstacles.size()) << where;
      const Ball inflatedBall{q.obstacles[o].center, q.obstacles[o].radius + q.cameraRadius};
      // The chord of the way through the inflated ball, from the foot of the center.
      const Segment way{pts[n - 1], pts[n + 1]};
      const Vec3 d = way.b - way.a;
      const double len = length(d);
      const double t = dot(inflatedBall.center - way.a, d) / (len * len);
      const double h = distance(way.a + d * t, inflatedBall.center);
      ASSERT_LT(h, inflatedBall.radius) << where;
      const double half = std::sqrt(inflatedBall.radius * inflatedBall.radius - h * h) / len;
      const double inside = (std::min(t + half, 1.0) - std::max(t - half, 0.0)) * len;
      EXPECT_NEAR(std::stod(m[2]), inside, 6e-4) << where;
    }
  }
  std::printf("search: %d steps after the refinement, %d with the exact static cost as h\n",
              afterRefinement, exactH);
  EXPECT_GT(exactH, 0);
  std::printf("smoothing: %d skips and %d first subDivides checked\n", skips, subDivides);
  EXPECT_GT(skips + subDivides, 0);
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

  // A query without a path: every stage's text says why first (headless --explain said "A*
  // starts from the start point..." for a start inside a wall).
  Vec3 walled = q.start;
  for (const auto& t : mesh.triangles) {
    const Vec3 c = (mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]) / 3.0;
    if (map->domain.contains(c)) {
      walled = c;  // on the geometry: closer than the camera radius to it
      break;
    }
  }
  auto failed = std::make_shared<PlanRecords>(*plan);
  failed->query.start = walled;
  failed->result = planner.plan(failed->query, &failed->search);
  ASSERT_NE(failed->result.status, PlanResult::Status::Ok);
  ASSERT_FALSE(failed->result.reason.empty());
  for (const PlanStage stage : kPlanStages) {
    const Explanation e = explainPlanStep(*map, *failed, stage, 0, -1);
    EXPECT_EQ(e.text.rfind("This query has no path: " + failed->result.reason, 0), 0u)
        << stageName(stage) << ": " << e.text;
  }
}

}  // namespace
}  // namespace vtp
