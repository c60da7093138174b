#include "vtp/planning/planner.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <optional>
#include <queue>
#include <span>
#include <sstream>
#include <string>
#include <type_traits>

#include "search.h"
#include "vtp/geometry/ccc.h"
#include "vtp/geometry/double2.h"
#include "vtp/planning/open_set.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/scene/aabb.h"
#include "vtp/scene/motion_validator.h"
#include "vtp/support/input_limits.h"
#include "vtp/visibility/visibility_table.h"

namespace vtp {

std::vector<ShadowFrustum> shadowFrusta(const Vec3& focus, const std::vector<Ball>& obstacles) {
  std::vector<ShadowFrustum> out;
  out.reserve(obstacles.size());
  for (const Ball& b : obstacles) {
    if (auto s = makeShadowFrustum(focus, b)) out.push_back(*s);
  }
  return out;
}

struct Planner::Impl : detail::PlannerIndex {
  using PlannerIndex::PlannerIndex;
};

Planner::Planner(const Roadmap& roadmap, const RayScene& scene)
    : impl_(std::make_unique<Impl>(roadmap, scene)),
      lengthUnit_(measureSceneScale(scene, roadmap.domain, roadmap.params.seed).unit) {
  impl_->lengthUnit = lengthUnit_;
}
Planner::~Planner() = default;

const Roadmap& Planner::roadmap() const {
  return impl_->map;
}
const RayScene& Planner::scene() const {
  return impl_->scene;
}
std::string_view name(NoPathReason r) {
  switch (r) {
    case NoPathReason::None:
      return "none";
    case NoPathReason::InvalidQuery:
      return "invalid_query";
    case NoPathReason::CameraRadiusAboveMap:
      return "camera_radius_above_roadmap";
    case NoPathReason::FocusInsideGeometry:
      return "focus_inside_geometry";
    case NoPathReason::StartInsideGeometry:
      return "start_inside_geometry";
    case NoPathReason::GoalInsideGeometry:
      return "goal_inside_geometry";
    case NoPathReason::StartNearGeometry:
      return "start_near_geometry";
    case NoPathReason::GoalNearGeometry:
      return "goal_near_geometry";
    case NoPathReason::StartOutsideDomain:
      return "start_outside_domain";
    case NoPathReason::GoalOutsideDomain:
      return "goal_outside_domain";
    case NoPathReason::StartInsideObstacle:
      return "start_inside_obstacle";
    case NoPathReason::GoalInsideObstacle:
      return "goal_inside_obstacle";
    case NoPathReason::StartNotConnected:
      return "start_not_connected";
    case NoPathReason::GoalNotConnected:
      return "goal_not_connected";
    case NoPathReason::StartBlocked:
      return "start_blocked";
    case NoPathReason::GoalBlocked:
      return "goal_blocked";
    case NoPathReason::DifferentComponents:
      return "different_components";
    case NoPathReason::ObstaclesBlockEveryPath:
      return "obstacles_block_every_path";
  }
  return "unknown";
}

std::uint32_t Planner::focusSphere(const Vec3& p) const {
  return impl_->focusSphere(p);
}

PlanResult Planner::plan(const Query& q, SearchRecord* record) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  thread_local detail::SearchScratch scratch;
  detail::Search search(*impl_, q, record, result, scratch);
  search.run();
  result.searchMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace vtp
