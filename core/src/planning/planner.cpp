#include "vtp/planning/planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <sstream>
#include <string>

#include "vtp/geometry/ccc.h"

namespace vtp {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

std::string pointText(const Vec3& p) {
  return "(" + fmt(p.x) + ", " + fmt(p.y) + ", " + fmt(p.z) + ")";
}

// One open-set entry; ordered by f, then g, then node index (smallest first).
struct OpenEntry {
  double f = 0.0;
  double g = 0.0;
  std::uint32_t node = 0;
  bool operator>(const OpenEntry& o) const {
    if (f != o.f) return f > o.f;
    if (g != o.g) return g > o.g;
    return node > o.node;
  }
};

// An attachment edge (start to portal, portal to goal, start to goal), tested up front.
struct Attachment {
  std::uint32_t portal = kNoIndex;  // kNoIndex for the direct start-goal edge
  std::uint32_t sphere = kNoIndex;  // parent sphere, kNoIndex outside every sphere
  double cost = kInf;
  bool blocked = false;
};

// Whether frustum s can reach ball b at all: b extends beyond the near plane and its
// angular extent from the apex overlaps the cone's. Conservative (never rejects wrongly).
bool frustumMayReach(const ShadowFrustum& s, const Ball& b) {
  const Vec3 d = b.center - s.cone.vertex;
  if (dot(s.cone.axis, d) + b.radius < s.nearOffset) return false;
  const double dist = length(d);
  if (dist <= b.radius) return true;
  const double ballAngle = std::asin(std::min(1.0, b.radius / dist));
  const double coneAngle = std::acos(std::clamp(s.cone.cosHalfAngle, -1.0, 1.0));
  if (ballAngle + coneAngle >= std::numbers::pi) return true;
  const double between = std::acos(std::clamp(dot(s.cone.axis, d) / dist, -1.0, 1.0));
  return between <= ballAngle + coneAngle + 1e-9;
}

}  // namespace

std::vector<ShadowFrustum> shadowFrusta(const Vec3& focus, const std::vector<Ball>& obstacles) {
  std::vector<ShadowFrustum> out;
  out.reserve(obstacles.size());
  for (const Ball& b : obstacles) {
    if (auto s = makeShadowFrustum(focus, b)) out.push_back(*s);
  }
  return out;
}

namespace detail {

// The planner's query-independent index of the roadmap (Planner::Impl).
struct PlannerIndex {
  const Roadmap& map;
  const RayScene& scene;
  std::uint32_t portalCount = 0;
  // Portals of each sphere (CSR), adjacency of each portal (CSR: edge index, other portal).
  std::vector<std::uint32_t> spherePortalBegin, spherePortals;
  struct Adjacent {
    std::uint32_t edge;
    std::uint32_t other;
  };
  std::vector<std::uint32_t> adjacentBegin;
  std::vector<Adjacent> adjacent;
  std::vector<PreparedCcc> prepared;  // one per roadmap edge

  PlannerIndex(const Roadmap& m, const RayScene& s) : map(m), scene(s) {
    portalCount = static_cast<std::uint32_t>(map.portals.size());
    const std::size_t n = map.spheres.size();
    // Portals per sphere.
    std::vector<std::uint32_t> count(n + 1, 0);
    for (const Portal& p : map.portals) {
      ++count[p.sphereA];
      ++count[p.sphereB];
    }
    spherePortalBegin.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      spherePortalBegin[i + 1] = spherePortalBegin[i] + count[i];
    spherePortals.resize(spherePortalBegin[n]);
    std::vector<std::uint32_t> fill(spherePortalBegin.begin(), spherePortalBegin.end() - 1);
    for (std::uint32_t k = 0; k < portalCount; ++k) {
      spherePortals[fill[map.portals[k].sphereA]++] = k;
      spherePortals[fill[map.portals[k].sphereB]++] = k;
    }
    // Adjacency per portal, in edge order (deterministic).
    std::vector<std::uint32_t> degree(portalCount + 1, 0);
    for (const GraphEdge& e : map.edges) {
      ++degree[e.portalA];
      ++degree[e.portalB];
    }
    adjacentBegin.assign(portalCount + 1, 0);
    for (std::uint32_t k = 0; k < portalCount; ++k)
      adjacentBegin[k + 1] = adjacentBegin[k] + degree[k];
    adjacent.resize(adjacentBegin[portalCount]);
    std::vector<std::uint32_t> at(adjacentBegin.begin(), adjacentBegin.end() - 1);
    for (std::uint32_t e = 0; e < map.edges.size(); ++e) {
      const GraphEdge& g = map.edges[e];
      adjacent[at[g.portalA]++] = {e, g.portalB};
      adjacent[at[g.portalB]++] = {e, g.portalA};
    }
    // One PreparedCcc per edge: the obstacle-independent part of every CCC test.
    prepared.reserve(map.edges.size());
    for (const GraphEdge& e : map.edges)
      prepared.push_back(prepare(Ccc{map.portals[e.portalA].disk, map.portals[e.portalB].disk}));
  }

  double vStatic(std::uint32_t focusSphere, std::uint32_t sphere) const {
    if (focusSphere == kNoIndex || sphere == kNoIndex) return 1.0;
    if (map.visibility.size() != map.spheres.size()) return 1.0;  // no table: all visible
    return map.visibility.get(focusSphere, sphere);
  }

  std::uint32_t focusSphere(const Vec3& p) const {
    std::uint32_t inside = kNoIndex, nearest = kNoIndex;
    double insideD2 = kInf, nearestGap = kInf;
    for (std::uint32_t i = 0; i < map.spheres.size(); ++i) {
      const Ball& b = map.spheres[i];
      const double d2 = distanceSquared(b.center, p);
      if (d2 <= b.radius * b.radius) {
        if (d2 < insideD2) insideD2 = d2, inside = i;
      } else if (inside == kNoIndex) {
        const double gap = std::sqrt(d2) - b.radius;
        if (gap < nearestGap) nearestGap = gap, nearest = i;
      }
    }
    return inside != kNoIndex ? inside : nearest;
  }

  // Whether the straight segment a-b is clear of static geometry with clearance rc.
  bool clearSegment(const Vec3& a, const Vec3& b, double rc) const {
    if (scene.occluded(a, b)) return false;
    if (!(rc > 0.0)) return true;
    const double len = distance(a, b);
    const int steps = std::clamp(static_cast<int>(std::ceil(len / (0.5 * rc))), 1, 256);
    for (int k = 0; k <= steps; ++k) {
      const Vec3 p = lerp(a, b, static_cast<double>(k) / steps);
      if (scene.distanceToGeometry(p, rc) < rc) return false;
    }
    return true;
  }
};

}  // namespace detail

struct Planner::Impl : detail::PlannerIndex {
  using PlannerIndex::PlannerIndex;
};

Planner::Planner(const Roadmap& roadmap, const RayScene& scene)
    : impl_(std::make_unique<Impl>(roadmap, scene)) {}
Planner::~Planner() = default;

const Roadmap& Planner::roadmap() const {
  return impl_->map;
}
const RayScene& Planner::scene() const {
  return impl_->scene;
}
std::uint32_t Planner::focusSphere(const Vec3& p) const {
  return impl_->focusSphere(p);
}

namespace {

// Everything one query computes; local to a plan() call.
class Search {
 public:
  Search(const detail::PlannerIndex& impl, const Query& q, SearchRecord* record, PlanResult& result)
      : impl_(impl), map_(impl.map), q_(q), record_(record), result_(result) {}

  void run();

 private:
  // Obstacles and frusta that can reach sphere s (computed on first use).
  struct SphereLists {
    std::uint32_t obstacleBegin = 0, obstacleEnd = 0;
    std::uint32_t frustumBegin = 0, frustumEnd = 0;
  };
  const SphereLists& listsOf(std::uint32_t s);

  double penalty(const Segment& seg, std::uint32_t sphere, const Ball* region);
  // Tests one connection against the candidate obstacles; returns the blocking obstacle or -1.
  int blockingObstacle(const Connection& c, std::uint32_t sphere, int* step);
  int blockingObstacleForEdge(std::uint32_t edge, int* step);

  std::vector<Attachment> attach(const Vec3& p, bool isStart);
  bool validate();
  void recordEdge(std::uint32_t from, std::uint32_t to, std::uint32_t sphere, int obstacle,
                  int step, double pen);
  void fail(std::string reason) {
    result_.status = PlanResult::Status::NoPath;
    result_.reason = std::move(reason);
  }

  const detail::PlannerIndex& impl_;
  const Roadmap& map_;
  const Query& q_;
  SearchRecord* record_;
  PlanResult& result_;

  std::vector<Ball> inflated_;
  std::vector<ShadowFrustum> frusta_;
  std::uint32_t focusSphere_ = kNoIndex;
  std::vector<std::int32_t> sphereSlot_;
  std::vector<SphereLists> slots_;
  std::vector<std::uint32_t> obstaclePool_;
  std::vector<ShadowFrustum> frustumPool_;
};

const Search::SphereLists& Search::listsOf(std::uint32_t s) {
  if (sphereSlot_[s] >= 0) return slots_[static_cast<std::size_t>(sphereSlot_[s])];
  const Ball& sphere = map_.spheres[s];
  SphereLists l;
  l.obstacleBegin = static_cast<std::uint32_t>(obstaclePool_.size());
  for (std::uint32_t k = 0; k < inflated_.size(); ++k)
    if (intersects(sphere, inflated_[k])) obstaclePool_.push_back(k);
  l.obstacleEnd = static_cast<std::uint32_t>(obstaclePool_.size());
  l.frustumBegin = static_cast<std::uint32_t>(frustumPool_.size());
  for (const ShadowFrustum& f : frusta_)
    if (frustumMayReach(f, sphere)) frustumPool_.push_back(f);
  l.frustumEnd = static_cast<std::uint32_t>(frustumPool_.size());
  sphereSlot_[s] = static_cast<std::int32_t>(slots_.size());
  slots_.push_back(l);
  return slots_.back();
}

double Search::penalty(const Segment& seg, std::uint32_t sphere, const Ball* region) {
  if (frusta_.empty()) return 1.0;
  std::span<const ShadowFrustum> candidates;
  std::vector<ShadowFrustum> local;
  if (sphere != kNoIndex) {
    const SphereLists& l = listsOf(sphere);
    if (l.frustumBegin == l.frustumEnd) return 1.0;
    candidates = std::span<const ShadowFrustum>(frustumPool_.data() + l.frustumBegin,
                                                l.frustumEnd - l.frustumBegin);
  } else {
    for (const ShadowFrustum& f : frusta_)
      if (region == nullptr || frustumMayReach(f, *region)) local.push_back(f);
    candidates = local;
  }
  return 1.0 - coveredFraction(candidates, seg).fraction;
}

int Search::blockingObstacle(const Connection& c, std::uint32_t sphere, int* step) {
  if (inflated_.empty()) return -1;
  const Ball bound = boundingBall(c);
  const std::optional<Ball> parent =
      sphere != kNoIndex ? std::optional<Ball>(map_.spheres[sphere]) : std::optional<Ball>(bound);
  auto testOne = [&](std::uint32_t k) {
    const Ball& b = inflated_[k];
    if (q_.strategy != Strategy::Sphere && !intersects(bound, b)) return false;
    const TestResult r = test(q_.strategy, c, b, parent);
    if (r.intersects && step != nullptr) *step = r.step;
    return r.intersects;
  };
  if (sphere != kNoIndex) {
    const SphereLists& l = listsOf(sphere);
    for (std::uint32_t i = l.obstacleBegin; i < l.obstacleEnd; ++i)
      if (testOne(obstaclePool_[i])) return static_cast<int>(obstaclePool_[i]);
    return -1;
  }
  for (std::uint32_t k = 0; k < inflated_.size(); ++k)
    if (testOne(k)) return static_cast<int>(k);
  return -1;
}

int Search::blockingObstacleForEdge(std::uint32_t edge, int* step) {
  if (inflated_.empty()) return -1;
  const GraphEdge& e = map_.edges[edge];
  const SphereLists& l = listsOf(e.sphere);
  const PreparedCcc& p = impl_.prepared[edge];
  for (std::uint32_t i = l.obstacleBegin; i < l.obstacleEnd; ++i) {
    const std::uint32_t k = obstaclePool_[i];
    const Ball& b = inflated_[k];
    bool hit = false;
    switch (q_.strategy) {
      case Strategy::Sphere:
        hit = true;  // the list holds exactly the obstacles meeting the parent sphere
        break;
      case Strategy::Segment:
        hit = intersects(p.bound, b) && intersects(Segment{p.ccc.a.center, p.ccc.b.center}, b);
        break;
      case Strategy::Hull:
        hit = intersectsHull(p, b);
        break;
      case Strategy::Regions13:
        hit = intersects(p.bound, b) && intersectsRegions13(p, b);
        break;
      case Strategy::Thesis: {
        const ThesisVerdict v = thesisTest(p, b);
        hit = v.intersects;
        if (hit && step != nullptr) *step = v.step;
        break;
      }
    }
    if (hit) return static_cast<int>(k);
  }
  return -1;
}

void Search::recordEdge(std::uint32_t from, std::uint32_t to, std::uint32_t sphere, int obstacle,
                        int step, double pen) {
  ++result_.edgesTested;
  if (obstacle >= 0) ++result_.edgesBlocked;
  if (record_ == nullptr) return;
  SearchRecord::EdgeTest t;
  t.from = from;
  t.to = to;
  t.sphere = sphere;
  t.blocked = obstacle >= 0;
  t.obstacle = obstacle;
  t.thesisStep = step;
  t.penalty = pen;
  record_->edgeTests.push_back(t);
}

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
    const double v = impl_.vStatic(focusSphere_, vs) * pen;
    a.cost = distance(p, d.center) * (1.0 + q_.alpha * (1.0 - v));
    recordEdge(isStart ? self : portal, isStart ? portal : self, sphere, blocker, step, pen);
    out.push_back(a);
  };
  // Every portal of every sphere containing p (sphere order, then portal order).
  bool contained = false;
  for (std::uint32_t s = 0; s < map_.spheres.size(); ++s) {
    if (!contains(map_.spheres[s], p)) continue;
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
    if (!impl_.clearSegment(p, map_.portals[k].disk.center, q_.cameraRadius)) continue;
    add(k, kNoIndex);
    ++added;
  }
  return out;
}

bool Search::validate() {
  auto finite = [](const Vec3& v) { return isFinite(v); };
  if (!finite(q_.focus) || !finite(q_.start) || !finite(q_.goal)) {
    fail("invalid query: focus, start and goal must be finite points");
    return false;
  }
  if (!(q_.alpha >= 0.0) || !std::isfinite(q_.alpha)) {
    fail("invalid query: alpha must be a finite number >= 0");
    return false;
  }
  if (!(q_.cameraRadius >= 0.0) || !std::isfinite(q_.cameraRadius)) {
    fail("invalid query: the camera radius must be a finite number >= 0");
    return false;
  }
  for (std::size_t k = 0; k < q_.obstacles.size(); ++k) {
    const Ball& b = q_.obstacles[k];
    if (!finite(b.center) || !(b.radius >= 0.0) || !std::isfinite(b.radius)) {
      fail("invalid query: obstacle " + std::to_string(k) +
           " needs a finite center and a finite radius >= 0");
      return false;
    }
  }
  const RayScene& scene = impl_.scene;
  const double rc = q_.cameraRadius;
  if (scene.inside(q_.focus)) {
    fail("focus " + pointText(q_.focus) + " is inside geometry");
    return false;
  }
  const std::pair<const char*, Vec3> ends[] = {{"start", q_.start}, {"goal", q_.goal}};
  for (const auto& [label, p] : ends) {
    if (scene.inside(p)) {
      fail(std::string(label) + " " + pointText(p) + " is inside geometry");
      return false;
    }
    if (rc > 0.0) {
      const double d = scene.distanceToGeometry(p, rc);
      if (d < rc) {
        fail(std::string(label) + " " + pointText(p) + " is inside geometry: " + fmt(d) +
             " m from it, closer than the camera radius " + fmt(rc) + " m");
        return false;
      }
    }
  }
  for (const auto& [label, p] : ends) {
    for (std::size_t k = 0; k < inflated_.size(); ++k) {
      if (distance(inflated_[k].center, p) < inflated_[k].radius) {
        fail(std::string(label) + " " + pointText(p) + " is inside obstacle " + std::to_string(k) +
             " (inflated by the camera radius)");
        return false;
      }
    }
  }
  return true;
}

void Search::run() {
  const std::uint32_t P = impl_.portalCount;
  const std::uint32_t startNode = P, goalNode = P + 1;
  if (record_ != nullptr) {
    record_->startNode = startNode;
    record_->goalNode = goalNode;
  }
  // Obstacles inflated by rc (tests), frusta of the uninflated balls (cones).
  inflated_.reserve(q_.obstacles.size());
  for (const Ball& b : q_.obstacles)
    inflated_.push_back(inflated(b, q_.cameraRadius));
  if (!validate()) return;
  frusta_ = shadowFrusta(q_.focus, q_.obstacles);
  result_.frusta = frusta_;
  focusSphere_ = impl_.focusSphere(q_.focus);
  result_.focusSphere = focusSphere_;
  sphereSlot_.assign(map_.spheres.size(), -1);

  // Attachments, and the direct start-goal connection when they share a sphere.
  const std::vector<Attachment> fromStart = attach(q_.start, true);
  const std::vector<Attachment> toGoal = attach(q_.goal, false);
  Attachment direct;
  for (std::uint32_t s = 0; s < map_.spheres.size(); ++s) {
    if (!contains(map_.spheres[s], q_.start) || !contains(map_.spheres[s], q_.goal)) continue;
    int step = 0;
    const int blocker = blockingObstacle(PointPoint{q_.start, q_.goal}, s, &step);
    const Segment seg{q_.start, q_.goal};
    const double pen = blocker >= 0 ? 1.0 : penalty(seg, s, nullptr);
    direct.sphere = s;
    direct.blocked = blocker >= 0;
    direct.cost = distance(q_.start, q_.goal) *
                  (1.0 + q_.alpha * (1.0 - impl_.vStatic(focusSphere_, s) * pen));
    recordEdge(startNode, goalNode, s, blocker, step, pen);
    break;
  }
  const bool hasDirect = direct.sphere != kNoIndex;
  auto anyFree = [](const std::vector<Attachment>& v) {
    return std::any_of(v.begin(), v.end(), [](const Attachment& a) { return !a.blocked; });
  };
  if (!hasDirect || direct.blocked) {
    if (fromStart.empty()) {
      fail("start " + pointText(q_.start) +
           " is not connected to the roadmap: no sphere contains it and no portal is in clear "
           "straight view");
      return;
    }
    if (toGoal.empty()) {
      fail("goal " + pointText(q_.goal) +
           " is not connected to the roadmap: no sphere contains it and no portal is in clear "
           "straight view");
      return;
    }
    if (!anyFree(fromStart)) {
      fail("every connection from the start is blocked by obstacles");
      return;
    }
    if (!anyFree(toGoal)) {
      fail("every connection to the goal is blocked by obstacles");
      return;
    }
    // Components: some free start portal must share one with some free goal portal.
    std::vector<std::uint32_t> startComponents, goalComponents;
    for (const Attachment& a : fromStart)
      if (!a.blocked) startComponents.push_back(map_.component[a.portal]);
    for (const Attachment& a : toGoal)
      if (!a.blocked) goalComponents.push_back(map_.component[a.portal]);
    std::sort(startComponents.begin(), startComponents.end());
    std::sort(goalComponents.begin(), goalComponents.end());
    std::vector<std::uint32_t> common;
    std::set_intersection(startComponents.begin(), startComponents.end(), goalComponents.begin(),
                          goalComponents.end(), std::back_inserter(common));
    if (common.empty()) {
      fail("start and goal are in different components of the roadmap");
      return;
    }
  }

  // A* over portals + start + goal.
  const std::uint32_t N = P + 2;
  std::vector<double> g(N, kInf);
  std::vector<std::uint32_t> parent(N, kNoIndex), parentSphere(N, kNoIndex);
  std::vector<std::uint8_t> closed(N, 0);
  std::vector<std::int32_t> goalEdge(P, -1);
  for (std::size_t i = 0; i < toGoal.size(); ++i)
    if (!toGoal[i].blocked) {
      const std::uint32_t k = toGoal[i].portal;
      // Several spheres may offer the same portal: keep the cheaper attachment.
      if (goalEdge[k] < 0 || toGoal[i].cost < toGoal[static_cast<std::size_t>(goalEdge[k])].cost)
        goalEdge[k] = static_cast<std::int32_t>(i);
    }
  auto h = [&](std::uint32_t node) {
    const Vec3& p = node == startNode  ? q_.start
                    : node == goalNode ? q_.goal
                                       : map_.portals[node].disk.center;
    return distance(p, q_.goal);
  };
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open;
  auto relax = [&](std::uint32_t from, std::uint32_t to, double cost, std::uint32_t sphere) {
    const double ng = g[from] + cost;
    if (ng < g[to]) {
      g[to] = ng;
      parent[to] = from;
      parentSphere[to] = sphere;
      open.push({ng + h(to), ng, to});
    }
  };
  g[startNode] = 0.0;
  open.push({h(startNode), 0.0, startNode});
  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    if (closed[top.node] || top.g > g[top.node]) continue;
    closed[top.node] = 1;
    ++result_.expanded;
    if (record_ != nullptr) record_->expansions.push_back({top.node, top.g, top.f});
    if (top.node == goalNode) break;
    if (top.node == startNode) {
      for (const Attachment& a : fromStart)
        if (!a.blocked && !closed[a.portal]) relax(startNode, a.portal, a.cost, a.sphere);
      if (hasDirect && !direct.blocked) relax(startNode, goalNode, direct.cost, direct.sphere);
      continue;
    }
    const std::uint32_t u = top.node;
    if (goalEdge[u] >= 0) {
      const Attachment& a = toGoal[static_cast<std::size_t>(goalEdge[u])];
      relax(u, goalNode, a.cost, a.sphere);
    }
    for (std::uint32_t i = impl_.adjacentBegin[u]; i < impl_.adjacentBegin[u + 1]; ++i) {
      const auto [edge, v] = impl_.adjacent[i];
      if (closed[v]) continue;
      const GraphEdge& e = map_.edges[edge];
      int step = 0;
      const int blocker = blockingObstacleForEdge(edge, &step);
      double pen = 1.0;
      if (blocker < 0) {
        pen = penalty(Segment{map_.portals[u].disk.center, map_.portals[v].disk.center}, e.sphere,
                      nullptr);
      }
      recordEdge(u, v, e.sphere, blocker, step, pen);
      if (blocker >= 0) continue;
      const double vis = impl_.vStatic(focusSphere_, e.sphere) * pen;
      relax(u, v, e.length * (1.0 + q_.alpha * (1.0 - vis)), e.sphere);
    }
  }
  if (!closed[goalNode]) {
    fail("obstacles block every path from start to goal");
    return;
  }

  // The coarse path, start to goal.
  std::vector<std::uint32_t> chain;
  for (std::uint32_t n = goalNode; n != kNoIndex; n = parent[n])
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  CoarsePath& path = result_.coarse;
  path.nodes.reserve(chain.size());
  for (std::size_t i = 0; i < chain.size(); ++i) {
    const std::uint32_t n = chain[i];
    PathNode node;
    if (n == startNode) {
      node.point = q_.start;
    } else if (n == goalNode) {
      node.point = q_.goal;
    } else {
      node.point = map_.portals[n].disk.center;
      node.portal = n;
      node.disk = map_.portals[n].disk;
    }
    if (i + 1 < chain.size()) node.sphereToNext = parentSphere[chain[i + 1]];
    path.nodes.push_back(node);
  }
  path.cost = g[goalNode];
  result_.status = PlanResult::Status::Ok;
  result_.reason.clear();
}

}  // namespace

PlanResult Planner::plan(const Query& q, SearchRecord* record) const {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult result;
  Search search(*impl_, q, record, result);
  search.run();
  result.searchMs =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace vtp
