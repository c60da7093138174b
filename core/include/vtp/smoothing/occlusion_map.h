#pragma once
// OcclusionMap of a portal (SPEC 4, thesis 5): a square raster of texels x texels over the
// portal's disk, seen from the focus. A texel is used when its square meets the disk; its
// point is the texel center, or the disk point closest to it for the rim texels whose
// center lies outside (so every disk point is covered and every texel point lies in the
// disk). A texel is visible when the segment from its point to the focus is blocked
// neither by the static geometry (RayScene batch occlusion rays) nor by an obstacle
// frustum (ShadowFrustum contains the point: the frustum's conic cut of the portal plane,
// thesis Fig. 5.1).
// Robustness: the rays are Embree's (single precision, robust mode); the frustum test is
// naive floating point. Queries answer at texel resolution (2 r / texels).
// Thread-safety: immutable after construction; const members may be called concurrently.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "vtp/geometry/disk.h"
#include "vtp/geometry/shadow_frustum.h"

namespace vtp {

class RayScene;

// A point in the disk's plane, in the map's orthonormal frame (u, v) around the center.
struct MapPoint {
  double u = 0.0;
  double v = 0.0;
};

enum class TexelState : std::uint8_t {
  Outside,  // the texel's square does not meet the disk: unused
  Visible,
  Static,   // the static geometry blocks the segment to the focus
  Frustum,  // inside an obstacle's shadow frustum (and not blocked by static geometry)
};

class OcclusionMap {
 public:
  // scene may be null (no static occlusion); frusta may be empty. texels >= 1.
  OcclusionMap(const Disk& disk, const Vec3& focus, const RayScene* scene,
               std::span<const ShadowFrustum> frusta, int texels);

  const Disk& disk() const { return disk_; }
  int texels() const { return n_; }
  double texelSize() const { return 2.0 * disk_.radius / n_; }
  Vec3 axisU() const { return u_; }
  Vec3 axisV() const { return v_; }

  // State and 3D point of texel (i, j), i along u, j along v, 0 <= i, j < texels.
  TexelState state(int i, int j) const { return states_[index(i, j)]; }
  bool visible(int i, int j) const { return state(i, j) == TexelState::Visible; }
  Vec3 texelPoint(int i, int j) const { return points_[index(i, j)]; }
  const std::vector<TexelState>& states() const { return states_; }

  // Orthogonal projection onto the plane and back.
  MapPoint toMap(const Vec3& p) const;
  Vec3 fromMap(const MapPoint& m) const;

  // The used texel whose square holds the projection of p (the nearest used texel when
  // p projects outside the disk).
  struct Texel {
    int i = 0;
    int j = 0;
  };
  Texel texelAt(const Vec3& p) const;
  bool visibleAt(const Vec3& p) const;

  // Closest visible point to p: the disk point closest to p when it lies in a visible
  // texel, else the nearest visible texel point (to the orthogonal projection of p).
  // nullopt when no texel is visible.
  std::optional<Vec3> closestVisible(const Vec3& p) const;
  std::optional<Vec3> closestVisible(const MapPoint& m) const { return closestVisible(fromMap(m)); }

  // Visible texels / used texels (0 when none is used).
  double visibleFraction() const;
  int usedCount() const { return used_; }
  int visibleCount() const { return visible_; }
  // Texels blocked only by frusta: the frustum cut of the portal plane.
  int frustumCount() const { return frustum_; }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(n_) + static_cast<std::size_t>(i);
  }

  Disk disk_;
  Vec3 u_, v_;
  int n_ = 1;
  std::vector<TexelState> states_;
  std::vector<Vec3> points_;
  std::vector<std::uint32_t> visibleList_;  // indices of the visible texels
  int used_ = 0, visible_ = 0, frustum_ = 0;
};

// Conservative test: whether the frustum may meet the ball (angular test against the cone
// plus the near plane). False means they certainly do not meet.
bool mayMeet(const ShadowFrustum& s, const Ball& b);

}  // namespace vtp
