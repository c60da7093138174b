// Search: attaching start and goal to the graph, and validating the query (search.h).

#include "search.h"

#include "vtp/roadmap/scene_scale.h"

namespace vtp::detail {

std::vector<Attachment> Search::attach(const Vec3& p, bool isStart) {
  std::vector<Attachment> out;
  const std::uint32_t P = impl_.portalCount;
  const std::uint32_t self = isStart ? P : P + 1;
  auto add = [&](std::uint32_t portal, std::uint32_t sphere) {
    const Disk& d = map_.portals[portal].disk;
    const Connection c = PointCircle{p, d};
    int step = 0;
    const int blocker = blockingObstacle(c, sphere, &step);
    Attachment a;
    a.portal = portal;
    a.sphere = sphere;
    a.blocked = blocker >= 0;
    // Outside every sphere: v_static of the portal's parent sphere nearer to the point.
    std::uint32_t vs = sphere;
    if (vs == kNoIndex) {
      const Portal& po = map_.portals[portal];
      vs = distance(map_.spheres[po.sphereA].center, p) <=
                   distance(map_.spheres[po.sphereB].center, p)
               ? po.sphereA
               : po.sphereB;
    }
    const Segment seg{p, d.center};
    const Ball region{(p + d.center) * 0.5, 0.5 * distance(p, d.center)};
    const double pen = a.blocked ? 1.0 : penalty(seg, sphere, &region);
    const double v = vStatic(vs) * pen;
    a.cost = distance(p, d.center) * costPerMetre(q_.alpha, v);
    recordEdge(isStart ? self : portal, isStart ? portal : self, sphere, blocker, step, pen);
    out.push_back(a);
  };
  // Every portal of every sphere containing p (sphere order, then portal order).
  bool contained = false;
  for (const std::uint32_t s : impl_.spheresContaining(p)) {
    contained = true;
    for (std::uint32_t i = impl_.spherePortalBegin[s]; i < impl_.spherePortalBegin[s + 1]; ++i)
      add(impl_.spherePortals[i], s);
  }
  if (contained || P == 0) return out;
  // Outside every sphere: the nearest portals in clear straight view.
  std::vector<std::pair<double, std::uint32_t>> byDistance;
  byDistance.reserve(P);
  for (std::uint32_t k = 0; k < P; ++k)
    byDistance.emplace_back(distanceSquared(map_.portals[k].disk.center, p), k);
  const std::size_t m = std::min<std::size_t>(kAttachCandidates, byDistance.size());
  std::partial_sort(byDistance.begin(), byDistance.begin() + static_cast<std::ptrdiff_t>(m),
                    byDistance.end());
  int added = 0;
  for (std::size_t i = 0; i < m && added < kAttachPortals; ++i) {
    const std::uint32_t k = byDistance[i].second;
    if (!validator_.segmentValid(p, map_.portals[k].disk.center)) continue;
    add(k, kNoIndex);
    ++added;
  }
  return out;
}

bool Search::validate() {
  const std::string units = lengthUnitName(impl_.lengthUnit);
  // Finite and within the documented coordinate limit (Embree's float rays assert beyond
  // about 1.8e18).
  auto finite = [](const Vec3& v) {
    return isFinite(v) && std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate &&
           std::abs(v.z) <= kMaxCoordinate;
  };
  if (!finite(q_.focus) || !finite(q_.start) || !finite(q_.goal)) {
    fail(NoPathReason::InvalidQuery,
         "invalid query: focus, start and goal must be finite points within +-1e9");
    return false;
  }
  if (!(q_.alpha >= 0.0) || !(q_.alpha <= kMaxAlpha)) {
    fail(NoPathReason::InvalidQuery, "invalid query: alpha must be a number in [0, 1e6]");
    return false;
  }
  if (!(q_.cameraRadius >= 0.0) || !std::isfinite(q_.cameraRadius)) {
    fail(NoPathReason::InvalidQuery,
         "invalid query: the camera radius must be a finite number >= 0");
    return false;
  }
  if (q_.cameraRadius > map_.cameraRadius) {
    fail(NoPathReason::CameraRadiusAboveMap,
         "the roadmap was built for camera radius " + fmt(map_.cameraRadius) + " " + units +
             " and serves queries up to that radius; the query's camera radius is " +
             fmt(q_.cameraRadius) + " " + units + " (build a roadmap for it)");
    return false;
  }
  for (std::size_t k = 0; k < q_.obstacles.size(); ++k) {
    const Ball& b = q_.obstacles[k];
    if (!finite(b.center) || !(b.radius >= 0.0) || !(b.radius <= kMaxCoordinate)) {
      fail(NoPathReason::InvalidQuery, "invalid query: obstacle " + std::to_string(k) +
                                           " needs a finite center and a finite radius >= 0");
      return false;
    }
  }
  const RayScene& scene = impl_.scene;
  const double rc = q_.cameraRadius;
  // A point in a roadmap sphere is in the planner's own free space: the sphere holds no
  // geometry, so all its points are on its centre's side, and the centre was sampled outside
  // (SPEC 2.1, by the same vote). So the five rays' majority vote of RayScene::inside, which
  // a mesh that is not closed can fool point by point, is not asked there again (on
  // willowgarage_office it called points of the roadmap's own spheres "inside geometry", and
  // a flight's replans from its carrot failed). Where the vote was fooled at a centre (a
  // closed solid amid open geometry), the roadmap itself holds that space, and so does this.
  const auto inside = [&](const Vec3& p) {
    return impl_.spheresContaining(p).empty() && scene.inside(p);
  };
  if (inside(q_.focus)) {
    fail(NoPathReason::FocusInsideGeometry, "focus " + pointText(q_.focus) + " is inside geometry");
    return false;
  }
  const std::pair<const char*, Vec3> ends[] = {{"start", q_.start}, {"goal", q_.goal}};
  for (const auto& [label, p] : ends) {
    const bool start = label == ends[0].first;
    if (!(start && q_.startInFreeSpace) && inside(p)) {
      fail(start ? NoPathReason::StartInsideGeometry : NoPathReason::GoalInsideGeometry,
           std::string(label) + " " + pointText(p) + " is inside geometry");
      return false;
    }
    if (rc > 0.0) {
      const double d = scene.distanceToGeometry(p, rc);
      if (d < rc) {
        fail(start ? NoPathReason::StartNearGeometry : NoPathReason::GoalNearGeometry,
             std::string(label) + " " + pointText(p) + " is " + fmt(d) + " " + units +
                 " from the geometry, closer than the camera radius " + fmt(rc) + " " + units +
                 ": move it at least " + fmt(rc - d) + " " + units + " farther away");
        return false;
      }
    }
    if (!map_.domain.empty() && !map_.domain.contains(p)) {
      fail(start ? NoPathReason::StartOutsideDomain : NoPathReason::GoalOutsideDomain,
           std::string(label) + " " + pointText(p) + " is outside the roadmap's domain " +
               pointText(map_.domain.lo) + " to " + pointText(map_.domain.hi));
      return false;
    }
  }
  for (const auto& [label, p] : ends) {
    for (std::size_t k = 0; k < inflated_.size(); ++k) {
      if (distance(inflated_[k].center, p) < inflated_[k].radius) {
        fail(label == ends[0].first ? NoPathReason::StartInsideObstacle
                                    : NoPathReason::GoalInsideObstacle,
             std::string(label) + " " + pointText(p) + " is inside obstacle " + std::to_string(k) +
                 " (inflated by the camera radius)");
        return false;
      }
    }
  }
  return true;
}

void Search::relaxGroup(std::uint32_t u, double gu, std::uint32_t sphere, std::uint32_t begin,
                        std::uint32_t end) {
  if (begin == end) return;
  const SphereLists& l = listsOf(sphere);
  SearchScratch& sc = scratch_;
  const detail::PlannerIndex::Adjacent* adjacent = impl_.adjacent.data();
  if (l.simple() && record_ == nullptr) {
    // No obstacle meets the sphere and no frustum reaches it: every edge costs its length
    // times the sphere's factor (the common case, kept tight).
    std::uint64_t tested = 0;
    NodeState* nodes = sc.nodes();
    const std::uint32_t generation = sc.generation();
    const double factor = l.factor;
    const std::uint8_t uniformSphere = impl_.sphereMetric[sphere];  // uniform() holds else
    for (std::uint32_t i = begin; i < end; ++i) {
      const detail::PlannerIndex::Adjacent& e = adjacent[i];
      NodeState& n = SearchScratch::reset(nodes[e.other], generation);
      if (n.closed) continue;
      ++tested;
      relax(u, gu, e.other, n, e.length * factor, uniformSphere);
    }
    result_.edgesTested += tested;
    return;
  }
  const double vs = vStatic(sphere);
  const std::uint8_t uniformSphere = uniform(sphere, l, vs) ? 1 : 0;
  for (std::uint32_t i = begin; i < end; ++i) {
    const detail::PlannerIndex::Adjacent& e = adjacent[i];
    const std::uint32_t v = e.other;
    NodeState& n = sc.node(v);
    if (n.closed) continue;
    int step = 0;
    const int blocker = blockingObstacleForEdge(e.edge, sphere, &step);
    double pen = 1.0;
    if (blocker < 0 && l.frustumBegin != l.frustumEnd)
      pen = penalty(Segment{impl_.centers[u], impl_.centers[v]}, sphere, nullptr);
    recordEdge(impl_.order[u], impl_.order[v], sphere, blocker, step, pen);
    if (blocker >= 0) continue;
    relax(u, gu, v, n, e.length * (1.0 + q_.alpha * (1.0 - vs * pen)), uniformSphere);
  }
}

}  // namespace vtp::detail
