#include "vtp/smoothing/occlusion_map.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vtp/scene/ray_scene.h"

namespace vtp {

OcclusionMap::OcclusionMap(const Disk& disk, const Vec3& focus, const RayScene* scene,
                           std::span<const ShadowFrustum> frusta, int texels)
    : disk_(disk), n_(std::max(1, texels)) {
  u_ = anyPerpendicular(disk_.normal);
  v_ = cross(disk_.normal, u_);
  const std::size_t count = static_cast<std::size_t>(n_) * static_cast<std::size_t>(n_);
  states_.assign(count, TexelState::Outside);
  points_.assign(count, disk_.center);

  // Used texels: the square meets the disk (its closest point to the center is inside).
  const double h = texelSize(), r = disk_.radius;
  std::vector<std::uint32_t> used;
  used.reserve(count);
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      const double u0 = -r + i * h, v0 = -r + j * h;
      const double cu = std::clamp(0.0, u0, u0 + h), cv = std::clamp(0.0, v0, v0 + h);
      if (cu * cu + cv * cv > r * r) continue;
      const Vec3 c = fromMap({u0 + 0.5 * h, v0 + 0.5 * h});
      points_[index(i, j)] = closestPoint(disk_, c);
      states_[index(i, j)] = TexelState::Visible;
      used.push_back(static_cast<std::uint32_t>(index(i, j)));
    }
  }
  used_ = static_cast<int>(used.size());

  // Static occlusion: one batch of rays from the texel points to the focus.
  if (scene != nullptr && !used.empty()) {
    std::vector<Vec3> from(used.size()), to(used.size(), focus);
    std::vector<std::uint8_t> blocked(used.size(), 0);
    for (std::size_t k = 0; k < used.size(); ++k)
      from[k] = points_[used[k]];
    scene->occluded(from, to, blocked);
    for (std::size_t k = 0; k < used.size(); ++k)
      if (blocked[k] != 0) states_[used[k]] = TexelState::Static;
  }

  // Frustum cut: only the frusta that may meet the disk's bounding ball are tested.
  std::vector<const ShadowFrustum*> near;
  for (const ShadowFrustum& s : frusta)
    if (mayMeet(s, Ball{disk_.center, disk_.radius})) near.push_back(&s);
  for (const std::uint32_t k : used) {
    if (states_[k] != TexelState::Visible) continue;
    for (const ShadowFrustum* s : near) {
      if (contains(*s, points_[k])) {
        states_[k] = TexelState::Frustum;
        ++frustum_;
        break;
      }
    }
  }
  for (const std::uint32_t k : used)
    if (states_[k] == TexelState::Visible) visibleList_.push_back(k);
  visible_ = static_cast<int>(visibleList_.size());
}

MapPoint OcclusionMap::toMap(const Vec3& p) const {
  const Vec3 rel = p - disk_.center;
  return {dot(rel, u_), dot(rel, v_)};
}

Vec3 OcclusionMap::fromMap(const MapPoint& m) const {
  return disk_.center + u_ * m.u + v_ * m.v;
}

OcclusionMap::Texel OcclusionMap::texelAt(const Vec3& p) const {
  const MapPoint m = toMap(p);
  const double h = texelSize(), r = disk_.radius;
  const auto cell = [&](double x) {
    if (!(h > 0.0)) return 0;
    return std::clamp(static_cast<int>(std::floor((x + r) / h)), 0, n_ - 1);
  };
  Texel t{cell(m.u), cell(m.v)};
  if (state(t.i, t.j) != TexelState::Outside) return t;
  // Outside the disk: the nearest used texel point.
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < n_; ++j) {
    for (int i = 0; i < n_; ++i) {
      if (state(i, j) == TexelState::Outside) continue;
      const double d2 = distanceSquared(texelPoint(i, j), p);
      if (d2 < best) {
        best = d2;
        t = {i, j};
      }
    }
  }
  return t;
}

bool OcclusionMap::visibleAt(const Vec3& p) const {
  const Texel t = texelAt(p);
  return visible(t.i, t.j);
}

std::optional<Vec3> OcclusionMap::closestVisible(const Vec3& p) const {
  if (visibleList_.empty()) return std::nullopt;
  const Vec3 q = closestPoint(disk_, p);
  if (visibleAt(q)) return q;  // already in a visible texel
  double best = std::numeric_limits<double>::infinity();
  Vec3 out = disk_.center;
  for (const std::uint32_t k : visibleList_) {
    const double d2 = distanceSquared(points_[k], q);
    if (d2 < best) {
      best = d2;
      out = points_[k];
    }
  }
  return out;
}

double OcclusionMap::visibleFraction() const {
  return used_ == 0 ? 0.0 : static_cast<double>(visible_) / used_;
}

bool mayMeet(const ShadowFrustum& s, const Ball& b) {
  const Vec3 w = b.center - s.cone.vertex;
  const double along = dot(s.cone.axis, w);
  // The near plane: the ball must reach beyond it.
  if (along + b.radius < s.nearOffset) return false;
  const double d = length(w);
  if (d <= b.radius) return true;
  // Angular test: angle(axis, w) <= half-angle + angular radius of the ball.
  const double halfAngle = std::acos(std::clamp(s.cone.cosHalfAngle, -1.0, 1.0));
  const double angle = std::acos(std::clamp(along / d, -1.0, 1.0));
  const double ballAngle = std::asin(std::clamp(b.radius / d, 0.0, 1.0));
  return angle <= halfAngle + ballAngle + 1e-12;
}

}  // namespace vtp
