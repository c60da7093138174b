// Search: the obstacles and frusta a sphere meets, edge costs, and the A* loop (search.h).

#include "search.h"

#include "vtp/roadmap/component_ranks.h"

namespace vtp::detail {

const SphereLists& Search::listsOf(std::uint32_t s) {
  auto [l, known] = scratch_.sphere(s);
  if (known) return l;
  const Ball& sphere = map_.spheres[s];
  l.obstacleBegin = static_cast<std::uint32_t>(obstaclePool_.size());
  forObstaclesMeeting(sphere, [&](std::uint32_t k) {
    obstaclePool_.push_back(k);
    return true;
  });
  l.obstacleEnd = static_cast<std::uint32_t>(obstaclePool_.size());
  l.frustumBegin = static_cast<std::uint32_t>(frustumPool_.size());
  // A sphere the focus does not see at all costs 1 + alpha per metre whatever the frusta
  // cover (v = v_static * penalty = 0): its frusta matter only to a record's penalties.
  const double vs = vStatic(s);
  if (vs > 0.0 || record_ != nullptr)
    for (std::size_t k = 0; k < frusta_.size(); ++k)
      if (reach_[k].mayReach(sphere)) frustumPool_.push_back(frusta_[k]);
  l.frustumEnd = static_cast<std::uint32_t>(frustumPool_.size());
  l.factor = costPerMetre(q_.alpha, vs);
  return l;
}

bool Search::meetsObstacle(std::uint32_t s) {
  std::uint64_t& known = scratch_.obstacleMet(s);
  if ((known >> 1) == scratch_.generation()) return (known & 1) != 0;
  known = std::uint64_t{scratch_.generation()} << 1;
  forObstaclesMeeting(map_.spheres[s], [&](std::uint32_t) {
    known |= 1;
    return false;
  });
  return (known & 1) != 0;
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
    for (std::size_t k = 0; k < frusta_.size(); ++k)
      if (region == nullptr || reach_[k].mayReach(*region)) local.push_back(frusta_[k]);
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

int Search::blockingObstacleForEdge(std::uint32_t edge, std::uint32_t sphere, int* step) {
  if (inflated_.empty()) return -1;
  const SphereLists& l = listsOf(sphere);
  if (l.obstacleBegin == l.obstacleEnd) return -1;
  std::optional<PreparedCcc> scratch;
  const PreparedCcc& p = impl_.preparedEdge(edge, scratch);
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
  for (const Ball& b : inflated_) {
    obstacleX_.push_back(b.center.x);
    obstacleY_.push_back(b.center.y);
    obstacleZ_.push_back(b.center.z);
    obstacleR_.push_back(b.radius);
  }
  if (inflated_.size() % 2 != 0) {  // at 1e300 the squared distance is infinite
    obstacleX_.push_back(1e300);
    obstacleY_.push_back(1e300);
    obstacleZ_.push_back(1e300);
    obstacleR_.push_back(0.0);
  }
  if (!validate()) return;
  frusta_ = shadowFrusta(q_.focus, q_.obstacles);
  result_.frusta = frusta_;
  reach_.reserve(frusta_.size());
  for (const ShadowFrustum& f : frusta_)
    reach_.emplace_back(f);
  focusSphere_ = impl_.focusSphere(q_.focus);
  result_.focusSphere = focusSphere_;
  if (focusSphere_ != kNoIndex && map_.visibility.size() == map_.spheres.size()) {
    vRow_.resize(map_.spheres.size());
    map_.visibility.rawRow(focusSphere_, vRow_.data());
  }
  scratch_.begin(&impl_, impl_.portalCount + 2, map_.spheres.size());

  // Attachments, and the direct start-goal connection when they share a sphere.
  const std::vector<Attachment> fromStart = attach(q_.start, true);
  const std::vector<Attachment> toGoal = attach(q_.goal, false);
  Attachment direct;
  for (const std::uint32_t s : impl_.spheresContaining(q_.start)) {
    if (!contains(map_.spheres[s], q_.goal)) continue;
    int step = 0;
    const int blocker = blockingObstacle(PointPoint{q_.start, q_.goal}, s, &step);
    const Segment seg{q_.start, q_.goal};
    const double pen = blocker >= 0 ? 1.0 : penalty(seg, s, nullptr);
    direct.sphere = s;
    direct.blocked = blocker >= 0;
    direct.cost = distance(q_.start, q_.goal) * (1.0 + q_.alpha * (1.0 - vStatic(s) * pen));
    recordEdge(startNode, goalNode, s, blocker, step, pen);
    break;
  }
  const bool hasDirect = direct.sphere != kNoIndex;
  auto anyFree = [](const std::vector<Attachment>& v) {
    return std::any_of(v.begin(), v.end(), [](const Attachment& a) { return !a.blocked; });
  };
  if (!hasDirect || direct.blocked) {
    if (fromStart.empty()) {
      fail(NoPathReason::StartNotConnected,
           "start " + pointText(q_.start) +
               " is not connected to the roadmap: no sphere contains it and no portal is in clear "
               "straight view");
      return;
    }
    if (toGoal.empty()) {
      fail(NoPathReason::GoalNotConnected,
           "goal " + pointText(q_.goal) +
               " is not connected to the roadmap: no sphere contains it and no portal is in clear "
               "straight view");
      return;
    }
    if (!anyFree(fromStart)) {
      fail(NoPathReason::StartBlocked, "every connection from the start is blocked by obstacles");
      return;
    }
    if (!anyFree(toGoal)) {
      fail(NoPathReason::GoalBlocked, "every connection to the goal is blocked by obstacles");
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
      // Which components, and how large (portals), numbered by size as the graph stage
      // numbers them (1: the largest): a small one is a pocket the sampler reached without a
      // way out, which a user fixes by moving the point or by a finer roadmap (with 16
      // components, "different components" alone left them guessing).
      const ComponentRanks ranks = rankComponents(map_);
      auto list = [&](std::vector<std::uint32_t> cs) {
        cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
        std::string t;
        for (std::size_t i = 0; i < cs.size() && i < 4; ++i) {
          if (cs[i] >= ranks.rank.size()) continue;
          const std::uint32_t r = ranks.rank[cs[i]];
          const std::size_t n = ranks.size[r];
          t += (t.empty() ? "" : ", ") + std::string("component ") + std::to_string(r + 1) + " (" +
               std::to_string(n) + (n == 1 ? " portal)" : " portals)");
        }
        return t + (cs.size() > 4 ? ", ..." : "");
      };
      fail(NoPathReason::DifferentComponents,
           "start and goal are in different components of the roadmap (of its " +
               std::to_string(map_.componentCount) + "): the start's connections lie in " +
               list(startComponents) + ", the goal's in " + list(goalComponents) +
               "; no way through the free space joins them (a passage narrower than the "
               "camera radius and r_min, or one the sampler left uncovered): move the point, or "
               "build the roadmap with a smaller r_min or a higher coverage");
      return;
    }
  }

  // A* over the internal nodes (portals in PlannerIndex order) + start + goal.
  const std::vector<std::uint32_t>& rank = impl_.rank;
  auto external = [&](std::uint32_t node) { return node < P ? impl_.order[node] : node; };
  SearchScratch& sc = scratch_;
  for (std::size_t i = 0; i < toGoal.size(); ++i)
    if (!toGoal[i].blocked) {
      NodeState& n = sc.node(rank[toGoal[i].portal]);
      // Several spheres may offer the same portal: keep the cheaper attachment.
      if (n.goalEdge < 0 || toGoal[i].cost < toGoal[static_cast<std::size_t>(n.goalEdge)].cost)
        n.goalEdge = static_cast<std::int32_t>(i);
    }
  prepareHeuristic(fromStart, toGoal);
  OpenSet& open = sc.open;
  {
    NodeState& s0 = sc.node(startNode);
    s0.g = 0.0;
    s0.h = q_.heuristic == Heuristic::Zero ? 0.0 : distance(q_.start, q_.goal);
    sc.node(goalNode).h = 0.0;
    push({s0.h, startNode});
  }
  const bool mayRefine = q_.heuristic == Heuristic::Visibility;
  while (!open.empty()) {
    if (mayRefine && !refined_ && result_.expanded >= refinementStart(q_.staticRefineAfter)) {
      refine(fromStart, toGoal);
      if (open.empty()) break;
    }
    const OpenEntry top = open.pop();
    // An entry left behind by a later improvement of its node pops after the improved one
    // (a larger f), when the node is closed already.
    NodeState& cur = sc.node(top.node);
    if (cur.closed) continue;
    cur.closed = 1;
    ++result_.expanded;
    if (record_ != nullptr) {
      record_->expansions.push_back({external(top.node), cur.g, top.f,
                                     cur.parent == kNoIndex ? kNoIndex : external(cur.parent)});
    }
    if (top.node == goalNode) break;
    const double gu = cur.g;
    if (top.node == startNode) {
      for (const Attachment& a : fromStart) {
        if (a.blocked) continue;
        NodeState& n = sc.node(rank[a.portal]);
        if (!n.closed) relax(startNode, gu, rank[a.portal], n, a.cost);
      }
      if (hasDirect && !direct.blocked)
        relax(startNode, gu, goalNode, sc.node(goalNode), direct.cost);
      continue;
    }
    const std::uint32_t u = top.node;
    if (cur.goalEdge >= 0) {
      const Attachment& a = toGoal[static_cast<std::size_t>(cur.goalEdge)];
      relax(u, gu, goalNode, sc.node(goalNode), a.cost);
    }
    const std::array<std::uint32_t, 2>& spheres = impl_.nodeSpheres[u];
    // Reached through a uniform sphere from another portal: skip that sphere's edges (see
    // uniform()); the parent's two spheres, one of which u shares.
    std::uint32_t via = kNoIndex;
    if (cur.uniformParent != 0 && cur.parent < P) {
      const std::array<std::uint32_t, 2>& ps = impl_.nodeSpheres[cur.parent];
      via = spheres[0] == ps[0] || spheres[0] == ps[1] ? spheres[0] : spheres[1];
    }
    if (spheres[0] != via)
      relaxGroup(u, gu, spheres[0], impl_.adjacentBegin[u], impl_.adjacentSplit[u]);
    if (spheres[1] != via)
      relaxGroup(u, gu, spheres[1], impl_.adjacentSplit[u], impl_.adjacentBegin[u + 1]);
  }
  if (!sc.node(goalNode).closed) {
    std::string why = "obstacles block every path from start to goal";
    // The sphere strategy closes whole spheres, mostly before any edge test runs (the
    // refinement leaves them out): "0 edges blocked" beside this reason needs the count.
    if (q_.strategy == Strategy::Sphere && !inflated_.empty()) {
      std::size_t closed = 0;
      for (std::uint32_t sphere = 0; sphere < map_.spheres.size(); ++sphere)
        closed += meetsObstacle(sphere) ? 1 : 0;
      why +=
          "; the sphere strategy closes every sphere an obstacle (inflated by the camera "
          "radius) meets, " +
          std::to_string(closed) + (closed == 1 ? " sphere" : " spheres") + " here";
    }
    fail(NoPathReason::ObstaclesBlockEveryPath, why);
    return;
  }

  // The sphere of the edge the search took from node a to its successor b on the path.
  auto sphereBetween = [&](std::uint32_t a, std::uint32_t b) -> std::uint32_t {
    if (a == startNode && b == goalNode) return direct.sphere;
    if (b == goalNode) return toGoal[static_cast<std::size_t>(sc.node(a).goalEdge)].sphere;
    if (a == startNode) {  // the first free attachment of b at its cost (as relaxed)
      for (const Attachment& at : fromStart)
        if (!at.blocked && rank[at.portal] == b && at.cost == sc.node(b).g) return at.sphere;
      return kNoIndex;
    }
    const std::array<std::uint32_t, 2>&sa = impl_.nodeSpheres[a], &sb = impl_.nodeSpheres[b];
    return sa[0] == sb[0] || sa[0] == sb[1] ? sa[0] : sa[1];
  };
  // The coarse path, start to goal.
  std::vector<std::uint32_t> chain;
  for (std::uint32_t n = goalNode; n != kNoIndex; n = sc.node(n).parent)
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
      const std::uint32_t portal = impl_.order[n];
      node.point = map_.portals[portal].disk.center;
      node.portal = portal;
      node.disk = map_.portals[portal].disk;
    }
    if (i + 1 < chain.size()) node.sphereToNext = sphereBetween(n, chain[i + 1]);
    path.nodes.push_back(node);
  }
  path.cost = sc.node(goalNode).g;
  result_.status = PlanResult::Status::Ok;
  result_.reason.clear();
}

}  // namespace vtp::detail
