#include "planning_fixtures.h"

#include <filesystem>
#include <map>
#include <mutex>

#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/scene_loader.h"

#ifndef VTP_SCENES_DIR
#define VTP_SCENES_DIR ""
#endif

namespace vtp::testing_support {

SamplerParams coarseParams() {
  SamplerParams p;
  p.rMin = 0.2;
  p.rMax = 2.0;
  p.coverage = 0.7;
  p.seed = 7;
  p.rejectionBudget = 5000;
  return p;
}

const World* world(const std::string& name, bool file, int threads) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<World>> cache;
  const std::string key = name + "/" + std::to_string(threads);
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second.get();
  auto w = std::make_unique<World>();
  w->name = name;
  if (file) {
    const std::filesystem::path path = std::filesystem::path(VTP_SCENES_DIR) / name;
    if (!std::filesystem::exists(path)) {
      cache[key] = nullptr;
      return nullptr;
    }
    w->mesh = loadScene(path.string());
  } else {
    w->mesh = makeProceduralScene(name, 1);
  }
  w->scene = std::make_unique<RayScene>(w->mesh);
  w->map = buildRoadmap(*w->scene, w->mesh, coarseParams(), w->rc, 8, threads);
  w->planner = std::make_unique<Planner>(w->map, *w->scene);
  const World* out = w.get();
  cache[key] = std::move(w);
  return out;
}

const World* worldWith(const std::string& name, const SamplerParams& params, double rc,
                       int visibilityRays) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<World>> cache;
  const std::string key = name + "/" + std::to_string(params.rMin) + "/" +
                          std::to_string(params.rMax) + "/" + std::to_string(params.coverage) +
                          "/" + std::to_string(rc) + "/" + std::to_string(visibilityRays);
  const std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[key];
  if (slot) return slot.get();
  auto w = std::make_unique<World>();
  w->name = name;
  w->rc = rc;
  w->mesh = makeProceduralScene(name, 1);
  w->scene = std::make_unique<RayScene>(w->mesh);
  w->map = buildRoadmap(*w->scene, w->mesh, params, rc, visibilityRays, 2);
  w->planner = std::make_unique<Planner>(w->map, *w->scene);
  slot = std::move(w);
  return slot.get();
}

Vec3 freePoint(const World& w, Rng& rng, double margin) {
  const Aabb& d = w.map.domain;
  for (int tries = 0; tries < 100000; ++tries) {
    const Vec3 p{rng.uniform(d.lo.x, d.hi.x), rng.uniform(d.lo.y, d.hi.y),
                 rng.uniform(d.lo.z, d.hi.z)};
    bool inSphere = false;
    for (const Ball& b : w.map.spheres)
      if (contains(b, p)) {
        inSphere = true;
        break;
      }
    if (!inSphere || w.scene->inside(p)) continue;
    if (w.scene->distanceToGeometry(p, margin) < margin) continue;
    return p;
  }
  return w.map.spheres.empty() ? d.center() : w.map.spheres.front().center;
}

std::vector<Ball> randomObstacles(const World& w, Rng& rng, int count, double rMin, double rMax,
                                  const std::vector<Vec3>& keepClear) {
  std::vector<Ball> out;
  for (int tries = 0; static_cast<int>(out.size()) < count && tries < 100 * count; ++tries) {
    const Ball b{freePoint(w, rng, 0.0), rng.uniform(rMin, rMax)};
    bool ok = true;
    for (const Vec3& p : keepClear)
      if (distance(p, b.center) <= b.radius + w.rc + 1e-3) ok = false;
    if (ok) out.push_back(b);
  }
  return out;
}

long componentOf(const World& w, const Vec3& p) {
  for (std::uint32_t k = 0; k < w.map.portals.size(); ++k) {
    const Portal& po = w.map.portals[k];
    if (contains(w.map.spheres[po.sphereA], p) || contains(w.map.spheres[po.sphereB], p))
      return static_cast<long>(w.map.component[k]);
  }
  return -1;
}

double staticClearance(const RayScene& scene, const std::vector<Vec3>& path, double step) {
  double best = 1e9;
  for (std::size_t i = 0; i + 1 < path.size() || (i == 0 && path.size() == 1); ++i) {
    const Vec3 a = path[i], b = path.size() == 1 ? path[i] : path[i + 1];
    const int n = std::max(1, static_cast<int>(std::ceil(distance(a, b) / step)));
    for (int k = 0; k <= n; ++k)
      best = std::min(best, scene.distanceToGeometry(lerp(a, b, static_cast<double>(k) / n), 1e3));
    if (path.size() == 1) break;
  }
  return best;
}

}  // namespace vtp::testing_support
