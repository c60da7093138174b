// The planner contract (every strategy, every procedural scene and willowgarage_office.dae):
// paths (coarse and smoothed) connect start and goal, keep clearance rc from the geometry,
// are deterministic;
// hull never lets a coarse path meet an inflated obstacle; visibility weighting pays;
// no-path answers say why.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "planning_fixtures.h"
#include "vtp/flight/flight.h"
#include "vtp/geometry/segment.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/planning/metrics.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/smoothing/smoother.h"

namespace vtp {
namespace {

using testing_support::freePoint;
using testing_support::randomObstacles;
using testing_support::Rng;
using testing_support::staticClearance;
using testing_support::World;

struct ContractCase {
  std::string scene;
  bool file = false;
  Strategy strategy = Strategy::Hull;
};

void PrintTo(const ContractCase& c, std::ostream* os) {
  *os << c.scene << " " << name(c.strategy);
}

// Component of the roadmap around p: of some portal of a sphere containing p (-1: none).
long componentAround(const World& w, const Vec3& p) {
  for (std::uint32_t s = 0; s < w.map.spheres.size(); ++s) {
    if (!contains(w.map.spheres[s], p)) continue;
    for (std::uint32_t k = 0; k < w.map.portals.size(); ++k)
      if (w.map.portals[k].sphereA == s || w.map.portals[k].sphereB == s)
        return static_cast<long>(w.map.component[k]);
  }
  return -1;
}

std::string caseName(const testing::TestParamInfo<ContractCase>& info) {
  std::string s = info.param.scene + "_" + std::string(name(info.param.strategy));
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::vector<ContractCase> contractCases() {
  std::vector<ContractCase> out;
  for (const std::string& n : proceduralSceneNames())
    for (Strategy s : kAllStrategies)
      out.push_back({n, false, s});
  for (Strategy s : kAllStrategies)
    out.push_back({"willowgarage_office.dae", true, s});
  return out;
}

bool samePath(const PlanResult& a, const PlanResult& b) {
  if (a.status != b.status || a.reason != b.reason || a.coarse.cost != b.coarse.cost ||
      a.coarse.nodes.size() != b.coarse.nodes.size() || a.expanded != b.expanded)
    return false;
  for (std::size_t i = 0; i < a.coarse.nodes.size(); ++i)
    if (a.coarse.nodes[i].point != b.coarse.nodes[i].point ||
        a.coarse.nodes[i].portal != b.coarse.nodes[i].portal)
      return false;
  return true;
}

class PlannerContract : public testing::TestWithParam<ContractCase> {};

TEST_P(PlannerContract, ConnectsKeepsClearanceAndIsDeterministic) {
  const ContractCase& c = GetParam();
  const World* w = testing_support::world(c.scene, c.file);
  if (w == nullptr) GTEST_SKIP() << c.scene << " not found in ../shared/datasets/scenes";
  ASSERT_GT(w->map.portals.size(), 10u);
  int ok = 0, noPath = 0;
  for (int i = 0; i < 25; ++i) {
    const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(i);
    SCOPED_TRACE("seed " + std::to_string(seed));
    Rng rng(seed);
    Query q;
    q.cameraRadius = w->rc;
    q.strategy = c.strategy;
    q.alpha = i % 3 == 0 ? 0.0 : 2.0;
    // Start and goal in one component of the roadmap (others give "different components").
    q.start = freePoint(*w, rng, 1.5 * w->rc);
    q.goal = freePoint(*w, rng, 1.5 * w->rc);
    for (int tries = 0; tries < 200 && componentAround(*w, q.goal) != componentAround(*w, q.start);
         ++tries)
      q.goal = freePoint(*w, rng, 1.5 * w->rc);
    q.focus = freePoint(*w, rng, 0.0);
    q.obstacles = randomObstacles(*w, rng, i % 6, 0.2, 0.8, {q.start, q.goal});
    SearchRecord record;
    const PlanResult r = w->planner->plan(q, &record);
    EXPECT_TRUE(samePath(r, w->planner->plan(q))) << "not deterministic";
    if (r.status != PlanResult::Status::Ok) {
      ++noPath;
      EXPECT_FALSE(r.reason.empty());
      continue;
    }
    ++ok;
    const std::vector<Vec3> pts = pathPoints(r.coarse);
    ASSERT_GE(pts.size(), 2u);
    EXPECT_EQ(pts.front(), q.start);
    EXPECT_EQ(pts.back(), q.goal);
    EXPECT_EQ(record.expansions.size(), r.expanded);
    EXPECT_EQ(record.edgeTests.size(), r.edgesTested);
    // Consecutive inner nodes share a parent sphere (they are roadmap edges).
    for (std::size_t k = 1; k + 2 < r.coarse.nodes.size(); ++k) {
      const Portal& a = w->map.portals[r.coarse.nodes[k].portal];
      const Portal& b = w->map.portals[r.coarse.nodes[k + 1].portal];
      const std::uint32_t s = r.coarse.nodes[k].sphereToNext;
      EXPECT_TRUE((a.sphereA == s || a.sphereB == s) && (b.sphereA == s || b.sphereB == s));
    }
    const double clearance = staticClearance(*w->scene, pts, 0.02);
    EXPECT_GE(clearance, w->rc - 1e-3)
        << "coarse path comes within " << clearance << " m of the geometry";
    // The smoothed path: same ends, deterministic, and certified clear by rc wherever the
    // coarse path is (the samples here only ever overestimate a clearance).
    const SmoothingContext context = smoothingContext(*w->planner, q);
    const SmoothedPath smoothed = smoothPath(r.coarse, context);
    ASSERT_GE(smoothed.points.size(), 2u);
    EXPECT_EQ(smoothed.points.front(), q.start);
    EXPECT_EQ(smoothed.points.back(), q.goal);
    EXPECT_EQ(smoothed.points, smoothPath(r.coarse, context).points) << "not deterministic";
    const double smoothClearance = staticClearance(*w->scene, smoothed.points, 0.02);
    if (clearance >= w->rc)
      EXPECT_GE(smoothClearance, w->rc) << "smoothed path comes within " << smoothClearance;
    else
      EXPECT_GE(smoothClearance, clearance - 2.5e-3) << "coarse " << clearance;
  }
  std::printf("[ contract ] %s %s: %d ok, %d no path\n", c.scene.c_str(),
              std::string(name(c.strategy)).c_str(), ok, noPath);
  EXPECT_GT(ok, 10);
}

INSTANTIATE_TEST_SUITE_P(AllScenes, PlannerContract, testing::ValuesIn(contractCases()), caseName);

// Same plans from a roadmap built with 1 and with 2 threads.
TEST(PlannerDeterminism, OneAndTwoBuildThreadsGiveTheSamePlans) {
  const World* one = testing_support::world("rooms", false, 1);
  const World* two = testing_support::world("rooms", false, 2);
  ASSERT_TRUE(encodeRoadmap(one->map) == encodeRoadmap(two->map));
  for (int i = 0; i < 20; ++i) {
    Rng rng(77 + static_cast<std::uint64_t>(i));
    Query q;
    q.cameraRadius = one->rc;
    q.start = freePoint(*one, rng, 0.2);
    q.goal = freePoint(*one, rng, 0.2);
    q.focus = freePoint(*one, rng, 0.0);
    q.obstacles = randomObstacles(*one, rng, 4, 0.2, 0.6, {q.start, q.goal});
    EXPECT_TRUE(samePath(one->planner->plan(q), two->planner->plan(q))) << "query " << i;
  }
}

// One Planner shared by four threads (the GUI's worker and a batch run do this; planner.h:
// plan() is const and thread-safe): every thread's plans equal the serial ones. Run under
// the tsan preset, this is the planner's data-race check.
TEST(PlannerDeterminism, ConcurrentPlansOnOnePlannerEqualSerialPlans) {
  // The roadmap built on one thread: TBB's scheduler is not instrumented, so ThreadSanitizer
  // sees its parallel_for as unsynchronised (the build's determinism is tested above).
  const World* w = testing_support::world("rooms", false, 1);
  std::vector<Query> queries;
  for (int i = 0; i < 24; ++i) {
    Rng rng(1300 + static_cast<std::uint64_t>(i));
    Query q;
    q.cameraRadius = w->rc;
    q.strategy = kAllStrategies[static_cast<std::size_t>(i) % std::size(kAllStrategies)];
    q.start = freePoint(*w, rng, 0.2);
    q.goal = freePoint(*w, rng, 0.2);
    q.focus = freePoint(*w, rng, 0.0);
    q.obstacles = randomObstacles(*w, rng, 3, 0.2, 0.6, {q.start, q.goal});
    queries.push_back(q);
  }
  std::vector<PlanResult> serial;
  for (const Query& q : queries)
    serial.push_back(w->planner->plan(q));
  std::vector<PlanResult> parallel(queries.size());
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t i = static_cast<std::size_t>(t); i < queries.size(); i += 4)
        parallel[i] = w->planner->plan(queries[i]);
    });
  }
  for (std::thread& t : threads)
    t.join();
  for (std::size_t i = 0; i < queries.size(); ++i)
    EXPECT_TRUE(samePath(serial[i], parallel[i])) << "query " << i;
}

// --- visibility weighting pays ------------------------------------------------------------

// Rooms: four rooms each side of a corridor; the focus in the corridor is seen from the
// corridor and barely from the rooms. Pillars: columns hide the focus from most of the hall.
TEST(PlannerVisibility, AlphaAboveZeroRaisesMeasuredVisibility) {
  struct Setup {
    const char* scene;
    Vec3 focus, start, goal;
  };
  // The shipped scenarios' roadmap parameters (datasets/scenarios/rooms.json, pillars.json).
  auto scenarioWorld = [](const std::string& scene) {
    SamplerParams p;
    p.rMin = scene == "rooms"
                 ? 0.1
                 : 0.3;  // usable radius: rooms' doors need r_min + rc <= half their width
    p.rMax = scene == "rooms" ? 1.5 : 2.0;
    p.coverage = 0.9;
    p.seed = 1;
    return testing_support::worldWith(scene, p, scene == "rooms" ? 0.25 : 0.3, 16);
  };
  const Setup setups[] = {
      {"rooms", {10.2, 1.2, 6.6}, {2.0, 1.4, 2.7}, {18.5, 1.4, 10.5}},
      {"rooms", {10.2, 1.2, 6.6}, {2.0, 1.4, 10.5}, {18.5, 1.4, 2.7}},
      {"pillars", {18.0, 1.5, 6.0}, {2.0, 1.6, 10.0}, {30.0, 1.6, 10.0}},
  };
  double sumZero = 0.0, sumWeighted = 0.0;
  int count = 0;
  for (const Setup& s : setups) {
    const World* w = scenarioWorld(s.scene);
    MetricsInput in;
    in.scene = w->scene.get();
    in.focus = s.focus;
    double vis[2] = {0.0, 0.0};
    for (int k = 0; k < 2; ++k) {
      Query q;
      q.cameraRadius = w->rc;
      q.focus = s.focus;
      q.start = s.start;
      q.goal = s.goal;
      q.alpha = k == 0 ? 0.0 : 4.0;
      const PlanResult r = w->planner->plan(q);
      ASSERT_EQ(r.status, PlanResult::Status::Ok) << r.reason;
      const std::vector<Vec3> pts = pathPoints(r.coarse);
      vis[k] = measurePath(pts, in).visibility;
    }
    std::printf("[ visibility ] %s: alpha 0 -> %.3f, alpha 4 -> %.3f\n", s.scene, vis[0], vis[1]);
    EXPECT_GE(vis[1], vis[0] - 0.02) << s.scene;
    sumZero += vis[0];
    sumWeighted += vis[1];
    ++count;
  }
  std::printf("[ visibility ] mean: alpha 0 -> %.3f, alpha 4 -> %.3f\n", sumZero / count,
              sumWeighted / count);
  EXPECT_GT(sumWeighted, sumZero + 0.05 * count);
}

// Cones: an obstacle between the focus and the straight path; with alpha > 0 the path
// leaves its shadow, measured with the obstacle in the visibility rays.
TEST(PlannerVisibility, ConesSteerOutOfAnObstacleShadow) {
  const World* w = testing_support::world("pillars");
  Query q;
  q.cameraRadius = w->rc;
  q.focus = {18.0, 1.5, 6.0};
  q.start = {2.0, 1.6, 10.0};
  q.goal = {30.0, 1.6, 10.0};
  double vis[2] = {0, 0};
  MetricsInput in;
  in.scene = w->scene.get();
  in.focus = q.focus;
  for (int k = 0; k < 2; ++k) {
    Query qq = q;
    qq.alpha = k == 0 ? 0.0 : 4.0;
    const PlanResult first = w->planner->plan(qq);
    ASSERT_EQ(first.status, PlanResult::Status::Ok);
    if (k == 0) {
      // Put an occluder halfway between the focus and the alpha-0 path's middle node.
      const Vec3 mid = first.coarse.nodes[first.coarse.nodes.size() / 2].point;
      q.obstacles = {Ball{lerp(q.focus, mid, 0.3), 0.5}};
      qq.obstacles = q.obstacles;
    } else {
      qq.obstacles = q.obstacles;
    }
    in.obstacles = {Obstacle{q.obstacles[0], {}, {}}};
    const PlanResult r = w->planner->plan(qq);
    ASSERT_EQ(r.status, PlanResult::Status::Ok) << r.reason;
    vis[k] = measurePath(pathPoints(r.coarse), in).visibility;
  }
  std::printf("[ cones ] pillars with an occluder: alpha 0 -> %.3f, alpha 4 -> %.3f\n", vis[0],
              vis[1]);
  EXPECT_GE(vis[1], vis[0]);
}

// --- no path, and why ---------------------------------------------------------------------

Vec3 pointInsideGeometry(const World& w) {
  for (const SolidBox& b : proceduralSceneBoxes(w.name, 1)) {
    const Vec3 c = (b.lo + b.hi) * 0.5;
    if (w.scene->inside(c)) return c;
  }
  ADD_FAILURE() << "no box center inside geometry";
  return {};
}

// Start and goal in different components: the reason names each end's components with their
// sizes (counted here) and what to change ("different components" alone left a user of a
// 16-component roadmap guessing), on the procedural scenes whose roadmap has more than one.
TEST(PlannerNoPath, DifferentComponentsAreNamedWithTheirSizes) {
  int tried = 0;
  for (const std::string& name : proceduralSceneNames()) {
    const World* w = testing_support::world(name);
    const Roadmap& map = w->map;
    if (map.componentCount < 2) continue;
    std::vector<std::uint32_t> size(map.componentCount, 0);
    for (const std::uint32_t c : map.component)
      ++size[c];
    // The first portal of the largest component and of another, as start and goal (a
    // portal's centre lies in its two spheres only if no third sphere holds it: checked by
    // the plan's own answer below).
    const auto largest =
        static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
    std::uint32_t a = 0, b = 0;
    bool haveA = false, haveB = false;
    for (std::uint32_t k = 0; k < map.portals.size(); ++k) {
      if (!haveA && map.component[k] == largest) a = k, haveA = true;
      if (!haveB && map.component[k] != largest) b = k, haveB = true;
    }
    ASSERT_TRUE(haveA && haveB) << name;
    Query q;
    q.cameraRadius = w->rc;
    q.start = map.portals[a].disk.center;
    q.goal = map.portals[b].disk.center;
    q.focus = q.start;
    const PlanResult r = w->planner->plan(q);
    if (r.why != NoPathReason::DifferentComponents) continue;  // another sphere joined them
    ++tried;
    // Numbered by size as the graph stage numbers them (1: the largest; ties by id).
    auto rankOf = [&](std::uint32_t c) {
      std::uint32_t rank = 1;
      for (std::uint32_t o = 0; o < size.size(); ++o)
        if (size[o] > size[c] || (size[o] == size[c] && o < c)) ++rank;
      return rank;
    };
    const std::uint32_t ca = map.component[a], cb = map.component[b];
    EXPECT_EQ(rankOf(ca), 1u) << name;
    for (const std::string& words :
         {"the start's connections lie in component 1 (" + std::to_string(size[ca]) + " portals)",
          "the goal's in component " + std::to_string(rankOf(cb)) + " (" +
              std::to_string(size[cb]) + " portal",
          std::string("smaller r_min"), "of its " + std::to_string(map.componentCount) + ")"})
      EXPECT_NE(r.reason.find(words), std::string::npos)
          << name << ": no \"" << words << "\" in: " << r.reason;
  }
  EXPECT_GT(tried, 0) << "no procedural scene has two components to plan between";
}

TEST(PlannerNoPath, SaysWhichPointIsTheProblem) {
  const World* w = testing_support::world("maze");
  Rng rng(5);
  Query base;
  base.cameraRadius = w->rc;
  base.start = freePoint(*w, rng, 0.3);
  base.goal = freePoint(*w, rng, 0.3);
  base.focus = freePoint(*w, rng, 0.0);
  ASSERT_EQ(w->planner->plan(base).status, PlanResult::Status::Ok);
  const Vec3 solid = pointInsideGeometry(*w);

  // The reason code, and the words naming the point.
  auto whyOf = [&](const Query& q, const char* words = "") {
    const PlanResult r = w->planner->plan(q);
    EXPECT_EQ(r.status, PlanResult::Status::NoPath);
    EXPECT_TRUE(r.coarse.nodes.empty());
    EXPECT_NE(r.reason.find(words), std::string::npos) << r.reason;
    return r.why;
  };
  Query q = base;
  q.start = solid;
  EXPECT_EQ(whyOf(q, "start"), NoPathReason::StartInsideGeometry);
  q = base;
  q.goal = solid;
  EXPECT_EQ(whyOf(q, "goal"), NoPathReason::GoalInsideGeometry);
  q = base;
  q.focus = solid;
  EXPECT_EQ(whyOf(q, "focus"), NoPathReason::FocusInsideGeometry);
  // Inside an obstacle once it is inflated by rc (not before).
  q = base;
  q.obstacles = {Ball{q.start + Vec3{0.25, 0, 0}, 0.2}};
  EXPECT_EQ(whyOf(q, "inside obstacle 0"), NoPathReason::StartInsideObstacle);
  // Too close to the geometry to keep clearance rc (the roadmap serves up to its rc_b).
  q = base;
  for (int tries = 0; tries < 100000; ++tries) {
    const Vec3 p =
        freePoint(*w, rng, 0.0) + Vec3{rng.uniform(-0.3, 0.3), 0.0, rng.uniform(-0.3, 0.3)};
    const double d = w->scene->distanceToGeometry(p, 1.0);
    if (!w->scene->inside(p) && d > 0.0 && d < q.cameraRadius && w->map.domain.contains(p)) {
      q.start = p;
      break;
    }
  }
  ASSERT_LT(w->scene->distanceToGeometry(q.start, 1.0), q.cameraRadius);
  // Outside the geometry: not "inside" (vtp plan's reason_code said start_inside_geometry
  // for a start 0.1 m from a wall, the 31st stop's trial).
  EXPECT_EQ(whyOf(q, "closer than the camera radius"), NoPathReason::StartNearGeometry);
  EXPECT_EQ(name(NoPathReason::StartNearGeometry), "start_near_geometry");
  std::swap(q.start, q.goal);
  EXPECT_EQ(whyOf(q, "closer than the camera radius"), NoPathReason::GoalNearGeometry);
  // A wall of obstacles around the goal.
  q = base;
  q.obstacles.clear();
  for (int k = 0; k < 40; ++k) {
    const double a = k * 0.157, b = (k % 7) * 0.45 - 1.35;
    q.obstacles.push_back(
        Ball{q.goal + Vec3{std::cos(a) * std::cos(b), std::sin(b), std::sin(a) * std::cos(b)} * 0.9,
             0.45});
  }
  const PlanResult walled = w->planner->plan(q);
  if (walled.status == PlanResult::Status::NoPath) {
    EXPECT_TRUE(walled.why == NoPathReason::GoalBlocked ||
                walled.why == NoPathReason::ObstaclesBlockEveryPath)
        << name(walled.why) << ": " << walled.reason;
  }
  // Above the roadmap's camera radius.
  q = base;
  q.cameraRadius = w->map.cameraRadius * 2;
  EXPECT_EQ(whyOf(q, "camera radius"), NoPathReason::CameraRadiusAboveMap);
  // Invalid input never crashes.
  q = base;
  q.alpha = -1.0;
  EXPECT_EQ(whyOf(q, "alpha"), NoPathReason::InvalidQuery);
  q = base;
  q.start.x = std::nan("");
  EXPECT_EQ(whyOf(q, "finite"), NoPathReason::InvalidQuery);
  q = base;
  q.focus.y = 2e9;
  EXPECT_EQ(whyOf(q, "1e9"), NoPathReason::InvalidQuery);
  EXPECT_EQ(name(NoPathReason::DifferentComponents), "different_components");
}

TEST(PlannerNoPath, EmptyRoadmapIsNoPathNotACrash) {
  const TriangleMesh mesh = makeProceduralScene("rooms", 1);
  const RayScene scene(mesh);
  Roadmap empty;
  const Planner planner(empty, scene);
  Query q;
  q.start = {2.0, 1.4, 2.7};
  q.goal = {18.5, 1.4, 10.5};
  q.focus = {10.2, 1.2, 6.6};
  const PlanResult r = planner.plan(q);
  EXPECT_EQ(r.status, PlanResult::Status::NoPath);
  EXPECT_EQ(r.why, NoPathReason::StartNotConnected) << r.reason;
}

TEST(PlannerFocus, FocusSphereIsTheContainingOneWithTheNearestCenter) {
  const World* w = testing_support::world("rooms");
  const Ball& s = w->map.spheres[3];
  EXPECT_TRUE(contains(w->map.spheres[w->planner->focusSphere(s.center)], s.center));
  // Far outside the domain: the nearest sphere by surface distance.
  const Vec3 far{-100, 1, -100};
  const std::uint32_t k = w->planner->focusSphere(far);
  for (const Ball& b : w->map.spheres)
    EXPECT_LE(distance(w->map.spheres[k].center, far) - w->map.spheres[k].radius,
              distance(b.center, far) - b.radius + 1e-12);
}

}  // namespace
}  // namespace vtp
