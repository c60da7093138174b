// The clearance contract (SPEC 2.0, issue 11): every coarse path, smoothed path and camera
// trajectory the planner returns keeps the camera radius from every triangle and stays in
// the domain, checked by an independent oracle (CGAL's AABB tree and distance functions,
// cgal_distance.h) on every shared real scene and every procedural scene, at rc 0.1, 0.2
// and 0.3, with and without obstacles, every strategy. With the hull strategy the paths also
// keep rc from every obstacle; with the others the certificate (certificate.h) says when
// they do not, and agrees with the oracle. And the camera arrives: its last frame lies
// within the camera radius of the goal (a guard that kept the camera clear by stopping it
// behind a corner left it up to 52 m short on these scenes).

#include <gtest/gtest.h>
#include <limits>
#include <memory>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "../roadmap/cgal_distance.h"
#include "planning_fixtures.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/flight/flight.h"
#include "vtp/geometry/segment.h"
#include "vtp/planning/certificate.h"
#include "vtp/planning/metrics.h"
#include "vtp/planning/planner.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/scene_loader.h"
#include "vtp/smoothing/smoother.h"

namespace vtp {
namespace {

using testing_support::Rng;

struct ContractScene {
  std::string name;
  bool file = false;
};

const std::vector<ContractScene>& contractScenes() {
  static const std::vector<ContractScene> scenes = {{"willowgarage_office.dae", true},
                                                    {"cafe.dae", true},
                                                    {"parking_garage.dae", true},
                                                    {"truss_bridge.dae", true},
                                                    {"hospital_floor1_walls.dae", true},
                                                    {"small_house_walls.dae", true},
                                                    {"maze", false},
                                                    {"rooms", false},
                                                    {"pillars", false},
                                                    {"city", false}};
  return scenes;
}

// The oracle's distance of segment ab to an obstacle ball's surface (textbook projection).
double ballGap(const Vec3& a, const Vec3& b, const Ball& o) {
  const Vec3 d = b - a;
  const double dd = dot(d, d);
  const double t = dd > 0.0 ? std::clamp(dot(o.center - a, d) / dd, 0.0, 1.0) : 0.0;
  return distance(a + d * t, o.center) - o.radius;
}
double polylineBallGap(const std::vector<Vec3>& path, const std::vector<Ball>& balls) {
  double best = std::numeric_limits<double>::infinity();
  for (const Ball& o : balls) {
    if (path.size() == 1) best = std::min(best, distance(path[0], o.center) - o.radius);
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
      best = std::min(best, ballGap(path[i], path[i + 1], o));
  }
  return best;
}

bool inDomain(const std::vector<Vec3>& path, const Aabb& d) {
  return std::all_of(path.begin(), path.end(), [&](const Vec3& p) { return d.contains(p); });
}

// The component of the first portal of a usable ball containing p (-1: none).
long componentAt(const Roadmap& map, const Vec3& p) {
  for (std::size_t k = 0; k < map.portals.size(); ++k) {
    const Portal& po = map.portals[k];
    if (contains(map.spheres[po.sphereA], p) || contains(map.spheres[po.sphereB], p))
      return map.component[k];
  }
  return -1;
}

// A point of the free configuration space: a usable ball's centre, or a uniform domain
// point at least rc from the geometry (often outside every usable ball: an attachment).
Vec3 queryPoint(const RayScene& scene, const Roadmap& map, double rc, Rng& rng) {
  if (rng.uniform() < 0.6) return map.spheres[rng.next() % map.spheres.size()].center;
  const Vec3 s = map.domain.size();
  for (int tries = 0; tries < 2000; ++tries) {
    const Vec3 p{map.domain.lo.x + rng.uniform() * s.x, map.domain.lo.y + rng.uniform() * s.y,
                 map.domain.lo.z + rng.uniform() * s.z};
    if (!scene.inside(p) && scene.distanceToGeometry(p, 2.0 * rc) >= 1.05 * rc) return p;
  }
  return map.spheres[rng.next() % map.spheres.size()].center;
}

struct Tally {
  int queries = 0, ok = 0, withObstacles = 0, flagged = 0;
};

// One scene at one camera radius: `queries` seeded queries.
// The scene's mesh; false (the test skipped) when its file is absent.
bool contractMesh(const ContractScene& cs, TriangleMesh& mesh) {
  if (cs.file) {
    const std::string path = std::filesystem::path(cs.name).is_absolute()
                                 ? cs.name
                                 : std::string(VTP_SCENES_DIR) + "/" + cs.name;
    if (!std::filesystem::exists(path)) return false;
    mesh = loadScene(path);
  } else {
    mesh = makeProceduralScene(cs.name, 1);
  }
  return true;
}

// The defaults a user gets, at the scene's scale, a coarser coverage for the test's time.
Roadmap contractRoadmap(const ContractScene& cs, const TriangleMesh& mesh, const RayScene& scene,
                        double rc) {
  const SceneScale scale = measureSceneScale(scene, mesh.bounds());
  SamplerParams params;
  params.rMin = scale.rMin();
  params.rMax = scale.rMax();
  params.coverage = 0.8;
  const int rays = cs.file ? 0 : 4;  // a visibility table where it is affordable
  return buildRoadmap(scene, mesh, params, rc, rays, 2);
}

void runContract(const ContractScene& cs, double rcMetres, int queries, Tally& tally) {
  TriangleMesh mesh;
  if (!contractMesh(cs, mesh)) GTEST_SKIP() << cs.name << " is absent";
  const RayScene scene(mesh);
  const oracle::CgalClearance cgal(mesh);
  const SceneScale scale = measureSceneScale(scene, mesh.bounds());
  const double rc = rcMetres * scale.unit;
  const Roadmap map = contractRoadmap(cs, mesh, scene, rc);
  ASSERT_FALSE(map.spheres.empty()) << cs.name;
  const Planner planner(map, scene);
  const double tolerance = 1e-9 * length(map.domain.size());
  const MotionValidator validator(scene, map.domain, rc);

  for (int k = 0; k < queries; ++k) {
    const std::uint64_t seed = std::hash<std::string>{}(cs.name) ^
                               (static_cast<std::uint64_t>(k) * 7919u) ^
                               static_cast<std::uint64_t>(rcMetres * 1000.0);
    Rng rng(seed);
    Query q;
    q.start = queryPoint(scene, map, rc, rng);
    // A goal in the start's component when one is found (else a query with no path).
    q.goal = queryPoint(scene, map, rc, rng);
    const long startComponent = componentAt(map, q.start);
    for (int tries = 0;
         tries < 50 && startComponent >= 0 && componentAt(map, q.goal) != startComponent; ++tries)
      q.goal = queryPoint(scene, map, rc, rng);
    q.focus = queryPoint(scene, map, rc, rng);
    q.alpha = 2.0;
    q.cameraRadius = rc;
    q.strategy = kAllStrategies[k % 5];
    if (k % 2 == 1) {
      // Obstacles near the straight line from start to goal, clear of start, goal, focus.
      const int count = rng.integer(1, 4);
      for (int i = 0; i < count * 20 && static_cast<int>(q.obstacles.size()) < count; ++i) {
        const Vec3 on = lerp(q.start, q.goal, rng.uniform(0.2, 0.8));
        const Ball b{on + Vec3{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)} *
                              (0.5 * scale.unit),
                     rng.uniform(0.2, 0.6) * scale.unit};
        const Ball grown = inflated(b, rc);
        if (contains(grown, q.start) || contains(grown, q.goal) || contains(b, q.focus)) continue;
        q.obstacles.push_back(b);
      }
      ++tally.withObstacles;
    }
    const std::string where = cs.name + " rc " + std::to_string(rc) + " query " +
                              std::to_string(k) + " strategy " + std::string(name(q.strategy)) +
                              " seed " + std::to_string(seed);
    ++tally.queries;
    const PlanResult r = planner.plan(q);
    if (r.status != PlanResult::Status::Ok) continue;
    ++tally.ok;
    const std::vector<Vec3> coarse = pathPoints(r.coarse);
    const SmoothedPath sm = smoothPath(r.coarse, smoothingContext(planner, q));
    CameraParams cp;
    cp.validator = &validator;
    cp.keepOut = q.obstacles;
    std::vector<Vec3> frames;
    for (const CameraFrame& f : followPath(sm.points, q.focus, cp))
      frames.push_back(f.position);
    // The camera arrives: its last frame within the camera radius of the goal (what `vtp
    // plan` reports as "reached_goal"), the default transition and settle time.
    ASSERT_FALSE(frames.empty()) << where;
    EXPECT_LE(distance(frames.back(), sm.points.back()), rc)
        << "camera of " << where << " ends " << distance(frames.back(), sm.points.back())
        << " from the goal (path length " << polylineLength(sm.points) << ")";

    const std::pair<const char*, const std::vector<Vec3>*> paths[] = {
        {"coarse", &coarse}, {"smoothed", &sm.points}, {"camera", &frames}};
    for (const auto& [label, path] : paths) {
      const double c = cgal.polyline(*path, 2.0 * rc);
      EXPECT_GE(c, rc - tolerance) << label << " path of " << where << ": CGAL clearance " << c;
      EXPECT_TRUE(inDomain(*path, map.domain)) << label << " path of " << where;
      // The certificate's static clearance agrees with CGAL's.
      const PathCertificate cert = certifyPath(validator, *path, {}, {});
      EXPECT_TRUE(cert.certified()) << label << " path of " << where << ": " << cert.message;
      EXPECT_NEAR(cert.clearanceStatic, c, 1e-9 * (1.0 + c)) << label << " path of " << where;
      if (q.obstacles.empty()) continue;
      const double gap = polylineBallGap(*path, q.obstacles);
      std::vector<Obstacle> moving;
      for (const Ball& b : q.obstacles)
        moving.push_back(Obstacle{b, {}, {}});
      const PathCertificate withObstacles = certifyPath(validator, *path, moving, {});
      if (q.strategy == Strategy::Hull) {
        EXPECT_GE(gap, rc - tolerance) << label << " path of " << where << " (hull)";
      }
      // Every strategy: the certificate flags a path exactly when the oracle finds it closer
      // than rc to an obstacle (up to rounding).
      if (gap < rc - tolerance) {
        EXPECT_FALSE(withObstacles.certified())
            << label << " path of " << where << ": oracle gap " << gap << ", certificate "
            << withObstacles.clearanceObstacles << " (static " << withObstacles.clearanceStatic
            << ")";
        ++tally.flagged;
      } else if (gap > rc + tolerance) {
        EXPECT_TRUE(withObstacles.certified()) << label << " path of " << where;
      }
    }
  }
}

class ClearanceContract : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(ClearanceContract, EveryReturnedPathKeepsTheCameraRadius) {
  const auto [sceneIndex, rc] = GetParam();
  const ContractScene& cs = contractScenes()[static_cast<std::size_t>(sceneIndex)];
  Tally tally;
  runContract(cs, rc, 34, tally);
  if (tally.queries == 0) return;  // skipped
  std::cout << cs.name << " rc " << rc << ": " << tally.ok << " of " << tally.queries
            << " queries found a path (" << tally.withObstacles << " with obstacles; "
            << tally.flagged << " obstacle contacts flagged)\n";
  // The contract must not hold vacuously.
  EXPECT_GE(tally.ok, tally.queries / 3) << cs.name << " rc " << rc;
}

INSTANTIATE_TEST_SUITE_P(
    AllScenes, ClearanceContract,
    ::testing::Combine(::testing::Range(0, 10), ::testing::Values(0.1, 0.2, 0.3)),
    [](const ::testing::TestParamInfo<std::tuple<int, double>>& p) {
      std::string n = contractScenes()[static_cast<std::size_t>(std::get<0>(p.param))].name;
      n = n.substr(0, n.find('.'));
      std::string out;
      for (char c : n)
        if (std::isalnum(static_cast<unsigned char>(c))) out += c;
      return out + "_rc" + std::to_string(static_cast<int>(std::lround(std::get<1>(p.param) * 10)));
    });

// Held-out scenes: VTP_CONTRACT_SCENES names mesh files (absolute paths, separated by ':')
// that the contract is checked on as on the shared ones, so a user can run it on their own
// scenes (docs/testing.md). Skipped when unset.
TEST(ClearanceContractHeldOut, ScenesNamedByTheEnvironment) {
  const char* list = std::getenv("VTP_CONTRACT_SCENES");
  if (list == nullptr || *list == '\0') GTEST_SKIP() << "VTP_CONTRACT_SCENES is not set";
  std::stringstream in(list);
  std::string file;
  while (std::getline(in, file, ':')) {
    if (file.empty()) continue;
    ASSERT_TRUE(std::filesystem::path(file).is_absolute()) << file << " is not an absolute path";
    ASSERT_TRUE(std::filesystem::exists(file)) << file << " does not exist";
    for (const double rc : {0.1, 0.2, 0.3}) {
      Tally tally;
      runContract(ContractScene{file, true}, rc, 34, tally);
      std::cout << file << " rc " << rc << ": " << tally.ok << " of " << tally.queries
                << " queries found a path (" << tally.withObstacles << " with obstacles; "
                << tally.flagged << " obstacle contacts flagged)\n";
      EXPECT_GE(tally.ok, tally.queries / 3) << file << " rc " << rc;
    }
  }
}

// A query whose camera radius exceeds the roadmap's is refused, naming both radii.
TEST(ClearanceContractRefusal, QueryAboveTheRoadmapsRadius) {
  const TriangleMesh mesh = makeProceduralScene("rooms", 1);
  const RayScene scene(mesh);
  SamplerParams p;
  p.coverage = 0.6;
  const Roadmap map = buildRoadmap(scene, mesh, p, 0.1, 0, 2);
  const Planner planner(map, scene);
  Query q;
  // Start and goal in one usable ball: a path exists for any camera the roadmap serves.
  q.start = map.spheres.front().center;
  q.goal = q.start + Vec3{0.5 * map.spheres.front().radius, 0.0, 0.0};
  q.focus = q.goal;
  q.cameraRadius = 0.2;
  const PlanResult r = planner.plan(q);
  EXPECT_EQ(r.status, PlanResult::Status::NoPath);
  EXPECT_NE(r.reason.find("camera radius 0.1"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("0.2"), std::string::npos) << r.reason;
  q.cameraRadius = 0.05;  // a smaller camera may use it
  const PlanResult smaller = planner.plan(q);
  EXPECT_EQ(smaller.status, PlanResult::Status::Ok) << smaller.reason;
}

// Flights with moving obstacles: every frame's move keeps rc from the geometry (CGAL).
TEST(ClearanceContractFlight, MovingObstaclesKeepStaticClearance) {
  const TriangleMesh mesh = makeProceduralScene("maze", 1);
  const RayScene scene(mesh);
  const oracle::CgalClearance cgal(mesh);
  SamplerParams p;
  p.rMin = 0.3;
  p.rMax = 1.5;
  p.coverage = 0.8;
  const double rc = 0.3;
  const Roadmap map = buildRoadmap(scene, mesh, p, rc, 4, 2);
  const Planner planner(map, scene);
  int flown = 0;
  for (int k = 0; k < 12; ++k) {
    Rng rng(1000 + static_cast<std::uint64_t>(k));
    Query q;
    q.start = map.spheres[rng.next() % map.spheres.size()].center;
    q.goal = map.spheres[rng.next() % map.spheres.size()].center;
    q.focus = map.spheres[rng.next() % map.spheres.size()].center;
    q.cameraRadius = rc;
    q.alpha = 2.0;
    q.strategy = kAllStrategies[k % 5];
    std::vector<Obstacle> moving;
    for (int i = 0; i < 3; ++i) {
      Obstacle o;
      o.ball = Ball{lerp(q.start, q.goal, rng.uniform(0.3, 0.7)), 0.4};
      o.velocity = Vec3{rng.uniform(-0.5, 0.5), 0.0, rng.uniform(-0.5, 0.5)};
      if (contains(inflated(o.ball, rc), q.start)) continue;
      moving.push_back(o);
    }
    FlightParams fp;
    fp.playTime = 6.0;
    fp.duration = 6.0;
    const FlightResult f = fly(planner, q, moving, fp);
    if (!f.started) continue;
    ++flown;
    std::vector<Vec3> frames;
    for (const CameraFrame& c : f.frames)
      frames.push_back(c.position);
    const double c = cgal.polyline(frames, 2.0 * rc);
    EXPECT_GE(c, rc - 1e-9) << "flight " << k << " seed " << 1000 + k << ": CGAL clearance " << c;
    EXPECT_TRUE(inDomain(frames, map.domain)) << "flight " << k;
  }
  EXPECT_GE(flown, 6);
}

// A point of a roadmap sphere is in free space (the sphere holds no geometry, its centre was
// sampled outside), whatever the inside vote of RayScene::inside says there: five rays'
// majority, which the open meshes of real scenes fool. Such a start or goal is planned from.
TEST(ClearanceContractPoints, APointInARoadmapSphereIsNeverInsideGeometry) {
  int fooled = 0;
  for (const ContractScene& cs : contractScenes()) {
    if (!cs.file) continue;
    TriangleMesh mesh;
    if (!contractMesh(cs, mesh)) continue;
    const RayScene scene(mesh);
    const SceneScale scale = measureSceneScale(scene, mesh.bounds());
    const double rc = 0.2 * scale.unit;
    const Roadmap map = contractRoadmap(cs, mesh, scene, rc);
    const Planner planner(map, scene);
    Rng rng(std::hash<std::string>{}(cs.name));
    for (int k = 0; k < 4000; ++k) {
      const Ball& b = map.spheres[rng.next() % map.spheres.size()];
      Vec3 d{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
      if (!(length(d) > 1e-3) || length(d) > 1.0) continue;
      const Vec3 p = b.center + d * b.radius;
      if (!scene.inside(p)) continue;
      ++fooled;
      Query q;
      q.start = p;
      q.goal = b.center;
      q.focus = b.center;
      q.cameraRadius = rc;
      const PlanResult r = planner.plan(q);
      EXPECT_NE(r.why, NoPathReason::StartInsideGeometry)
          << cs.name << " point " << p.x << ", " << p.y << ", " << p.z << " of sphere centre "
          << b.center.x << ", " << b.center.y << ", " << b.center.z << ": " << r.reason;
      q.start = b.center;
      q.goal = p;
      EXPECT_NE(planner.plan(q).why, NoPathReason::GoalInsideGeometry) << cs.name;
    }
  }
  std::cout << fooled << " points of roadmap spheres the inside vote calls inside\n";
  EXPECT_GT(fooled, 0) << "the test would hold vacuously";
}

// No frame-to-frame move of the camera longer than twice the carrot's top step on the first
// leg (the ease's peak speed, 1.875 L / duration, floored at 4 rc a second, flight.h). A
// camera freed after an obstacle had held it back jumped up to 18 times that in one frame.
void expectNoJump(const std::vector<Vec3>& frames, const FlightResult& f, const FlightParams& fp,
                  double rc, double unit, const std::string& where) {
  const double top =
      std::max(1.875 * polylineLength(f.firstPath) / fp.duration, 4.0 * std::max(rc, 0.1 * unit));
  const double allowed = 2.0 * top / fp.frameRate;
  double longest = 0.0;
  std::size_t at = 0;
  for (std::size_t i = 1; i < frames.size(); ++i)
    if (distance(frames[i], frames[i - 1]) > longest) {
      longest = distance(frames[i], frames[i - 1]);
      at = i;
    }
  EXPECT_LE(longest, allowed * (1.0 + 1e-9))
      << where << ": the camera jumps " << longest << " into frame " << at << " (at most "
      << allowed << ", twice the carrot's top step)";
}

// A flight's query: start and goal at free points of one component, a free focus, alpha 2,
// the k-th strategy.
Query flightQuery(const RayScene& scene, const Roadmap& map, double rc, int k, Rng& rng) {
  Query q;
  q.start = queryPoint(scene, map, rc, rng);
  q.goal = queryPoint(scene, map, rc, rng);
  const long component = componentAt(map, q.start);
  for (int tries = 0; tries < 50 && component >= 0 && componentAt(map, q.goal) != component;
       ++tries)
    q.goal = queryPoint(scene, map, rc, rng);
  q.focus = queryPoint(scene, map, rc, rng);
  q.alpha = 2.0;
  q.cameraRadius = rc;
  q.strategy = kAllStrategies[static_cast<std::size_t>(k % 5)];
  return q;
}

// Flights on every scene, without obstacles and past still ones, transitions of 0.5 to 8 s:
// every replan finds a path, the camera arrives (within rc of the goal, 3 s after the
// transition) and every frame keeps rc (CGAL). A camera that fell behind the carrot's place at a
// replan, around a corner, had stayed there for every later frame (maze-small, --time 2: 2.4 m
// short).
class FlightContract : public ::testing::TestWithParam<int> {
 protected:
  // The scene, its roadmap at rc 0.2 of the scene's unit, and the oracle, for every flight.
  void SetUp() override {
    cs_ = &contractScenes()[static_cast<std::size_t>(GetParam())];
    if (!contractMesh(*cs_, mesh_)) GTEST_SKIP() << cs_->name << " is absent";
    scene_ = std::make_unique<RayScene>(mesh_);
    cgal_ = std::make_unique<oracle::CgalClearance>(mesh_);
    scale_ = measureSceneScale(*scene_, mesh_.bounds());
    rc_ = 0.2 * scale_.unit;
    map_ = contractRoadmap(*cs_, mesh_, *scene_, rc_);
    ASSERT_FALSE(map_.spheres.empty()) << cs_->name;
    planner_ = std::make_unique<Planner>(map_, *scene_);
  }
  const ContractScene* cs_ = nullptr;
  TriangleMesh mesh_;
  std::unique_ptr<RayScene> scene_;
  std::unique_ptr<oracle::CgalClearance> cgal_;
  SceneScale scale_;
  double rc_ = 0.0;
  Roadmap map_;
  std::unique_ptr<Planner> planner_;
};

TEST_P(FlightContract, TheCameraArrives) {
  const ContractScene& cs = *cs_;
  const RayScene& scene = *scene_;
  const oracle::CgalClearance& cgal = *cgal_;
  const SceneScale& scale = scale_;
  const double rc = rc_;
  const Roadmap& map = map_;
  const Planner& planner = *planner_;
  const double durations[] = {0.5, 1.5, 4.0, 8.0};
  int flown = 0;
  for (int k = 0; k < 8; ++k) {
    const std::uint64_t seed =
        std::hash<std::string>{}(cs.name) ^ (77u + static_cast<std::uint64_t>(k));
    Rng rng(seed);
    const Query q = flightQuery(scene, map, rc, k, rng);
    std::vector<Obstacle> still;
    if (k % 2 == 1) {
      for (int i = 0; i < 40 && still.size() < 2; ++i) {
        const Ball b{lerp(q.start, q.goal, rng.uniform(0.2, 0.8)),
                     rng.uniform(0.2, 0.5) * scale.unit};
        const Ball grown = inflated(b, rc);
        if (contains(grown, q.start) || contains(grown, q.goal) || contains(b, q.focus)) continue;
        still.push_back(Obstacle{b, {}, {}});
      }
    }
    FlightParams fp;
    fp.duration = durations[k % 4];
    fp.playTime = fp.duration + 3.0;
    const FlightResult f = fly(planner, q, still, fp);
    if (!f.started) continue;
    ++flown;
    std::vector<Vec3> frames;
    for (const CameraFrame& c : f.frames)
      frames.push_back(c.position);
    const std::string where = cs.name + " flight " + std::to_string(k) + " (" +
                              std::to_string(still.size()) + " still obstacles, transition " +
                              std::to_string(fp.duration) + " s) seed " + std::to_string(seed);
    // The obstacles stand still, so the path being flown is a way on from every carrot: each
    // replan finds one (a carrot passing an obstacle at rc had every connection blocked).
    EXPECT_EQ(f.failedReplans, 0) << where << ": " << f.failedReplans << " of " << f.replans
                                  << " replans found no path";
    EXPECT_LE(distance(frames.back(), q.goal), rc)
        << where << ": the camera ends " << distance(frames.back(), q.goal) << " from the goal";
    const double c = cgal.polyline(frames, 2.0 * rc);
    EXPECT_GE(c, rc - 1e-9 * length(map.domain.size())) << where << ": CGAL clearance " << c;
    EXPECT_TRUE(inDomain(frames, map.domain)) << where;
    expectNoJump(frames, f, fp, rc, planner.lengthUnit(), where);
  }
  EXPECT_GE(flown, 4) << cs.name;
}

// Flights past three moving obstacles on every scene (6 s transitions, 3 s to settle):
// every frame keeps rc from the geometry (CGAL) and stays in the domain, and a camera no
// obstacle ran into arrives. A camera held back by an obstacle moving along its corridor had
// followed a path from the carrot, far ahead, through the obstacle, and ended up to 20 m short
// (hospital); it now replans from where it is. (An obstacle can run into a camera that has
// no way out: `vtp plan` then reports obstacle_hit, so such flights are counted, at most 2 a
// scene, and their arrival not judged.)
TEST_P(FlightContract, TheCameraKeepsItsRadiusPastMovingObstacles) {
  const ContractScene& cs = *cs_;
  const RayScene& scene = *scene_;
  const oracle::CgalClearance& cgal = *cgal_;
  const SceneScale& scale = scale_;
  const double rc = rc_;
  const Roadmap& map = map_;
  const Planner& planner = *planner_;
  int flown = 0, runInto = 0;
  for (int k = 0; k < 16; ++k) {
    const std::uint64_t seed =
        std::hash<std::string>{}(cs.name) ^ (177u + static_cast<std::uint64_t>(k));
    Rng rng(seed);
    const Query q = flightQuery(scene, map, rc, k, rng);
    std::vector<Obstacle> moving;
    for (int i = 0; i < 40 && moving.size() < 3; ++i) {
      Obstacle o;
      o.ball =
          Ball{lerp(q.start, q.goal, rng.uniform(0.2, 0.8)), rng.uniform(0.2, 0.5) * scale.unit};
      o.velocity =
          Vec3{rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(-0.1, 0.1)} * scale.unit;
      const Ball grown = inflated(o.ball, rc);
      if (contains(grown, q.start) || contains(grown, q.goal)) continue;
      moving.push_back(o);
    }
    FlightParams fp;
    fp.duration = 6.0;
    fp.playTime = 9.0;
    const FlightResult f = fly(planner, q, moving, fp);
    if (!f.started) continue;
    ++flown;
    std::vector<Vec3> frames;
    double nearest = std::numeric_limits<double>::infinity();  // camera to an obstacle's surface
    for (const CameraFrame& c : f.frames) {
      frames.push_back(c.position);
      for (const Ball& b : obstaclesAt(moving, c.t))
        nearest = std::min(nearest, distance(c.position, b.center) - b.radius);
    }
    const std::string where = cs.name + " flight " + std::to_string(k) + " seed " +
                              std::to_string(seed) + " (" + std::to_string(f.cameraReplans) +
                              " replans from the camera)";
    const double c = cgal.polyline(frames, 2.0 * rc);
    EXPECT_GE(c, rc - 1e-9 * length(map.domain.size())) << where << ": CGAL clearance " << c;
    EXPECT_TRUE(inDomain(frames, map.domain)) << where;
    expectNoJump(frames, f, fp, rc, planner.lengthUnit(), where);
    if (nearest < rc) {
      ++runInto;
      continue;
    }
    EXPECT_LE(distance(frames.back(), q.goal), rc)
        << where << ": the camera ends " << distance(frames.back(), q.goal) << " from the goal";
  }
  std::cout << cs.name << ": " << flown << " flights, " << runInto
            << " with an obstacle closer than rc to the camera\n";
  EXPECT_GE(flown, 8) << cs.name;
  // Few: a camera an obstacle closes in on gives way, and a replan keeps rc from where each
  // obstacle goes until the next one (of the 139 flights: 16 on 6199e03, 9 with the first, 4
  // with both). An obstacle can still run into a camera that has no way out.
  EXPECT_LE(runInto, 2) << cs.name << ": " << runInto << " of " << flown
                        << " cameras an obstacle came within rc of";
}

INSTANTIATE_TEST_SUITE_P(AllScenes, FlightContract, ::testing::Range(0, 10),
                         [](const ::testing::TestParamInfo<int>& p) {
                           std::string n = contractScenes()[static_cast<std::size_t>(p.param)].name;
                           std::string out;
                           for (char c : n.substr(0, n.find('.')))
                             if (std::isalnum(static_cast<unsigned char>(c))) out += c;
                           return out;
                         });

}  // namespace
}  // namespace vtp
