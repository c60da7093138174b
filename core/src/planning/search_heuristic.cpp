// Search: the landmark and visibility heuristic and its static-cost refinement (search.h).

#include "search.h"

namespace vtp::detail {

std::vector<Search::Landmark> Search::landmarksToward(const std::vector<Attachment>& at,
                                                      const Vec3& p) const {
  std::vector<Landmark> kept;
  const int L = impl_.landmarkCount;
  const double* dist = impl_.landmarkDist.data();
  // Landmarks (docs/planning.md, "Planner heuristic"): with a = max(d_l(n) - len_n) and
  // b = min(d_l(n) + len_n) over the attachments (portal n, length len_n to p),
  // h_l(x) = max(0, |d_l(x) - (a + b) / 2| + (b - a) / 2) is 1-Lipschitz along the graph and
  // at most len_n at every attached portal, so it bounds the length between x and p from
  // below. A landmark is kept only where it reaches every attached portal: then
  // d_l(x) = infinity means that x is in another component than all of them.
  for (int l = 0; l < L; ++l) {
    double a = -kInf, b = kInf;
    for (const Attachment& t : at) {
      if (t.portal == kNoIndex) continue;
      const std::uint32_t node = impl_.rank[t.portal];
      const double len = distance(impl_.centers[node], p);
      const double dl = dist[static_cast<std::size_t>(node) * L + l];
      if (!std::isfinite(dl)) {  // the landmark must reach every attached portal
        a = kInf;
        break;
      }
      a = std::max(a, dl - len);
      b = std::min(b, dl + len);
    }
    if (std::isfinite(a) && std::isfinite(b)) kept.push_back({l, 0.5 * (a + b), 0.5 * (b - a)});
  }
  return kept;
}

Search::Dense Search::denseOf(const std::vector<Landmark>& landmarks) {
  Dense d;
  d.half.fill(-1e300);
  d.identity = static_cast<int>(landmarks.size()) == detail::PlannerIndex::kLandmarks;
  for (std::size_t m = 0; m < landmarks.size(); ++m) {
    d.index[m] = static_cast<std::uint32_t>(landmarks[m].index);
    d.mid[m] = landmarks[m].mid;
    d.half[m] = landmarks[m].half;
    d.identity = d.identity && landmarks[m].index == static_cast<int>(m);
  }
  return d;
}

namespace {
constexpr std::size_t kSlots = detail::PlannerIndex::kLandmarks;
static_assert(kSlots % 2 == 0, "landmark slots go in pairs");
}  // namespace

// The node's landmark row in d's slots (x), and max over them of |d_l - mid| + half.
// A landmark kept for these attachments reaches every attached portal, so d_l(x) = infinity
// means that x is in another component: the bound is then infinity, which is exact (no edge
// joins two components). Unused slots read 0 against half = -1e300: they bound nothing.
static double slotBound(const double* row, int landmarkCount,
                        const std::array<std::uint32_t, kSlots>& index, const double* mid,
                        const double* half, bool identity, Double2 (&x)[kSlots / 2]) {
  double v[kSlots] = {};
  if (identity && landmarkCount == static_cast<int>(kSlots)) {
    std::memcpy(v, row, sizeof v);
  } else {
    for (std::size_t m = 0; m < kSlots; ++m)
      if (half[m] > -1e300) v[m] = row[index[m]];
  }
  Double2 lm = {-kInf, -kInf};
  for (std::size_t k = 0; k < kSlots / 2; ++k) {
    x[k] = load2(v + 2 * k);
    const Double2 e = x[k] - load2(mid + 2 * k);
    lm = max2(lm, max2(e, -e) + load2(half + 2 * k));  // |v - mid| + half
  }
  return std::max(lm[0], lm[1]);
}

double Search::reverseBound(std::uint32_t node) const {
  return scratch_.reverseBound(
      node, [&](std::uint32_t n) { return lowerBound(n, q_.start, startDense_, true); });
}

void Search::prepareHeuristic(const std::vector<Attachment>& fromStart,
                              const std::vector<Attachment>& toGoal) {
  levels_.clear();
  startLevels_ = false;
  if (q_.heuristic != Heuristic::Visibility) return;
  const int L = impl_.landmarkCount;
  const std::vector<Landmark> goalLandmarks = landmarksToward(toGoal, q_.goal);
  dense_ = denseOf(goalLandmarks);
  // The refinement's bound H towards the start is the same bound with the roles of start
  // and goal exchanged (costs are symmetric).
  const bool mayRefine = q_.staticRefineAfter != kNeverRefine;
  std::vector<Landmark> startLandmarks;
  if (mayRefine) {
    startLandmarks = landmarksToward(fromStart, q_.start);
    startDense_ = denseOf(startLandmarks);
  }
  // The visibility part needs the table, alpha > 0 and the end point inside some sphere.
  if (vRow_.empty() || !(q_.alpha > 0.0)) return;
  const std::vector<std::uint32_t> goalSpheres = impl_.spheresContaining(q_.goal);
  if (goalSpheres.empty()) return;
  const std::vector<std::uint32_t> startSpheres =
      mayRefine ? impl_.spheresContaining(q_.start) : std::vector<std::uint32_t>{};
  startLevels_ = !startSpheres.empty();
  for (const double tau : kVisibleLevels) {
    Level lv;
    lv.weight = q_.alpha * (1.0 - tau);
    // The raw level at and above which a sphere belongs to U (dequantise(q) >= tau).
    for (int qv = 255; qv >= 0; --qv)
      if (VisibilityTable::dequantise(static_cast<std::uint8_t>(qv)) >= tau)
        lv.raw = static_cast<std::uint8_t>(qv);
    levels_.push_back(lv);
  }
  // Per level: the ranges of all L landmarks over U's portals (lo then hi), and the
  // Euclidean distances from the goal and the start to U.
  std::vector<std::vector<double>> range(levels_.size());
  for (std::vector<double>& r : range) {
    r.assign(2 * static_cast<std::size_t>(L), kInf);
    std::fill(r.begin() + L, r.end(), -kInf);
  }
  std::vector<double> goalToU(levels_.size(), kInf), startToU(levels_.size(), kInf);
  for (std::uint32_t s = 0; s < map_.spheres.size(); ++s) {
    const std::uint8_t v = vRow_[s];
    if (v < levels_.front().raw) continue;  // levels ascend: not in any U
    const Ball& b = map_.spheres[s];
    const double goalGap = std::max(0.0, distance(b.center, q_.goal) - b.radius);
    const double startGap =
        startLevels_ ? std::max(0.0, distance(b.center, q_.start) - b.radius) : kInf;
    const float* sphereRange =
        impl_.sphereLandmarkRange.data() + 2 * static_cast<std::size_t>(s) * L;
    // Only into the highest level whose U holds the sphere; the levels' U are nested, so
    // each U's figures are the union over its level and the higher ones (below).
    std::size_t k = 0;
    while (k + 1 < levels_.size() && v >= levels_[k + 1].raw)
      ++k;
    goalToU[k] = std::min(goalToU[k], goalGap);
    startToU[k] = std::min(startToU[k], startGap);
    double* lo = range[k].data();
    double* hi = lo + L;
    for (int l = 0; l < L; ++l) {
      lo[l] = std::min(lo[l], static_cast<double>(sphereRange[l]));
      hi[l] = std::max(hi[l], static_cast<double>(sphereRange[L + l]));
    }
  }
  for (std::size_t k = levels_.size() - 1; k-- > 0;) {
    goalToU[k] = std::min(goalToU[k], goalToU[k + 1]);
    startToU[k] = std::min(startToU[k], startToU[k + 1]);
    for (int l = 0; l < L; ++l) {
      range[k][l] = std::min(range[k][l], range[k + 1][l]);
      range[k][L + l] = std::max(range[k][L + l], range[k + 1][L + l]);
    }
  }
  // Per end point: U's ranges in its landmark slots, and the bound from U's last portal to
  // the point: nothing when the point lies in U, else at least the Euclidean distance and
  // every landmark's bound from the range.
  auto finish = [&](Level::Side& side, const std::vector<double>& r,
                    const std::vector<Landmark>& landmarks,
                    const std::vector<std::uint32_t>& spheres, std::uint8_t raw, double gap) {
    constexpr double kBig = 1e300;
    side.lo.fill(-kBig);
    side.hi.fill(kBig);
    const bool inU = std::any_of(spheres.begin(), spheres.end(),
                                 [&](std::uint32_t s) { return vRow_[s] >= raw; });
    side.toU = inU ? 0.0 : gap;
    for (std::size_t m = 0; m < landmarks.size(); ++m) {
      const double lo = r[static_cast<std::size_t>(landmarks[m].index)];
      const double hi = r[static_cast<std::size_t>(L + landmarks[m].index)];
      if (!(lo <= hi)) continue;
      side.lo[m] = lo;
      side.hi[m] = hi;
      if (!inU)
        side.toU =
            std::max(side.toU, std::max({lo - landmarks[m].mid, landmarks[m].mid - hi, 0.0}) +
                                   landmarks[m].half);
    }
  };
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    finish(levels_[k].goal, range[k], goalLandmarks, goalSpheres, levels_[k].raw, goalToU[k]);
    if (startLevels_)
      finish(levels_[k].start, range[k], startLandmarks, startSpheres, levels_[k].raw, startToU[k]);
  }
}

double Search::lowerBound(std::uint32_t node, const Vec3& p, const Dense& d,
                          bool towardStart) const {
  double len = distance(impl_.centers[node], p);
  Double2 x[kSlots / 2];
  len = std::max(
      len,
      slotBound(impl_.landmarkDist.data() + static_cast<std::size_t>(node) * impl_.landmarkCount,
                impl_.landmarkCount, d.index, d.mid.data(), d.half.data(), d.identity, x));
  if (!std::isfinite(len)) return kInf;
  if (towardStart && !startLevels_) return len;
  double best = len;
  for (const Level& lv : levels_) {
    const Level::Side& side = towardStart ? lv.start : lv.goal;
    // A lower bound on the graph length from the node to U's portals (at least 0).
    Double2 t = {0.0, 0.0};
    for (std::size_t k = 0; k < kSlots / 2; ++k)
      t = max2(t, max2(load2(side.lo.data() + 2 * k) - x[k], x[k] - load2(side.hi.data() + 2 * k)));
    const double toU = std::max(t[0], t[1]);
    best = std::max(best, len + lv.weight * std::min(len, toU + side.toU));
  }
  return best;
}

double Search::heuristic(std::uint32_t node) const {
  if (q_.heuristic == Heuristic::Zero) return 0.0;
  if (q_.heuristic == Heuristic::Euclidean) return distance(impl_.centers[node], q_.goal);
  double floor = -kInf;  // refined: K - H(x), a lower bound on C(x) where not settled
  if (refined_) {        // exact where the static A* has settled the node (C + H <= K)
    const double c = scratch_.reverseCost(node);
    const double hr = reverseBound(node);
    if (c + hr <= settledKey_) return c;
    if (hr < kInf) floor = settledKey_ - hr;
  }
  return std::max(lowerBound(node, q_.goal, dense_, false), floor);
}

void Search::refine(const std::vector<Attachment>& fromStart,
                    const std::vector<Attachment>& toGoal) {
  constexpr std::uint32_t kWanted = SearchScratch::kWanted, kFrontier = SearchScratch::kFrontier,
                          kFlags = SearchScratch::kFlags, kNoVia = SearchScratch::kNoVia;
  SearchScratch& sc = scratch_;
  BucketQueue& queue = sc.reverseQueue;
  // Bucket width: an eighth of the mean edge cost where the focus is hidden (edges cost
  // between 1 and 1 + alpha times their length). Keyed C + H, many reduced edge costs are
  // near 0, and a wider bucket processes more nodes again (a quarter: 26 % more per query
  // on the default willowgarage map; a sixteenth: 9 % fewer, no faster).
  queue.reset(impl_.reverseBucketLength * (1.0 + q_.alpha));
  sc.resetReverse();
  double* cost = sc.reverseCosts();
  std::uint32_t* via = sc.reverseVias();
  refined_ = true;
  for (const Attachment& a : toGoal) {
    if (a.blocked) continue;
    const std::uint32_t n = impl_.rank[a.portal];
    const double hr = reverseBound(n);
    if (a.cost < cost[n] && hr < kInf) {
      cost[n] = a.cost;
      queue.push(a.cost + hr, a.cost, n);
    }
  }
  std::size_t wanted = 0;  // free start portals not processed yet
  for (const Attachment& a : fromStart) {
    if (a.blocked) continue;
    const std::uint32_t n = impl_.rank[a.portal];
    (void)reverseBound(n);  // lists n for the next reset (SearchScratch::resetReverse)
    if ((via[n] & kWanted) == 0) {
      via[n] |= kWanted;
      ++wanted;
    }
  }
  // The search's open nodes (its frontier) by their present f = g + h (once each), with the
  // least g - H among those of smaller f (prefix minima).
  const std::uint32_t P = impl_.portalCount;
  std::vector<std::pair<double, double>>& frontier = sc.frontier;  // (f, g - H)
  frontier.clear();
  sc.open.forEach([&](const OpenEntry& e) {
    if (e.node >= P) return;
    const NodeState& n = sc.node(e.node);
    if (n.closed != 0 || (via[e.node] & kFrontier) != 0) return;
    via[e.node] |= kFrontier;
    frontier.emplace_back(n.g + n.h, n.g - reverseBound(e.node));
  });
  std::sort(frontier.begin(), frontier.end());
  for (std::size_t k = 1; k < frontier.size(); ++k)
    frontier[k].second = std::min(frontier[k].second, frontier[k - 1].second);
  // F: the least g + C over the frontier nodes processed so far. The A* may stop at K
  // once every frontier node not processed has max(f, g + K - H) >= F (its refined f is at
  // least that): then the search's next expansions are processed nodes, of exact h. It
  // suffices that g - H + K >= F for the least g - H among the nodes of f < F.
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
  // K: the end of the bucket after which the A* stopped (every key C + H below it is final:
  // H is consistent, so the reduced costs c + H(v) - H(u) are >= 0 and this is Dijkstra's
  // order on them), when it has processed every start portal or covered the frontier;
  // infinity when the queue runs out first (then every node it can reach is settled, and
  // the others cannot reach the goal).
  double settledKey = wanted == 0 ? 0.0 : kInf;
  const detail::PlannerIndex::Adjacent* adjacent = impl_.adjacent.data();
  // With `sphere` an obstacle meeting a sphere blocks every edge in it: the A* leaves
  // such spheres out, exactly and at no cost per edge (the other strategies block only some
  // edges there, which only their tests could tell: too slow here).
  const bool sphereBlocks = q_.strategy == Strategy::Sphere && !inflated_.empty();
  const double* landmarks = impl_.landmarkDist.data();
  const std::size_t L = static_cast<std::size_t>(impl_.landmarkCount);
  std::vector<BucketQueue::Entry>& improved = sc.improved;
  improved.clear();
  for (std::size_t b = 0; wanted > 0 && b < queue.used(); ++b) {
    // (The bucket is looked up again each time: a push may grow the list of buckets.)
    while (!queue.bucket(b).empty()) {
      std::vector<BucketQueue::Entry>& bucket = queue.bucket(b);
      const BucketQueue::Entry top = bucket.back();
      bucket.pop_back();
      const std::uint32_t u = top.node;
      // The next two entries' adjacency lists (their first two cache lines) and the two
      // after them's offsets and spheres, fetched ahead: the first load of a processed node's
      // list was the refinement's main stall (docs/benchmarks.md; 3 to 5 % off the search).
      const std::size_t depth = bucket.size();
      for (std::size_t d = 1; d <= 2 && d <= depth; ++d) {
        const PlannerIndex::Adjacent* list = adjacent + impl_.adjacentBegin[bucket[depth - d].node];
        __builtin_prefetch(list);
        __builtin_prefetch(list + 4);
      }
      for (std::size_t d = 3; d <= 4 && d <= depth; ++d) {
        const std::uint32_t w = bucket[depth - d].node;
        __builtin_prefetch(&impl_.adjacentBegin[w]);
        __builtin_prefetch(&impl_.adjacentSplit[w]);
        __builtin_prefetch(&impl_.nodeSpheres[w]);
      }
      if (top.cost > cost[u]) continue;  // left behind by an improvement
      ++result_.staticSettled;
      if ((via[u] & kWanted) != 0) {
        via[u] &= ~kWanted;
        --wanted;
      }
      if ((via[u] & kFrontier) != 0) frontierF = std::min(frontierF, sc.node(u).g + cost[u]);
      // Uniform rule: the parent offered this sphere's edges (whatever the order of
      // processing: a parent whose cost drops is processed again).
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
            improved.push_back({c, v});
            // H(v) reads the node's landmark row and center: fetched for all the improved
            // neighbours at once, before the first is needed.
            __builtin_prefetch(landmarks + static_cast<std::size_t>(v) * L);
            __builtin_prefetch(&impl_.centers[v]);
          }
        }
      }
      for (const BucketQueue::Entry& e : improved) {
        const double hr = reverseBound(e.node);
        if (hr < kInf)
          queue.push(e.cost + hr, e.cost, e.node, b);  // else not the start's component
      }
      improved.clear();
    }
    const double end =
        b + 1 < BucketQueue::kMaxBuckets ? static_cast<double>(b + 1) * queue.width() : kInf;
    if (wanted == 0 || frontierCovered(end)) {
      // Just below the bucket's end, so that no rounding of key / width can have put a key
      // below K into a later bucket.
      settledKey = end * (1.0 - 1e-12);
      break;
    }
  }
  settledKey_ = settledKey;
  if (record_ != nullptr) {  // what the refinement knows exactly, for the search stage
    record_->refinedAfter = result_.expanded;
    record_->settledByRefinement.clear();
    for (const std::uint32_t n : sc.reverseTouched())
      if (cost[n] + reverseBound(n) <= settledKey)
        record_->settledByRefinement.push_back({impl_.order[n], cost[n]});
    std::sort(record_->settledByRefinement.begin(), record_->settledByRefinement.end(),
              [](const SearchRecord::Settled& a, const SearchRecord::Settled& b) {
                return a.cost < b.cost || (a.cost == b.cost && a.portal < b.portal);
              });
  }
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
