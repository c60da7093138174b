// Over 600 lines: the smoother is one procedure (thesis 5.1: moves, skips and subDivide,
// each certified), whose parts share its state; split, each part would need all of it.
#include "vtp/smoothing/smoother.h"

#include "vtp/scene/motion_validator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

namespace vtp {

Vec3 minimiseOnDisk(const Disk& d, const Vec3& a, const Vec3& b) {
  if (!(d.radius > 0.0)) return d.center;
  const double ha = planeOffset(d, a), hb = planeOffset(d, b);
  // Both on one side: mirror b through the plane (the shortest way touches the plane).
  Vec3 bb = b;
  double hbb = hb;
  if (ha * hb > 0.0) {
    bb = b - d.normal * (2.0 * hb);
    hbb = -hb;
  }
  Vec3 x;
  const double denom = ha - hbb;
  if (std::abs(denom) > 1e-14 * (std::abs(ha) + std::abs(hbb)) && denom != 0.0) {
    x = a + (bb - a) * (ha / denom);
  } else {
    // Both in the plane: every point of segment ab is optimal; take the one nearest the center.
    x = closestPoint(Segment{projectToPlane(d, a), projectToPlane(d, b)}, d.center);
  }
  x = projectToPlane(d, x);
  if (distanceSquared(x, d.center) <= d.radius * d.radius) return x;

  // On the rim: dense sampling, then golden-section refinement around the best sample.
  const Vec3 u = anyPerpendicular(d.normal), v = cross(d.normal, u);
  const auto rim = [&](double t) {
    return d.center + (u * std::cos(t) + v * std::sin(t)) * d.radius;
  };
  const auto cost = [&](double t) {
    const Vec3 p = rim(t);
    return distance(a, p) + distance(p, b);
  };
  constexpr int kSamples = 64;
  const double step = 2.0 * std::numbers::pi / kSamples;
  int best = 0;
  double bestCost = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kSamples; ++k) {
    const double c = cost(k * step);
    if (c < bestCost) {
      bestCost = c;
      best = k;
    }
  }
  const double phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double lo = (best - 1) * step, hi = (best + 1) * step;
  double t1 = hi - phi * (hi - lo), t2 = lo + phi * (hi - lo);
  double c1 = cost(t1), c2 = cost(t2);
  for (int it = 0; it < 80 && hi - lo > 1e-13; ++it) {
    if (c1 < c2) {
      hi = t2;
      t2 = t1;
      c2 = c1;
      t1 = hi - phi * (hi - lo);
      c1 = cost(t1);
    } else {
      lo = t1;
      t1 = t2;
      c1 = c2;
      t2 = lo + phi * (hi - lo);
      c2 = cost(t2);
    }
  }
  const double t = 0.5 * (lo + hi);
  return cost(t) <= bestCost ? rim(t) : rim(best * step);
}

namespace {

using Clock = std::chrono::steady_clock;
using Step = SmoothingRecord::Step;
using Refusal = SmoothingRecord::Step::Refusal;

struct Point {
  Vec3 p;
  int owner = 0;         // coarse node index
  bool frozen = false;   // inserted by subDivide
  bool movable = false;  // has a disk and is neither start nor goal
};

// The parameters' lengths in the scene's unit (SmoothingContext::lengthUnit).
SmoothingParams inUnit(SmoothingParams p, double unit) {
  p.threshold *= unit;
  p.subdivideMinLength *= unit;
  p.adaptedFrustumSlack *= unit;
  return p;
}

class Smoother {
 public:
  Smoother(const CoarsePath& coarse, const SmoothingContext& ctx, const SmoothingParams& params,
           SmoothingRecord* record)
      : coarse_(coarse), ctx_(ctx), params_(inUnit(params, ctx.lengthUnit)), record_(record) {
    const std::size_t n = coarse_.nodes.size();
    maps_.resize(n);
    mapDone_.assign(n, false);
    findFocusSphere();
    for (std::size_t k = 0; k < n; ++k) {
      const PathNode& node = coarse_.nodes[k];
      Point pt;
      pt.p = node.point;
      pt.owner = static_cast<int>(k);
      pt.movable = k > 0 && k + 1 < n && node.disk.has_value();
      points_.push_back(pt);
    }
    if (ctx_.scene != nullptr) {
      // The camera stays in the roadmap's domain (SPEC 2.0); without a roadmap, anywhere.
      Aabb domain;
      if (ctx_.roadmap != nullptr) {
        domain = ctx_.roadmap->domain;
      } else {
        const double inf = std::numeric_limits<double>::infinity();
        domain = Aabb{{-inf, -inf, -inf}, {inf, inf, inf}};
      }
      validator_.emplace(*ctx_.scene, domain, ctx_.cameraRadius);
    }
  }

  SmoothedPath run() {
    const auto t0 = Clock::now();
    SmoothedPath out;
    if (record_ != nullptr) record_->initial = positions();
    if (params_.alwaysMap)  // every inner node's map, for the record (moves unchanged)
      for (std::size_t k = 1; k + 1 < points_.size(); ++k)
        if (points_[k].movable) map(points_[k].owner, true);
    for (int it = 0; it < params_.maxIterations && points_.size() > 2; ++it) {
      iteration_ = it;
      const double moved = iterate();
      out.iterations = it + 1;
      if (record_ != nullptr) record_->iterations.push_back(positions());
      if (moved < params_.threshold) break;
    }
    out.points = positions();
    for (const Point& p : points_) {
      out.owner.push_back(p.owner);
      out.frozen.push_back(p.frozen);
    }
    out.subdivisions = subdivisions_;
    out.ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return out;
  }

 private:
  std::vector<Vec3> positions() const {
    std::vector<Vec3> out;
    out.reserve(points_.size());
    for (const Point& p : points_)
      out.push_back(p.p);
    return out;
  }

  void push(Step s) {
    if (record_ == nullptr) return;
    s.iteration = iteration_;
    record_->steps.push_back(s);
  }

  // One pass from the second to the second-last point; returns the largest move.
  double iterate() {
    double largest = 0.0;
    std::size_t i = 1;
    while (i + 1 < points_.size()) {
      const Point n = points_[i];  // a copy: adapted() and skip() change points_
      if (n.frozen) {
        ++i;
        continue;
      }
      const Vec3 prev = points_[i - 1].p, next = points_[i + 1].p;
      // Cases 1 to 3: a neighbour inside a frustum; the frustum rule is dropped.
      const bool special = insideFrustum(prev) || insideFrustum(next);
      const bool directObstacle = meetsObstacle(prev, next);
      const bool directFrustum = !special && entersFrustum(prev, next);

      bool trySkip = params_.allowSkips && !directObstacle;
      if (!special && (directObstacle || directFrustum)) {
        trySkip = false;
        if (n.movable) {
          const std::size_t inserted = adapted(i, largest);
          if (inserted > 0) {
            i += inserted;
            continue;
          }
        }
      }
      if (trySkip && skip(i, special)) {
        largest = std::max(largest, distance(Segment{prev, next}, n.p));
        continue;  // the next point now sits at i
      }
      if (n.movable) largest = std::max(largest, move(i, special));
      ++i;
    }
    return largest;
  }

  // Skip rule: the direct connection keeps clearance rc, meets no inflated obstacle, enters
  // no frustum (case 4) and, for a node whose map restricts it, sees the focus no less.
  bool skip(std::size_t i, bool special) {
    const Vec3 prev = points_[i - 1].p, next = points_[i + 1].p, cur = points_[i].p;
    const std::vector<Vec3> before{prev, cur, next}, after{prev, next};
    if (!acceptable(before, after, !special)) return false;
    bool visibilityKept = false;
    if (const OcclusionMap* m = map(points_[i].owner, false);
        m != nullptr && ctx_.scene != nullptr && restricts(points_[i].owner)) {
      if (staticVisible(after) + 1e-9 < staticVisible(before)) return false;
      visibilityKept = true;
    }
    Step s;
    s.node = static_cast<int>(i);
    s.kind = Step::Kind::Skip;
    s.wayFrom = prev;
    s.wayTo = next;
    s.frustumRule = !special;
    s.visibilityKept = visibilityKept;
    s.before = cur;
    s.after = closestPoint(Segment{prev, next}, cur);
    s.owner = points_[i].owner;
    push(s);
    points_.erase(points_.begin() + static_cast<std::ptrdiff_t>(i));
    return true;
  }

  // Regular smoothing of point i; returns how far it moved.
  double move(std::size_t i, bool special) {
    Point& n = points_[i];
    const Disk& disk = *coarse_.nodes[static_cast<std::size_t>(n.owner)].disk;
    const Vec3 prev = points_[i - 1].p, next = points_[i + 1].p, old = n.p;
    const Vec3 candidate = minimiseOnDisk(disk, prev, next);
    Vec3 target = candidate;
    const OcclusionMap* m = restricts(n.owner) ? map(n.owner, false) : nullptr;
    if (m != nullptr) target = bestAllowed(*m, prev, next, candidate, special);
    if (distance(target, old) < 1e-12) return 0.0;

    const std::vector<Vec3> before{prev, old, next};
    Vec3 x = target;
    Refusal first = Refusal::None;  // what refused the full move
    for (int attempt = 0; attempt < 5; ++attempt, x = lerp(old, x, 0.5)) {
      const Refusal why = m != nullptr && !allowedAt(*m, x, special)
                              ? Refusal::Texel
                              : refusal(before, {prev, x, next}, !special);
      if (why != Refusal::None) {
        if (attempt == 0) first = why;
        continue;
      }
      Step s;
      s.node = static_cast<int>(i);
      s.kind = Step::Kind::Move;
      s.before = old;
      s.after = x;
      s.candidate = candidate;
      s.target = target;
      s.halvings = attempt;
      s.refused = first;
      s.owner = n.owner;
      push(s);
      n.p = x;
      return distance(x, old);
    }
    Step s;
    s.node = static_cast<int>(i);
    s.kind = Step::Kind::Reject;
    s.before = old;
    s.after = target;
    s.candidate = candidate;
    s.target = target;
    s.halvings = 4;
    s.refused = first;
    s.owner = n.owner;
    push(s);
    return 0.0;
  }

  // Adapted smoothing (thesis 5.1): subDivide on the node's occlusion map; the points replace
  // node i and are frozen. Returns how many points were inserted (0: rejected).
  std::size_t adapted(std::size_t i, double& largest) {
    const Point n = points_[i];
    const OcclusionMap* m = map(n.owner, true);
    if (m == nullptr || m->visibleCount() == 0) return 0;
    const Vec3 prev = points_[i - 1].p, next = points_[i + 1].p;
    std::vector<Vec3> list;
    const std::size_t firstStep = record_ != nullptr ? record_->steps.size() : 0;
    subDivide(*m, prev, next, list, 1, static_cast<int>(i), n.owner);
    std::vector<Vec3> chain{prev};
    chain.insert(chain.end(), list.begin(), list.end());
    chain.push_back(next);
    const bool accepted =
        !list.empty() && acceptable({prev, n.p, next}, chain, true, params_.adaptedFrustumSlack);
    recordSubDivision(i, n.owner, firstStep, list, accepted);
    if (!accepted) return 0;
    for (const Vec3& q : list)
      largest = std::max(largest, distance(q, n.p));
    std::vector<Point> inserted;
    for (const Vec3& q : list)
      inserted.push_back(Point{q, n.owner, true, false});
    points_.erase(points_.begin() + static_cast<std::ptrdiff_t>(i));
    points_.insert(points_.begin() + static_cast<std::ptrdiff_t>(i), inserted.begin(),
                   inserted.end());
    ++subdivisions_;
    return inserted.size();
  }

  // The record of one adapted() call: its subDivide steps, the points they yielded and
  // whether they replaced node i.
  void recordSubDivision(std::size_t i, int owner, std::size_t firstStep,
                         const std::vector<Vec3>& list, bool accepted) {
    if (record_ == nullptr || record_->steps.size() == firstStep) return;
    SmoothingRecord::SubDivision d;
    d.iteration = iteration_;
    d.node = static_cast<int>(i);
    d.owner = owner;
    d.firstStep = static_cast<int>(firstStep);
    d.calls = static_cast<int>(record_->steps.size() - firstStep);
    for (std::size_t k = firstStep; k < record_->steps.size(); ++k)
      d.depth = std::max(d.depth, record_->steps[k].depth);
    d.points = list;
    d.accepted = accepted;
    record_->subdivisions.push_back(std::move(d));
  }

  // Thesis pseudo-code: new_p = "closest point to mid that is not in the occluded area". At
  // depth 1 that is the closest visible point of n_i's occlusion map (n_i's new position, on
  // its disk); deeper, the midpoints lie between the disks and n_i's map would fold them all
  // onto the same texel, so the blocked part of the half (blockedProbe) is pushed to the
  // nearest point outside every frustum and inflated obstacle instead. Halves that still meet an
  // obstacle or a frustum recurse until the depth cap or until they are shorter than
  // subdivideMinLength.
  void subDivide(const OcclusionMap& m, const Vec3& prev, const Vec3& next, std::vector<Vec3>& list,
                 int depth, int node, int owner) {
    if (depth > params_.subdivideDepth) return;
    const Vec3 mid = lerp(prev, next, 0.5);
    Vec3 p;
    if (depth == 1) {
      const std::optional<Vec3> found = m.closestVisible(mid);
      if (!found) return;
      p = *found;
    } else {
      p = pushOut(blockedProbe(prev, next, mid));
    }
    Step s;
    s.node = node;
    s.kind = Step::Kind::SubDivide;
    s.before = mid;
    s.after = p;
    s.depth = depth;
    s.owner = owner;
    if (record_ != nullptr) whatItMeets(prev, next, s);
    push(s);
    const double minLength = params_.subdivideMinLength;
    if (distance(p, prev) < minLength || distance(p, next) < minLength) return;
    const auto blocked = [&](const Vec3& a, const Vec3& b) {
      return distance(a, b) > minLength && (meetsObstacle(a, b) || entersFrustum(a, b));
    };
    if (blocked(prev, p)) subDivide(m, prev, p, list, depth + 1, node, owner);
    list.push_back(p);
    if (blocked(p, next)) subDivide(m, p, next, list, depth + 1, node, owner);
  }

  // The point of ab to push out: the midpoint when it is blocked, else the middle of the
  // first frustum interval, else the segment point nearest a met obstacle's center. (A half
  // often clips the cone only near its end, where the midpoint is clear.)
  Vec3 blockedProbe(const Vec3& a, const Vec3& b, const Vec3& mid) const {
    if (insideFrustum(mid)) return mid;
    for (const Ball& o : ctx_.obstacles)
      if (contains(o, mid)) return mid;
    for (const ShadowFrustum& f : ctx_.frusta)
      if (const auto i = segmentInterval(f, Segment{a, b}))
        return lerp(a, b, 0.5 * (i->t0 + i->t1));
    for (const Ball& o : ctx_.obstacles)
      if (intersects(Segment{a, b}, o)) return closestPoint(Segment{a, b}, o.center);
    return mid;
  }

  // The nearest point outside every frustum and inflated obstacle (a few rounds of pushing
  // out of whichever contains the point, by a margin of 1 mm in a metre scene; the last round may
  // still be inside when the regions overlap).
  Vec3 pushOut(Vec3 p) const {
    const double margin = 1e-3 * ctx_.lengthUnit;
    for (int round = 0; round < 8; ++round) {
      bool moved = false;
      for (const ShadowFrustum& f : ctx_.frusta) {
        if (!contains(f, p)) continue;
        const Vec3 a = f.cone.axis, q = p - f.cone.vertex;
        const double along = dot(a, q);
        Vec3 radial = q - a * along;
        const double rho = length(radial);
        const Vec3 r = rho > 1e-12 * (1.0 + along) ? radial / rho : anyPerpendicular(a);
        const double c = f.cone.cosHalfAngle, sn = std::sqrt(std::max(0.0, 1.0 - c * c));
        // Lateral surface: foot on the boundary line, then outward along its normal.
        const Vec3 w = a * c + r * sn, out = r * c - a * sn;
        const Vec3 lateral = f.cone.vertex + w * std::max(0.0, dot(q, w)) + out * margin;
        // Near plane: back toward the focus just past the touching circle's plane.
        const Vec3 front = p - a * (along - f.nearOffset + margin);
        p = distanceSquared(lateral, p) <= distanceSquared(front, p) ? lateral : front;
        moved = true;
      }
      for (const Ball& o : ctx_.obstacles) {
        const Vec3 d = p - o.center;
        const double l = length(d);
        if (l > o.radius) continue;
        p = o.center + (l > 0.0 ? d / l : Vec3{0, 0, 1}) * (o.radius + margin);
        moved = true;
      }
      if (!moved) break;
    }
    return p;
  }

  // The minimiser over the allowed texels: the continuous one when its texel is allowed,
  // else the best allowed texel point; the continuous one when no texel is allowed.
  static Vec3 bestAllowed(const OcclusionMap& m, const Vec3& a, const Vec3& b,
                          const Vec3& candidate, bool special) {
    if (allowedAt(m, candidate, special)) return candidate;
    double best = std::numeric_limits<double>::infinity();
    Vec3 out = candidate;
    for (int j = 0; j < m.texels(); ++j) {
      for (int i = 0; i < m.texels(); ++i) {
        if (!allowed(m.state(i, j), special)) continue;
        const Vec3 p = m.texelPoint(i, j);
        const double c = distance(a, p) + distance(p, b);
        if (c < best) {
          best = c;
          out = p;
        }
      }
    }
    return out;
  }
  static bool allowed(TexelState s, bool special) {
    return s == TexelState::Visible || (special && s == TexelState::Frustum);
  }
  static bool allowedAt(const OcclusionMap& m, const Vec3& p, bool special) {
    const OcclusionMap::Texel t = m.texelAt(p);
    return allowed(m.state(t.i, t.j), special);
  }

  // New segments replacing old ones: static clearance at least rc and inside the domain, no
  // obstacle approached deeper than before, and (frustumRule) no more frustum-covered length.
  bool acceptable(const std::vector<Vec3>& before, const std::vector<Vec3>& after, bool frustumRule,
                  double frustumSlack = 0.0) const {
    return refusal(before, after, frustumRule, frustumSlack) == Refusal::None;
  }
  // The first of the rules above that `after` breaks, in the order they are checked.
  Refusal refusal(const std::vector<Vec3>& before, const std::vector<Vec3>& after, bool frustumRule,
                  double frustumSlack = 0.0) const {
    for (const Ball& o : ctx_.obstacles) {
      const double dNew = chainDistance(after, o.center);
      if (dNew <= o.radius && dNew < chainDistance(before, o.center) - 1e-12)
        return Refusal::Obstacle;
    }
    if (frustumRule && !ctx_.frusta.empty() &&
        coveredLength(after) > coveredLength(before) + frustumSlack + 1e-9)
      return Refusal::Shadow;
    // Static clearance rc along every new segment, exact (motion_validator.h).
    if (validator_) {
      for (std::size_t k = 0; k + 1 < after.size(); ++k)
        if (!validator_->segmentValid(after[k], after[k + 1])) return Refusal::Clearance;
    }
    return Refusal::None;
  }

  static double chainDistance(const std::vector<Vec3>& chain, const Vec3& p) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k + 1 < chain.size(); ++k)
      d = std::min(d, distance(Segment{chain[k], chain[k + 1]}, p));
    return d;
  }
  double coveredLength(const std::vector<Vec3>& chain) const {
    double l = 0.0;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const Segment s{chain[k], chain[k + 1]};
      l += coveredFraction(ctx_.frusta, s).fraction * distance(s.a, s.b);
    }
    return l;
  }

  // Fraction of samples (about every 0.1 m in a metre scene, at most 32 per segment) that
  // see the focus past the static geometry.
  double staticVisible(const std::vector<Vec3>& chain) const {
    std::vector<Vec3> from;
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const int n = std::clamp(
          static_cast<int>(distance(chain[k], chain[k + 1]) / (0.1 * ctx_.lengthUnit)), 1, 32);
      for (int q = 0; q < n; ++q)
        from.push_back(lerp(chain[k], chain[k + 1], (q + 0.5) / n));
    }
    std::vector<Vec3> to(from.size(), ctx_.focus);
    std::vector<std::uint8_t> blocked(from.size(), 0);
    ctx_.scene->occluded(from, to, blocked);
    const auto seen = std::count(blocked.begin(), blocked.end(), std::uint8_t{0});
    return from.empty() ? 1.0 : static_cast<double>(seen) / static_cast<double>(from.size());
  }

  bool meetsObstacle(const Vec3& a, const Vec3& b) const {
    for (const Ball& o : ctx_.obstacles)
      if (intersects(Segment{a, b}, o)) return true;
    return false;
  }
  // For the record: the first inflated obstacle and frustum ab meets, the length in each.
  void whatItMeets(const Vec3& a, const Vec3& b, Step& s) const {
    s.wayFrom = a, s.wayTo = b;
    const Segment seg{a, b};
    const double len = distance(a, b);
    for (std::size_t k = 0; k < ctx_.obstacles.size() && s.metObstacle < 0; ++k)
      if (const auto in = lineBallInterval(seg, ctx_.obstacles[k]);
          in && in->t1 >= 0.0 && in->t0 <= 1.0) {
        s.metObstacle = static_cast<int>(k);
        s.obstacleLength = (std::min(in->t1, 1.0) - std::max(in->t0, 0.0)) * len;
      }
    for (std::size_t k = 0; k < ctx_.frusta.size() && s.metFrustum < 0; ++k)
      if (const auto in = segmentInterval(ctx_.frusta[k], seg)) {
        s.metFrustum = static_cast<int>(k);
        s.frustumLength = (in->t1 - in->t0) * len;
      }
  }
  bool entersFrustum(const Vec3& a, const Vec3& b) const {
    for (const ShadowFrustum& f : ctx_.frusta)
      if (segmentInterval(f, Segment{a, b})) return true;
    return false;
  }
  bool insideFrustum(const Vec3& p) const {
    for (const ShadowFrustum& f : ctx_.frusta)
      if (contains(f, p)) return true;
    return false;
  }

  // Static visibility of the spheres before and after node k, from the focus sphere.
  bool partial(int k) const {
    if (ctx_.roadmap == nullptr || focusSphere_ == kNoIndex || k <= 0) return false;
    const VisibilityTable& v = ctx_.roadmap->visibility;
    for (const std::uint32_t s : {coarse_.nodes[static_cast<std::size_t>(k) - 1].sphereToNext,
                                  coarse_.nodes[static_cast<std::size_t>(k)].sphereToNext}) {
      if (s == kNoIndex || s >= v.size() || focusSphere_ >= v.size()) continue;
      const double x = v.get(focusSphere_, s);
      if (x > 0.0 && x < 1.0) return true;
    }
    return false;
  }
  bool frustumMayCut(int k) const {
    const auto& disk = coarse_.nodes[static_cast<std::size_t>(k)].disk;
    if (!disk) return false;
    for (const ShadowFrustum& f : ctx_.frusta)
      if (mayMeet(f, Ball{disk->center, disk->radius})) return true;
    return false;
  }
  // Where node k's map restricts its moves (thesis 5.1); alwaysMap only shows the maps.
  bool restricts(int k) const { return partial(k) || frustumMayCut(k); }

  // The lazily computed map of coarse node k; force: also when nothing asks for one.
  const OcclusionMap* map(int k, bool force) {
    const auto idx = static_cast<std::size_t>(k);
    const auto& disk = coarse_.nodes[idx].disk;
    if (!disk) return nullptr;
    if (!mapDone_[idx] && (force || restricts(k))) {
      mapDone_[idx] = true;
      maps_[idx].emplace(*disk, ctx_.focus, ctx_.scene, ctx_.frusta, params_.texels);
      if (record_ != nullptr) record_->maps.push_back({k, coarse_.nodes[idx].portal, *maps_[idx]});
    }
    return maps_[idx] ? &*maps_[idx] : nullptr;
  }

  // SPEC 3: the containing sphere with the nearest center, else the nearest sphere.
  void findFocusSphere() {
    focusSphere_ = ctx_.focusSphere;
    if (focusSphere_ != kNoIndex || ctx_.roadmap == nullptr) return;
    double bestIn = std::numeric_limits<double>::infinity();
    double bestOut = std::numeric_limits<double>::infinity();
    std::uint32_t in = kNoIndex, out = kNoIndex;
    const auto& spheres = ctx_.roadmap->spheres;
    for (std::size_t s = 0; s < spheres.size(); ++s) {
      const double d = distance(spheres[s].center, ctx_.focus);
      if (d <= spheres[s].radius && d < bestIn) {
        bestIn = d;
        in = static_cast<std::uint32_t>(s);
      }
      if (d - spheres[s].radius < bestOut) {
        bestOut = d - spheres[s].radius;
        out = static_cast<std::uint32_t>(s);
      }
    }
    focusSphere_ = in != kNoIndex ? in : out;
  }

  const CoarsePath& coarse_;
  const SmoothingContext& ctx_;
  const SmoothingParams params_;  // lengths in the scene unit (inUnit)
  SmoothingRecord* record_;
  std::vector<Point> points_;
  std::vector<std::optional<OcclusionMap>> maps_;
  std::vector<bool> mapDone_;
  std::uint32_t focusSphere_ = kNoIndex;
  std::optional<MotionValidator> validator_;  // without a scene: no static clearance
  int iteration_ = 0;
  int subdivisions_ = 0;
};

}  // namespace

SmoothedPath smoothPath(const CoarsePath& coarse, const SmoothingContext& context,
                        const SmoothingParams& params, SmoothingRecord* record) {
  Smoother s(coarse, context, params, record);
  return s.run();
}

}  // namespace vtp
