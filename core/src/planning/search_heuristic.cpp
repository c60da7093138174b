// Search: the landmark and visibility heuristic and its static-cost refinement (search.h).

#include "search.h"

namespace vtp::detail {

void Search::prepareHeuristic(const std::vector<Attachment>& toGoal) {
  levels_.clear();
  landmarks_.clear();
  if (q_.heuristic != Heuristic::Visibility) return;
  const int L = impl_.landmarkCount;
  const double* dist = impl_.landmarkDist.data();
  // Landmarks (README, "Planner heuristic"): with a = max(d_l(n) - len_n) and
  // b = min(d_l(n) + len_n) over the goal's attachments (portal n, length len_n),
  // h_l(x) = max(0, |d_l(x) - (a + b) / 2| + (b - a) / 2) is 1-Lipschitz along the graph and
  // at most len_n at every attached portal, so it bounds the length to the goal from below.
  for (int l = 0; l < L; ++l) {
    double a = -kInf, b = kInf;
    for (const Attachment& at : toGoal) {
      if (at.portal == kNoIndex) continue;
      const std::uint32_t node = impl_.rank[at.portal];
      const double len = distance(impl_.centers[node], q_.goal);
      const double dl = dist[static_cast<std::size_t>(node) * L + l];
      if (!std::isfinite(dl)) continue;
      a = std::max(a, dl - len);
      b = std::min(b, dl + len);
    }
    if (std::isfinite(a) && std::isfinite(b))
      landmarks_.push_back({l, 0.5 * (a + b), 0.5 * (b - a)});
  }
  dense_ = {};
  dense_.half.fill(-1e300);
  dense_.identity = static_cast<int>(landmarks_.size()) == L;
  for (std::size_t m = 0; m < landmarks_.size(); ++m) {
    dense_.index[m] = static_cast<std::uint32_t>(landmarks_[m].index);
    dense_.mid[m] = landmarks_[m].mid;
    dense_.half[m] = landmarks_[m].half;
    dense_.identity = dense_.identity && landmarks_[m].index == static_cast<int>(m);
  }
  // The visibility part needs the table, alpha > 0 and a goal inside some sphere.
  if (vRow_.empty() || !(q_.alpha > 0.0)) return;
  const std::vector<std::uint32_t> goalSpheres = impl_.spheresContaining(q_.goal);
  if (goalSpheres.empty()) return;
  const std::size_t M = landmarks_.size();
  for (const double tau : kVisibleLevels) {
    Level lv;
    lv.weight = q_.alpha * (1.0 - tau);
    // The raw level at and above which a sphere belongs to U (dequantise(q) >= tau).
    for (int qv = 255; qv >= 0; --qv)
      if (VisibilityTable::dequantise(static_cast<std::uint8_t>(qv)) >= tau)
        lv.raw = static_cast<std::uint8_t>(qv);
    // Ranges over all L landmarks while scanning (contiguous), the usable ones kept below.
    lv.range.assign(2 * static_cast<std::size_t>(L), kInf);
    std::fill(lv.range.begin() + L, lv.range.end(), -kInf);
    levels_.push_back(std::move(lv));
  }
  // Per level: the landmark ranges over U's portals, and the Euclidean distance from the
  // goal to U.
  std::vector<double> goalToU(levels_.size(), kInf);
  for (std::uint32_t s = 0; s < map_.spheres.size(); ++s) {
    const std::uint8_t v = vRow_[s];
    if (v < levels_.front().raw) continue;  // levels ascend: not in any U
    const Ball& b = map_.spheres[s];
    const double gap = std::max(0.0, distance(b.center, q_.goal) - b.radius);
    const double* range = impl_.sphereLandmarkRange.data() + 2 * static_cast<std::size_t>(s) * L;
    for (std::size_t k = 0; k < levels_.size(); ++k) {
      Level& lv = levels_[k];
      if (v < lv.raw) break;
      goalToU[k] = std::min(goalToU[k], gap);
      double* lo = lv.range.data();
      double* hi = lo + L;
      for (int l = 0; l < L; ++l) {
        lo[l] = std::min(lo[l], range[l]);
        hi[l] = std::max(hi[l], range[L + l]);
      }
    }
  }
  for (Level& lv : levels_) {
    std::vector<double> kept(2 * M);
    for (std::size_t m = 0; m < M; ++m) {
      kept[2 * m] = lv.range[static_cast<std::size_t>(landmarks_[m].index)];
      kept[2 * m + 1] = lv.range[static_cast<std::size_t>(L + landmarks_[m].index)];
    }
    lv.range = std::move(kept);
  }
  // From U's last portal to the goal: nothing when the goal lies in U, else at least the
  // Euclidean distance and every landmark's bound from the range.
  constexpr double kBig = 1e300;
  for (Level& lv : levels_) {
    lv.lo.fill(-kBig);
    lv.hi.fill(kBig);
    for (std::size_t m = 0; m < M; ++m)
      if (lv.range[2 * m] <= lv.range[2 * m + 1]) {
        lv.lo[m] = lv.range[2 * m];
        lv.hi[m] = lv.range[2 * m + 1];
      }
  }
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& lv = levels_[k];
    lv.goalToU = 0.0;
    if (std::any_of(goalSpheres.begin(), goalSpheres.end(),
                    [&](std::uint32_t s) { return vRow_[s] >= lv.raw; }))
      continue;
    lv.goalToU = goalToU[k];
    for (std::size_t m = 0; m < M; ++m) {
      const double lo = lv.range[2 * m], hi = lv.range[2 * m + 1];
      if (lo <= hi)
        lv.goalToU =
            std::max(lv.goalToU, std::max({lo - landmarks_[m].mid, landmarks_[m].mid - hi, 0.0}) +
                                     landmarks_[m].half);
    }
  }
}

double Search::heuristic(std::uint32_t node) const {
  if (q_.heuristic == Heuristic::Zero) return 0.0;
  double d = distance(impl_.centers[node], q_.goal);
  if (q_.heuristic == Heuristic::Euclidean) return d;
  if (refined_) {  // exact where the static Dijkstra has settled the node (C <= R)
    const double c = scratch_.reverseCost(node);
    if (c <= radius_) return c;
  }
  const double* row =
      impl_.landmarkDist.data() + static_cast<std::size_t>(node) * impl_.landmarkCount;
  constexpr std::size_t K = detail::PlannerIndex::kLandmarks;
  static_assert(K % 2 == 0, "landmark slots go in pairs");
  const std::size_t M = landmarks_.size();
  // A landmark kept for this goal reaches every attached portal, so d_l(x) = infinity means
  // that x is in another component than the goal: h = infinity is then exact (and consistent:
  // no edge joins two components). Unused slots read 0 against half = -1e300, lo = -1e300
  // and hi = +1e300: they bound nothing.
  double v[K] = {};
  if (dense_.identity && M == K) {
    std::memcpy(v, row, sizeof v);
  } else {
    for (std::size_t m = 0; m < M; ++m)
      v[m] = row[dense_.index[m]];
  }
  Double2 x[K / 2];
  Double2 lm = {-kInf, -kInf};
  for (std::size_t k = 0; k < K / 2; ++k) {
    x[k] = load2(v + 2 * k);
    const Double2 e = x[k] - load2(dense_.mid.data() + 2 * k);
    lm = max2(lm, max2(e, -e) + load2(dense_.half.data() + 2 * k));  // |v - mid| + half
  }
  d = std::max(d, std::max(lm[0], lm[1]));
  if (!std::isfinite(d)) return kInf;
  double best = d;
  for (const Level& lv : levels_) {
    // A lower bound on the graph length from the node to U's portals (at least 0).
    Double2 t = {0.0, 0.0};
    for (std::size_t k = 0; k < K / 2; ++k)
      t = max2(t, max2(load2(lv.lo.data() + 2 * k) - x[k], x[k] - load2(lv.hi.data() + 2 * k)));
    const double toU = std::max(t[0], t[1]);
    best = std::max(best, d + lv.weight * std::min(d, toU + lv.goalToU));
  }
  return refined_ ? std::max(best, radius_) : best;
}

void Search::refine(const std::vector<Attachment>& fromStart,
                    const std::vector<Attachment>& toGoal) {
  constexpr std::uint32_t kWanted = SearchScratch::kWanted, kFrontier = SearchScratch::kFrontier,
                          kFlags = SearchScratch::kFlags, kNoVia = SearchScratch::kNoVia;
  SearchScratch& sc = scratch_;
  BucketQueue& queue = sc.reverseQueue;
  // Bucket width: a quarter of the mean edge cost where the focus is hidden (edges cost
  // between 1 and 1 + alpha times their length).
  queue.reset(impl_.reverseBucketLength * (1.0 + q_.alpha));
  sc.resetReverse();
  double* cost = sc.reverseCosts();
  std::uint32_t* via = sc.reverseVias();
  refined_ = true;
  for (const Attachment& a : toGoal) {
    if (a.blocked) continue;
    const std::uint32_t n = impl_.rank[a.portal];
    if (a.cost < cost[n]) {
      cost[n] = a.cost;
      queue.push(a.cost, n);
    }
  }
  std::size_t wanted = 0;  // free start portals not processed yet
  for (const Attachment& a : fromStart) {
    if (a.blocked) continue;
    const std::uint32_t n = impl_.rank[a.portal];
    if ((via[n] & kWanted) == 0) {
      via[n] |= kWanted;
      ++wanted;
    }
  }
  // The search's open nodes (its frontier) by their present f = g + h (once each), with the
  // least g among those of smaller f (prefix minima).
  const std::uint32_t P = impl_.portalCount;
  std::vector<std::pair<double, double>>& frontier = sc.frontier;  // (f, g)
  frontier.clear();
  sc.open.forEach([&](const OpenEntry& e) {
    if (e.node >= P) return;
    const NodeState& n = sc.node(e.node);
    if (n.closed != 0 || (via[e.node] & kFrontier) != 0) return;
    via[e.node] |= kFrontier;
    frontier.emplace_back(n.g + n.h, n.g);
  });
  std::sort(frontier.begin(), frontier.end());
  for (std::size_t k = 1; k < frontier.size(); ++k)
    frontier[k].second = std::min(frontier[k].second, frontier[k - 1].second);
  // F: the least g + C over the frontier nodes processed so far. The Dijkstra may stop at R
  // once every frontier node not processed has max(f, g + R) >= F (its refined f is at
  // least that): then the search's next expansions are processed nodes, of exact h. It
  // suffices that g + R >= F for the least g among the nodes of f < F.
  double frontierF = kInf;
  auto frontierCovered = [&](double r) {
    if (!(frontierF < kInf)) return false;
    const auto it = std::lower_bound(frontier.begin(), frontier.end(),
                                     std::pair<double, double>{frontierF, -kInf});
    return it == frontier.begin() || std::prev(it)->second + r >= frontierF;
  };
  // Static cost per metre in each sphere, 1 + alpha (1 - v_static), by raw visibility.
  std::array<double, 256> factorOf{};
  for (int v = 0; v < 256; ++v)
    factorOf[static_cast<std::size_t>(v)] =
        costPerMetre(q_.alpha, VisibilityTable::dequantise(static_cast<std::uint8_t>(v)));
  auto factor = [&](std::uint32_t sphere) { return vRow_.empty() ? 1.0 : factorOf[vRow_[sphere]]; };
  // R: the end of the bucket after which the Dijkstra stopped (every cost below it is
  // final), when it has processed every start portal or covered the frontier; infinity
  // when the queue runs out first (then every node the Dijkstra can reach is settled, and
  // the others cannot reach the goal).
  double radius = wanted == 0 ? 0.0 : kInf;
  const detail::PlannerIndex::Adjacent* adjacent = impl_.adjacent.data();
  // With `sphere` an obstacle meeting a sphere blocks every edge in it: the Dijkstra leaves
  // such spheres out, exactly and at no cost per edge (the other strategies block only some
  // edges there, which only their tests could tell: too slow here).
  const bool sphereBlocks = q_.strategy == Strategy::Sphere && !inflated_.empty();
  for (std::size_t b = 0; wanted > 0 && b < queue.used(); ++b) {
    // (The bucket is looked up again each time: a push may grow the list of buckets.)
    while (!queue.bucket(b).empty()) {
      const BucketQueue::Entry top = queue.bucket(b).back();
      queue.bucket(b).pop_back();
      const std::uint32_t u = top.node;
      if (top.cost > cost[u]) continue;  // left behind by an improvement
      ++result_.staticSettled;
      if ((via[u] & kWanted) != 0) {
        via[u] &= ~kWanted;
        --wanted;
      }
      if ((via[u] & kFrontier) != 0) frontierF = std::min(frontierF, sc.node(u).g + cost[u]);
      // Uniform rule: the parent offered this sphere's edges.
      const std::uint32_t skip = via[u] & ~kFlags;
      const double cu = cost[u];
      const std::uint32_t bounds[3] = {impl_.adjacentBegin[u], impl_.adjacentSplit[u],
                                       impl_.adjacentBegin[u + 1]};
      for (int side = 0; side < 2; ++side) {
        const std::uint32_t sphere = impl_.nodeSpheres[u][side];
        if (sphere == skip || (sphereBlocks && meetsObstacle(sphere))) continue;
        const double f = factor(sphere);
        const std::uint32_t mark = impl_.sphereMetric[sphere] != 0 ? sphere : kNoVia;
        for (std::uint32_t i = bounds[side]; i < bounds[side + 1]; ++i) {
          const std::uint32_t v = adjacent[i].other;
          const double c = cu + adjacent[i].length * f;
          if (c < cost[v]) {
            cost[v] = c;
            via[v] = (via[v] & kFlags) | mark;
            queue.push(c, v);
          }
        }
      }
    }
    const double end =
        b + 1 < BucketQueue::kMaxBuckets ? static_cast<double>(b + 1) * queue.width() : kInf;
    if (wanted == 0 || frontierCovered(end)) {
      // Just below the bucket's end, so that no rounding of cost / width can have put a cost
      // below R into a later bucket.
      radius = end * (1.0 - 1e-12);
      break;
    }
  }
  radius_ = radius;
  // The open set re-keyed: each open node once, with its refined heuristic (never smaller,
  // up to rounding, which push() absorbs by raising a key below the last one taken out);
  // closed nodes and entries left behind by improvements drop out.
  sc.open.rekey([&](const OpenEntry& e) {
    NodeState& n = sc.node(e.node);
    if (n.closed != 0 || n.rekeyed != 0) return kInf;
    n.rekeyed = 1;
    if (e.node < P) n.h = heuristic(e.node);  // the goal keeps 0
    return n.g + n.h;
  });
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

}  // namespace vtp::detail
