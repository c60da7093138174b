// The camera stage rendered off screen: the second view (what the camera sees) shows the
// focus as a mark of a few pixels (its ball filled the view as the camera came near), and the
// step line says when the camera ends short of the goal.
#include <gtest/gtest.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "coarse_maze.h"
#include "vtp/camera/camera_controller.h"
#include "vtp/flight/flight.h"
#include "vtp/io/png_image.h"
#include "vtp/planning/planner.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/smoothing/smoother.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/plan_view.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {
namespace {

// The share of the bottom-left inset (a third of the width and height; below its title, which
// is magenta when the focus is hidden) drawn in the focus mark's reddish purple (#CC79A7, lit
// or not: red and blue well above green).
double focusShareOfTheInset(const RgbImage& img) {
  int pink = 0, total = 0;
  const int w = img.width * 34 / 100, h = img.height * 34 / 100;
  for (int y = img.height - h * 8 / 10; y < img.height - 4; ++y)
    for (int x = 4; x < w - 4; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      pink += p[0] > p[1] + 50 && p[2] > p[1] + 25 ? 1 : 0;
      ++total;
    }
  return total > 0 ? static_cast<double>(pink) / total : 0.0;
}

TEST(CameraStage, TheFocusIsAMarkInTheCameraViewAndAShortFlightIsNamed) {
  const testing_support::CoarseMaze maze;
  const RayScene scene(maze.mesh);
  const Planner planner(*maze.map, scene);
  // Start and goal: sphere centres of the largest component farthest apart along x.
  const Roadmap& map = *maze.map;
  std::vector<std::size_t> size(map.componentCount, 0);
  for (const std::uint32_t c : map.component)
    ++size[c];
  const auto biggest =
      static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  std::uint32_t lo = 0, hi = 0;
  bool first = true;
  for (std::size_t k = 0; k < map.portals.size(); ++k) {
    if (map.component[k] != biggest) continue;
    for (const std::uint32_t s : {map.portals[k].sphereA, map.portals[k].sphereB}) {
      if (first || map.spheres[s].center.x < map.spheres[lo].center.x) lo = s;
      if (first || map.spheres[s].center.x > map.spheres[hi].center.x) hi = s;
      first = false;
    }
  }
  auto plan = std::make_shared<PlanRecords>();
  Query& q = plan->query;
  q.start = map.spheres[lo].center;
  q.goal = map.spheres[hi].center;
  q.cameraRadius = 0.1;
  q.focus = q.goal;  // for the plan; then on the path, which the camera flies through
  plan->result = planner.plan(q, &plan->search);
  ASSERT_EQ(plan->result.status, PlanResult::Status::Ok) << plan->result.reason;
  plan->smoothed = smoothPath(plan->result.coarse, smoothingContext(planner, q));
  const MotionValidator validator(scene, maze.map->domain, q.cameraRadius);
  CameraParams cp;
  cp.validator = &validator;
  plan->frames = followPath(plan->smoothed.points, q.focus, cp);
  ASSERT_GT(plan->frames.size(), 10u);

  RoadmapView base;
  base.setScene(maze.mesh, maze.map->domain, "maze");
  base.setRoadmap(maze.map);
  PlanView view(base);
  view.setShown(true);
  view.setPlan(plan);
  view.setStage(PlanStage::Camera);
  // The focus on the smoothed path, a third of the way: the camera passes through it.
  q.focus = pointAtArcLength(plan->smoothed.points, polylineLength(plan->smoothed.points) / 3.0);
  plan->frames = followPath(plan->smoothed.points, q.focus, cp);
  view.setPlan(plan);
  const std::string png =
      (std::filesystem::temp_directory_path() / "vtp_camera_stage_test.png").string();
  double most = 0.0;
  int at = 0;
  for (int step = 0; step <= view.lastStep(); step += 6) {
    view.setStep(step);
    base.resetCamera(800.0 / 600.0, 800);
    renderToPng(base, view, 800, 600, png);
    const double share = focusShareOfTheInset(readPng(png));
    if (share > most) most = share, at = step;
  }
  // The focus's ball filled the camera's view as the camera came near it (a third of the
  // inset and more); its mark of fixed size in pixels takes a few pixels.
  EXPECT_LT(most, 0.01) << "frame " << at << ": the focus covers " << most * 100
                        << " % of the camera view";
  EXPECT_GT(most, 0.0) << "the focus's mark is never seen";
  view.setStep(view.lastStep());
  EXPECT_EQ(view.stepText().find("from the goal"), std::string::npos) << view.stepText();
  // Frames that stop early: the step line says how far from the goal the camera ends.
  plan->frames.resize(plan->frames.size() / 5);
  view.setPlan(plan);
  view.setStep(view.lastStep());
  const double away = distance(plan->frames.back().position, q.goal);
  ASSERT_GT(away, 2.0 * q.cameraRadius);
  EXPECT_NE(view.stepText().find("the camera ends"), std::string::npos) << view.stepText();
  EXPECT_NE(view.stepText().find("from the goal, not at it"), std::string::npos) << view.stepText();
  std::filesystem::remove(png);
}

// The plan stages say what vtp plan notes of the focus: outside the roadmap's domain (a
// drag had taken it below the floor, nothing said: a new user's trial), or held by an
// obstacle, which then casts no shadow.
TEST(PlanStages, TheFocusOutsideTheDomainOrInAnObstacleIsNoted) {
  const testing_support::CoarseMaze maze;
  const RayScene scene(maze.mesh);
  const Planner planner(*maze.map, scene);
  const Roadmap& map = *maze.map;
  RoadmapView base;
  base.setScene(maze.mesh, map.domain, "maze");
  base.setRoadmap(maze.map);
  PlanView view(base);
  view.setShown(true);
  view.setStage(PlanStage::Search);
  const auto planned = [&](const Query& q) {
    auto plan = std::make_shared<PlanRecords>();
    plan->query = q;
    plan->result = planner.plan(q, &plan->search);
    view.setPlan(plan);
    return view.countsText();
  };
  Query q;
  q.start = map.spheres.front().center;
  q.goal = map.spheres.front().center;
  q.cameraRadius = 0.1;
  q.focus = map.spheres.back().center;
  EXPECT_EQ(planned(q).find("note:"), std::string::npos) << view.countsText();
  q.focus.y = map.domain.lo.y - 0.25;
  EXPECT_NE(planned(q).find("note: the focus is outside the roadmap's domain"), std::string::npos)
      << view.countsText();
  q.focus = map.spheres.back().center;
  q.obstacles = {Ball{q.focus, 0.2}};
  EXPECT_NE(planned(q).find("O0 holds the focus"), std::string::npos) << view.countsText();
}

}  // namespace
}  // namespace vtp

namespace vtp {
namespace {

// Thousands of obstacles are drawn as one layer, and only the first ones are labelled: 10,000
// obstacles as separate actors and labels took 147 s and 3.5 GB to show one picture (the
// hostile campaign). Counted: the props in the view's two renderers stay few however many
// obstacles there are, in the plan stages and in a flight's camera stage.
TEST(PlanStages, ThousandsOfObstaclesAreOneLayerWithTheFirstLabelled) {
  const testing_support::CoarseMaze maze;
  const Roadmap& map = *maze.map;
  RoadmapView base;
  base.setScene(maze.mesh, map.domain, "maze");
  base.setRoadmap(maze.map);
  PlanView view(base);
  view.setShown(true);
  auto props = [&]() {
    return base.renderer()->GetViewProps()->GetNumberOfItems() +
           base.labelRenderer()->GetViewProps()->GetNumberOfItems();
  };
  auto plan = std::make_shared<PlanRecords>();
  plan->query.start = map.spheres.front().center;
  plan->query.goal = map.spheres.back().center;
  plan->query.focus = map.spheres[map.spheres.size() / 2].center;
  plan->query.cameraRadius = 0.1;
  view.setPlan(plan);
  view.setStage(PlanStage::Search);
  const int without = props();
  const Vec3 lo = map.domain.lo, span = map.domain.size();
  for (int k = 0; k < 2000; ++k) {
    const double u = (k % 47) / 47.0, v = (k % 31) / 31.0, w = (k % 13) / 13.0;
    Obstacle o;
    o.ball = {lo + Vec3{u * span.x, v * span.y, w * span.z}, 0.05};
    o.velocity = {0.1, 0.0, 0.0};
    plan->obstacles.push_back(o);
    plan->query.obstacles.push_back(o.ball);
  }
  for (const PlanStage stage : {PlanStage::Search, PlanStage::Obstacles, PlanStage::Camera}) {
    if (stage == PlanStage::Camera) {  // a flight's frames: the obstacles where they are then
      CameraFrame f;
      f.position = f.target = plan->query.start;
      f.lookAt = plan->query.focus;
      plan->flightFrames = {f, f};
      plan->flightFrames[1].t = 1.0;
      plan->result.status = PlanResult::Status::Ok;
    }
    view.setPlan(plan);
    view.setStage(stage);
    view.setStep(view.lastStep());
    const int with = props();
    EXPECT_LT(with - without, 3 * 64 + 10)
        << stageName(stage) << ": " << with - without << " props for 2000 obstacles";
  }
}

}  // namespace
}  // namespace vtp
