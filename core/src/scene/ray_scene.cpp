#include "vtp/scene/ray_scene.h"

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "vtp/geometry/triangle_distance.h"
#include "vtp/scene/scene_loader.h"

namespace vtp {

// --- floating-point mode ------------------------------------------------------------------
namespace {
constexpr unsigned kFtzDaz = _MM_FLUSH_ZERO_ON | _MM_DENORMALS_ZERO_ON;  // 0x8040
}

FlushToZeroScope::FlushToZeroScope() : saved_(_mm_getcsr()) {
  if ((saved_ & kFtzDaz) != kFtzDaz) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    changed_ = true;
  }
}

FlushToZeroScope::~FlushToZeroScope() {
  if (changed_) _mm_setcsr(saved_);
}

namespace {

// --- Embree errors -------------------------------------------------------------------------
// The callback may run on any thread; it records the first error, the caller throws.
struct ErrorSink {
  std::mutex mutex;
  std::string first;
  bool failed = false;
};

void onEmbreeError(void* user, RTCError code, const char* message) {
  auto* sink = static_cast<ErrorSink*>(user);
  const std::lock_guard lock(sink->mutex);
  if (sink->failed) return;
  sink->failed = true;
  sink->first = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                (message != nullptr ? message : "(no message)");
}

// The smallest float >= x (a search radius must never round down).
float floatAtLeast(double x) {
  const auto f = static_cast<float>(x);
  return static_cast<double>(f) >= x ? f
                                     : std::nextafter(f, std::numeric_limits<float>::infinity());
}

// Five fixed, generic (no axis-aligned, no coplanar-looking) directions for inside().
constexpr Vec3 kInsideDirections[5] = {{0.267, 0.534, 0.802},
                                       {-0.701, 0.123, 0.702},
                                       {0.577, -0.780, 0.241},
                                       {-0.408, -0.352, -0.842},
                                       {0.842, 0.301, -0.447}};

struct WeldKey {
  std::uint64_t x, y, z;
  bool operator==(const WeldKey&) const = default;
};
struct WeldHash {
  std::size_t operator()(const WeldKey& k) const {
    return static_cast<std::size_t>(k.x * 0x9E3779B97F4A7C15ull ^
                                    (k.y + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^
                                    k.z * 0x165667B19E3779F9ull);
  }
};

}  // namespace

// --- the scene ----------------------------------------------------------------------------
struct RayScene::Impl {
  ErrorSink errors;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::vector<Vec3> vertices;  // double copies for exact-ish queries
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<float> vertexBuffer;  // 3 floats per vertex + 1 pad float
  std::vector<std::uint32_t> indexBuffer;
  std::size_t sharedEdges = 0;
  std::size_t inconsistentEdges = 0;
  bool twoSided = false;
  // Embree's vertices and queries are floats, relative to this point: the centre of the
  // vertices' bounds when the scene lies farther from the origin than its own size (a
  // building in UTM coordinates, 5e6 m out, had floats 0.5 m apart: a goal 1 m inside a
  // room offset by 1e8 was "inside geometry", the ninth hostile campaign), else the origin
  // (a scene around the origin is queried exactly as before).
  Vec3 origin;
  double coordinateMax = 0.0;  // largest |coordinate| of a vertex, relative to origin

  Vec3 local(const Vec3& p) const { return p - origin; }

  // What float rounding of the BVH's vertices and of a query centre near p can hide: a
  // few float ulps of the largest coordinate involved. Point queries search this much
  // farther, so that rounding never culls a triangle nearer than the radius asked for.
  double floatSlack(const Vec3& p) const {
    const Vec3 q = local(p);
    const double m = std::max({coordinateMax, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    return m * 0x1.0p-20;
  }

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
    if (device != nullptr) rtcReleaseDevice(device);
  }

  void check(const char* what) {
    const std::lock_guard lock(errors.mutex);
    if (errors.failed) throw SceneError(std::string("RayScene: ") + what + ": " + errors.first);
  }

  Vec3 normal(std::uint32_t prim) const {
    const auto& t = triangles[prim];
    return cross(vertices[t[1]] - vertices[t[0]], vertices[t[2]] - vertices[t[0]]);
  }

  void checkOrientation() {
    // Weld corners by exact position, then count directed traversals per undirected edge.
    std::unordered_map<WeldKey, std::uint32_t, WeldHash> weld;
    std::vector<std::uint32_t> id(vertices.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      const Vec3& v = vertices[i];
      const WeldKey k{std::bit_cast<std::uint64_t>(v.x + 0.0),
                      std::bit_cast<std::uint64_t>(v.y + 0.0),
                      std::bit_cast<std::uint64_t>(v.z + 0.0)};
      id[i] = weld.try_emplace(k, static_cast<std::uint32_t>(weld.size())).first->second;
    }
    struct Count {
      std::uint32_t forward = 0;
      std::uint32_t backward = 0;
    };
    std::unordered_map<std::uint64_t, Count> edges;
    edges.reserve(triangles.size() * 3 / 2 + 1);
    for (const auto& t : triangles) {
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t u = id[t[e]];
        const std::uint32_t v = id[t[(e + 1) % 3]];
        if (u == v) continue;
        Count& c = edges[(std::uint64_t{std::min(u, v)} << 32) | std::max(u, v)];
        (u < v ? c.forward : c.backward) += 1;
      }
    }
    for (const auto& [key, c] : edges) {
      if (c.forward + c.backward < 2) continue;  // boundary edge of an open shell
      ++sharedEdges;
      if (c.forward != c.backward) ++inconsistentEdges;
    }
    twoSided = sharedEdges > 0 && static_cast<double>(inconsistentEdges) >
                                      kTwoSidedFraction * static_cast<double>(sharedEdges);
  }
};

RayScene::RayScene(const TriangleMesh& mesh) : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.vertices = mesh.vertices;
  s.triangles = mesh.triangles;
  for (const auto& t : s.triangles) {
    for (std::uint32_t i : t) {
      if (i >= s.vertices.size()) throw SceneError("RayScene: triangle index out of range");
    }
  }

  // Device first, its error callback immediately after.
  s.device = rtcNewDevice("verbose=0");
  if (s.device == nullptr) {
    throw SceneError("RayScene: cannot create an Embree device (error " +
                     std::to_string(static_cast<int>(rtcGetDeviceError(nullptr))) + ")");
  }
  rtcSetDeviceErrorFunction(s.device, onEmbreeError, &s.errors);

  s.scene = rtcNewScene(s.device);
  s.check("rtcNewScene");
  rtcSetSceneFlags(s.scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(s.scene, RTC_BUILD_QUALITY_HIGH);

  // Shared buffers owned here; the vertex buffer carries one pad float so that Embree's
  // 16-byte load of the last vertex stays inside the allocation.
  s.vertexBuffer.resize(s.vertices.size() * 3 + 1, 0.0f);
  if (!s.triangles.empty()) {
    // (Over the triangles' corners: a stray vertex at (0, 0, 0) must not undo the shift.)
    Vec3 lo = s.vertices[s.triangles[0][0]], hi = lo;
    for (const auto& t : s.triangles)
      for (const std::uint32_t i : t) {
        const Vec3& v = s.vertices[i];
        lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
        hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
      }
    const Vec3 centre = (lo + hi) * 0.5;
    const double size = length(hi - lo);
    if (std::max({std::abs(centre.x), std::abs(centre.y), std::abs(centre.z)}) > size)
      s.origin = centre;
  }
  for (const Vec3& v : s.vertices) {
    const Vec3 q = s.local(v);
    s.coordinateMax = std::max({s.coordinateMax, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
  }
  for (std::size_t i = 0; i < s.vertices.size(); ++i) {
    const Vec3 q = s.local(s.vertices[i]);
    s.vertexBuffer[3 * i + 0] = static_cast<float>(q.x);
    s.vertexBuffer[3 * i + 1] = static_cast<float>(q.y);
    s.vertexBuffer[3 * i + 2] = static_cast<float>(q.z);
  }
  s.indexBuffer.reserve(s.triangles.size() * 3);
  for (const auto& t : s.triangles)
    s.indexBuffer.insert(s.indexBuffer.end(), t.begin(), t.end());

  if (!s.triangles.empty()) {
    RTCGeometry geom = rtcNewGeometry(s.device, RTC_GEOMETRY_TYPE_TRIANGLE);
    s.check("rtcNewGeometry");
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                               s.vertexBuffer.data(), 0, 3 * sizeof(float), s.vertices.size());
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               s.indexBuffer.data(), 0, 3 * sizeof(std::uint32_t),
                               s.triangles.size());
    rtcCommitGeometry(geom);
    rtcAttachGeometry(s.scene, geom);
    rtcReleaseGeometry(geom);
    s.check("geometry setup");
  }
  rtcCommitScene(s.scene);
  s.check("rtcCommitScene");

  s.checkOrientation();
}

RayScene::~RayScene() = default;
RayScene::RayScene(RayScene&&) noexcept = default;
RayScene& RayScene::operator=(RayScene&&) noexcept = default;

namespace {

// Fills one ray for the open segment (a, b); false when the segment is too short to block.
// The end gap scales with the segment and its coordinates so it stays above float
// resolution (about 16 ulps) where the scene's coordinates are large.
bool segmentRay(const Vec3& ga, const Vec3& gb, const Vec3& origin, RTCRay& r) {
  const Vec3 a = ga - origin, b = gb - origin;  // the scene's float frame (Impl::origin)
  const Vec3 d = b - a;
  const double len = length(d);
  if (!isFinite(a) || !isFinite(b)) return false;
  const double scale = std::max({1.0, len, std::abs(a.x), std::abs(a.y), std::abs(a.z),
                                 std::abs(b.x), std::abs(b.y), std::abs(b.z)});
  const double gap = RayScene::kSegmentEpsilon * scale;
  if (!(len > 2.0 * gap)) return false;
  r.org_x = static_cast<float>(a.x);
  r.org_y = static_cast<float>(a.y);
  r.org_z = static_cast<float>(a.z);
  r.dir_x = static_cast<float>(d.x);
  r.dir_y = static_cast<float>(d.y);
  r.dir_z = static_cast<float>(d.z);
  r.tnear = static_cast<float>(gap / len);
  r.tfar = static_cast<float>(1.0 - gap / len);
  r.time = 0.0f;
  r.mask = 0xFFFFFFFFu;
  r.id = 0;
  r.flags = 0;
  return true;
}

}  // namespace

bool RayScene::occluded(const Vec3& a, const Vec3& b) const {
  RTCRay r;
  if (!segmentRay(a, b, impl_->origin, r)) return false;
  const FlushToZeroScope ftz;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.0f;  // a hit sets tfar to -inf
}

void RayScene::occluded(std::span<const Vec3> a, std::span<const Vec3> b,
                        std::span<std::uint8_t> blocked) const {
  if (a.size() != b.size() || a.size() != blocked.size()) {
    throw std::invalid_argument("RayScene::occluded: spans of different sizes");
  }
  const FlushToZeroScope ftz;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  RTCRay8 packet;            // RTC_ALIGN(32) in Embree's header
  alignas(32) int valid[8];  // an unaligned valid mask crashes rtcOccluded8
  for (std::size_t base = 0; base < a.size(); base += 8) {
    const std::size_t n = std::min<std::size_t>(8, a.size() - base);
    bool any = false;
    for (std::size_t k = 0; k < 8; ++k) {
      RTCRay r;
      const bool ok = k < n && segmentRay(a[base + k], b[base + k], impl_->origin, r);
      valid[k] = ok ? -1 : 0;
      if (!ok) {
        // Inactive lanes still get finite data.
        packet.org_x[k] = packet.org_y[k] = packet.org_z[k] = 0.0f;
        packet.dir_x[k] = packet.dir_y[k] = packet.dir_z[k] = 1.0f;
        packet.tnear[k] = 0.0f;
        packet.tfar[k] = 0.0f;
        packet.time[k] = 0.0f;
        packet.mask[k] = 0xFFFFFFFFu;
        packet.id[k] = 0;
        packet.flags[k] = 0;
        continue;
      }
      any = true;
      packet.org_x[k] = r.org_x;
      packet.org_y[k] = r.org_y;
      packet.org_z[k] = r.org_z;
      packet.dir_x[k] = r.dir_x;
      packet.dir_y[k] = r.dir_y;
      packet.dir_z[k] = r.dir_z;
      packet.tnear[k] = r.tnear;
      packet.tfar[k] = r.tfar;
      packet.time[k] = 0.0f;
      packet.mask[k] = 0xFFFFFFFFu;
      packet.id[k] = static_cast<unsigned>(k);
      packet.flags[k] = 0;
    }
    if (any) rtcOccluded8(valid, impl_->scene, &ctx, &packet);
    for (std::size_t k = 0; k < n; ++k)
      blocked[base + k] = (valid[k] != 0 && packet.tfar[k] < 0.0f) ? 1 : 0;
  }
}

double RayScene::distanceToGeometry(const Vec3& p, double maxDistance) const {
  if (impl_->triangles.empty() || !(maxDistance > 0.0)) return std::max(0.0, maxDistance);
  const FlushToZeroScope ftz;
  struct Data {
    const Impl* s;
    Vec3 p;
    double best;
    double slack;
  } data{impl_.get(), p, maxDistance, impl_->floatSlack(p)};
  RTCPointQuery q;
  const Vec3 lp = impl_->local(p);
  q.x = static_cast<float>(lp.x);
  q.y = static_cast<float>(lp.y);
  q.z = static_cast<float>(lp.z);
  q.time = 0.0f;
  // Widened by the float slack, so rounding never culls a triangle nearer than maxDistance.
  q.radius = floatAtLeast(maxDistance + data.slack);
  RTCPointQueryContext ctx;
  rtcInitPointQueryContext(&ctx);
  auto callback = [](RTCPointQueryFunctionArguments* args) -> bool {
    auto* d = static_cast<Data*>(args->userPtr);
    const auto& t = d->s->triangles[args->primID];
    const Vec3 c = closestPointOnTriangle(d->p, d->s->vertices[t[0]], d->s->vertices[t[1]],
                                          d->s->vertices[t[2]]);
    const double dist = distance(d->p, c);
    if (dist >= d->best) return false;
    d->best = dist;
    args->query->radius = floatAtLeast(dist + d->slack);  // shrink the search ball
    return true;
  };
  rtcPointQuery(impl_->scene, &q, &ctx, callback, &data);
  return data.best;
}

double RayScene::segmentDistance(const Vec3& a, const Vec3& b, double maxDistance) const {
  if (impl_->triangles.empty() || !(maxDistance > 0.0)) return std::max(0.0, maxDistance);
  // An upper bound first (the end points), so that the pieces' search balls stay small.
  double best = std::min(distanceToGeometry(a, maxDistance), distanceToGeometry(b, maxDistance));
  const double len = distance(a, b);
  if (!(len > 0.0) || best <= 0.0) return best;
  const FlushToZeroScope ftz;
  struct Data {
    const Impl* s;
    Vec3 p0, p1;
    double half;
    double best;
    double slack;
  } data{impl_.get(), a, b, 0.0, best, std::max(impl_->floatSlack(a), impl_->floatSlack(b))};
  // Pieces about as long as twice the bound: each one's triangles within `best` lie in the
  // ball around its middle of radius half length + best.
  const int pieces = static_cast<int>(std::clamp(std::ceil(len / (2.0 * best)), 1.0, 4096.0));
  for (int k = 0; k < pieces && data.best > 0.0; ++k) {
    data.p0 = lerp(a, b, static_cast<double>(k) / pieces);
    data.p1 = k + 1 == pieces ? b : lerp(a, b, static_cast<double>(k + 1) / pieces);
    data.half = 0.5 * distance(data.p0, data.p1);
    const Vec3 mid = (data.p0 + data.p1) * 0.5;
    RTCPointQuery q;
    const Vec3 lm = impl_->local(mid);
    q.x = static_cast<float>(lm.x);
    q.y = static_cast<float>(lm.y);
    q.z = static_cast<float>(lm.z);
    q.time = 0.0f;
    q.radius = floatAtLeast(data.half + data.best + data.slack);
    RTCPointQueryContext ctx;
    rtcInitPointQueryContext(&ctx);
    auto callback = [](RTCPointQueryFunctionArguments* args) -> bool {
      auto* d = static_cast<Data*>(args->userPtr);
      const auto& t = d->s->triangles[args->primID];
      const double dist = segmentTriangleDistance(d->p0, d->p1, d->s->vertices[t[0]],
                                                  d->s->vertices[t[1]], d->s->vertices[t[2]]);
      if (dist >= d->best) return false;
      d->best = dist;
      args->query->radius = floatAtLeast(d->half + dist + d->slack);
      return true;
    };
    rtcPointQuery(impl_->scene, &q, &ctx, callback, &data);
  }
  return data.best;
}

bool RayScene::inside(const Vec3& p) const {
  if (impl_->twoSided || impl_->triangles.empty() || !isFinite(p)) return false;
  const FlushToZeroScope ftz;
  int backHits = 0;
  for (int i = 0; i < 5; ++i) {
    const Vec3 d = normalized(kInsideDirections[i]);
    RTCRayHit rh;
    const Vec3 lp = impl_->local(p);
    rh.ray.org_x = static_cast<float>(lp.x);
    rh.ray.org_y = static_cast<float>(lp.y);
    rh.ray.org_z = static_cast<float>(lp.z);
    rh.ray.dir_x = static_cast<float>(d.x);
    rh.ray.dir_y = static_cast<float>(d.y);
    rh.ray.dir_z = static_cast<float>(d.z);
    rh.ray.tnear = 0.0f;
    rh.ray.tfar = std::numeric_limits<float>::infinity();
    rh.ray.time = 0.0f;
    rh.ray.mask = 0xFFFFFFFFu;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    rtcIntersect1(impl_->scene, &ctx, &rh);
    // Back face: the triangle's own normal (not Embree's Ng convention) along the ray.
    if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID && dot(impl_->normal(rh.hit.primID), d) > 0.0) {
      ++backHits;
    }
    if (backHits >= 3 || backHits + (4 - i) < 3) break;  // majority decided
  }
  return backHits >= 3;
}

bool RayScene::twoSided() const {
  return impl_->twoSided;
}

double RayScene::inconsistentEdgeFraction() const {
  return impl_->sharedEdges == 0 ? 0.0
                                 : static_cast<double>(impl_->inconsistentEdges) /
                                       static_cast<double>(impl_->sharedEdges);
}

std::size_t RayScene::sharedEdgeCount() const {
  return impl_->sharedEdges;
}

std::size_t RayScene::triangleCount() const {
  return impl_->triangles.size();
}

}  // namespace vtp
