#include "vtp/scene/procedural.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <unordered_map>

#include "vtp/scene/scene_loader.h"
#include "vtp/support/splitmix.h"

namespace vtp {

namespace {

// --- a portable seeded generator (SplitMix64; no std distributions, whose output differs
// between standard libraries) --------------------------------------------------------------
class Rng : public SplitMix64 {
 public:
  explicit Rng(std::uint64_t seed) : SplitMix64(seed ^ 0x5DEECE66Dull) {}
  bool chance(double p) { return uniform() < p; }
};

double snapMm(double v) {
  return std::round(v * 1000.0) / 1000.0;
}
// Rounds to 0.1 m, so seeded dimensions read well in the docs and the GUI.
double snapDm(double v) {
  return std::round(v * 10.0) / 10.0;
}

void box(std::vector<SolidBox>& out, Vec3 lo, Vec3 hi) {
  out.push_back({{std::min(lo.x, hi.x), std::min(lo.y, hi.y), std::min(lo.z, hi.z)},
                 {std::max(lo.x, hi.x), std::max(lo.y, hi.y), std::max(lo.z, hi.z)}});
}

// --- maze: walls on a grid of cells, a floor, no ceiling -----------------------------------
std::vector<SolidBox> mazeBoxes(std::uint64_t seed) {
  constexpr int n = 10;           // cells per side
  constexpr double pitch = 3.0;   // cell + wall
  constexpr double t = 0.3;       // wall thickness
  constexpr double h = 2.5;       // wall height
  constexpr double floorT = 0.2;  // floor slab below y = 0
  Rng rng(seed);

  // Perfect maze by a randomised depth-first search, then a few extra openings (loops).
  std::vector<char> east(n * n, 1), south(n * n, 1), seen(n * n, 0);
  std::vector<int> stack{0};
  seen[0] = 1;
  while (!stack.empty()) {
    const int c = stack.back();
    const int cx = c % n, cz = c / n;
    int options[4];
    int count = 0;
    if (cx > 0 && !seen[c - 1]) options[count++] = c - 1;
    if (cx < n - 1 && !seen[c + 1]) options[count++] = c + 1;
    if (cz > 0 && !seen[c - n]) options[count++] = c - n;
    if (cz < n - 1 && !seen[c + n]) options[count++] = c + n;
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const int d = options[rng.below(count)];
    if (d == c + 1) east[c] = 0;
    if (d == c - 1) east[d] = 0;
    if (d == c + n) south[c] = 0;
    if (d == c - n) south[d] = 0;
    seen[d] = 1;
    stack.push_back(d);
  }
  for (int c = 0; c < n * n; ++c) {
    if (c % n < n - 1 && east[c] && rng.chance(0.12)) east[c] = 0;
    if (c / n < n - 1 && south[c] && rng.chance(0.12)) south[c] = 0;
  }

  std::vector<SolidBox> out;
  const double w = n * pitch + t;
  box(out, {0, -floorT, 0}, {w, 0, w});
  for (int i = 0; i <= n; ++i) {
    for (int k = 0; k <= n; ++k) {
      const double x = i * pitch, z = k * pitch;
      box(out, {x, 0, z}, {x + t, h, z + t});  // post
      // Wall along x from post (i, k) to post (i + 1, k): between cells (i, k - 1) and (i, k).
      if (i < n && (k == 0 || k == n || south[(k - 1) * n + i])) {
        box(out, {x + t, 0, z}, {x + pitch, h, z + t});
      }
      // Wall along z from post (i, k) to post (i, k + 1): between cells (i - 1, k) and (i, k).
      if (k < n && (i == 0 || i == n || east[k * n + i - 1])) {
        box(out, {x, 0, z + t}, {x + t, h, z + pitch});
      }
    }
  }
  return out;
}

// --- city: blocks of buildings, streets, a bridge over a street ----------------------------
std::vector<SolidBox> cityBoxes(std::uint64_t seed) {
  constexpr int nb = 3;            // blocks per side
  constexpr double blockW = 12.0;  // a block holds 2 x 2 lots of 6 m
  constexpr double streetW = 6.0;
  constexpr double groundT = 0.3;
  constexpr double deckY = 6.0, deckT = 0.4, deckW = 3.0, railH = 1.0, railT = 0.1;
  Rng rng(seed);
  const double w = nb * blockW + (nb + 1) * streetW;

  // The bridge crosses the street between block columns bc and bc + 1 in lot row lr.
  const int bc = rng.below(nb - 1);
  const int lr = rng.below(2 * nb);
  const double lotW = blockW / 2;
  auto blockStart = [&](int b) { return streetW + b * (blockW + streetW); };
  auto lotStart = [&](int lot) { return blockStart(lot / 2) + (lot % 2) * lotW; };

  std::vector<SolidBox> out;
  box(out, {0, -groundT, 0}, {w, 0, w});
  for (int lx = 0; lx < 2 * nb; ++lx) {
    for (int lz = 0; lz < 2 * nb; ++lz) {
      const bool west = lx == 2 * bc + 1 && lz == lr;  // bridge end on the west side
      const bool eastEnd = lx == 2 * bc + 2 && lz == lr;
      const bool bridged = west || eastEnd;
      const bool empty = rng.chance(0.15);
      const double storeys = static_cast<double>(2 + rng.below(6));  // 2 to 7 storeys of 3 m
      const double in[4] = {snapDm(rng.uniform(0.4, 1.2)), snapDm(rng.uniform(0.4, 1.2)),
                            snapDm(rng.uniform(0.4, 1.2)), snapDm(rng.uniform(0.4, 1.2))};
      if (empty && !bridged) continue;  // a plaza
      const double height = bridged ? std::max(storeys * 3.0, 12.0) : storeys * 3.0;
      const double x0 = lotStart(lx), z0 = lotStart(lz);
      // Bridge ends reach the street edge, so the deck meets the facade.
      box(out, {x0 + (eastEnd ? 0.0 : in[0]), 0, z0 + in[1]},
          {x0 + lotW - (west ? 0.0 : in[2]), height, z0 + lotW - in[3]});
    }
  }
  // Deck and railings, spanning the street (and ending inside the two buildings).
  const double x0 = blockStart(bc) + blockW - 0.5, x1 = blockStart(bc + 1) + 0.5;
  const double zc = lotStart(lr) + lotW / 2;
  box(out, {x0, deckY, zc - deckW / 2}, {x1, deckY + deckT, zc + deckW / 2});
  for (const double zr : {zc - deckW / 2, zc + deckW / 2 - railT}) {
    box(out, {x0, deckY + deckT, zr}, {x1, deckY + deckT + railH, zr + railT});
  }
  return out;
}

// --- rooms: rooms on both sides of a corridor, joined by doors ------------------------------
std::vector<SolidBox> roomsBoxes(std::uint64_t seed) {
  constexpr int perSide = 4;
  constexpr double t = 0.2, h = 2.8, floorT = 0.2;
  constexpr double depth = 5.0, corridorW = 2.4, doorW = 1.0, doorH = 2.1;
  constexpr double roomL = 5.0;  // mean room width along the corridor
  Rng rng(seed);
  const double length = perSide * roomL;  // inner length of the corridor
  const double wx = length + 2 * t;       // west wall at x in [0, t]
  const double wz = 4 * t + 2 * depth + corridorW;
  std::vector<SolidBox> out;
  box(out, {0, -floorT, 0}, {wx, 0, wz});

  // A wall along x at z in [z, z + t], from x0 to x1, with door gaps (x centres) up to doorH.
  auto wallX = [&](double z, double x0, double x1, const std::vector<double>& doors) {
    double x = x0;
    for (const double d : doors) {
      box(out, {x, 0, z}, {d - doorW / 2, h, z + t});
      box(out, {d - doorW / 2, doorH, z}, {d + doorW / 2, h, z + t});  // lintel
      x = d + doorW / 2;
    }
    box(out, {x, 0, z}, {x1, h, z + t});
  };
  // A wall along z at x in [x, x + t], from z0 to z1, with at most one door (centre dz).
  auto wallZ = [&](double x, double z0, double z1, double dz, bool door) {
    if (!door) {
      box(out, {x, 0, z0}, {x + t, h, z1});
      return;
    }
    box(out, {x, 0, z0}, {x + t, h, dz - doorW / 2});
    box(out, {x, doorH, dz - doorW / 2}, {x + t, h, dz + doorW / 2});
    box(out, {x, 0, dz + doorW / 2}, {x + t, h, z1});
  };

  // Outer walls: south, north, west; the corridor's east end stays open.
  const double zCorr0 = 2 * t + depth, zCorr1 = zCorr0 + corridorW;
  wallX(0, 0, wx, {});
  wallX(wz - t, 0, wx, {});
  wallZ(0, 0, wz, 0, false);
  wallZ(wx - t, 0, zCorr0 - t, 0, false);
  wallZ(wx - t, zCorr1 + t, wz, 0, false);

  // Each side: cut positions of the partition walls, a door to the corridor per room and,
  // with probability 1/2, a door to the next room.
  for (int side = 0; side < 2; ++side) {
    const double zWall = side == 0 ? zCorr0 - t : zCorr1;              // wall facing the corridor
    const double zr0 = side == 0 ? t : zCorr1 + t, zr1 = zr0 + depth;  // the rooms' z range
    std::vector<double> cuts{t};
    for (int i = 1; i < perSide; ++i)
      cuts.push_back(snapDm(t + i * roomL + rng.uniform(-1.0, 1.0)));
    cuts.push_back(wx - t);
    std::vector<double> doors;
    for (int i = 0; i < perSide; ++i) {
      const double a = cuts[i] + (i == 0 ? 0.0 : t), b = cuts[i + 1];
      doors.push_back(snapDm(rng.uniform(a + 0.3 + doorW / 2, b - 0.3 - doorW / 2)));
    }
    wallX(zWall, t, wx, doors);  // to the east edge: closes the corner
    for (int i = 1; i < perSide; ++i) {
      const bool door = rng.chance(0.5);
      const double dz = snapDm(rng.uniform(zr0 + 0.3 + doorW / 2, zr1 - 0.3 - doorW / 2));
      wallZ(cuts[i], zr0, zr1, dz, door);
    }
  }
  return out;
}

// --- pillars: a hall of columns with floor and ceiling -------------------------------------
std::vector<SolidBox> pillarsBoxes(std::uint64_t seed) {
  constexpr double lx = 32.0, lz = 20.0, h = 5.0, slabT = 0.3, wallT = 0.3;
  constexpr double doorW = 3.0, doorH = 3.0, spacing = 4.0;
  Rng rng(seed);
  std::vector<SolidBox> out;
  box(out, {0, -slabT, 0}, {lx, 0, lz});
  box(out, {0, h, 0}, {lx, h + slabT, lz});
  // End walls (x = 0 and x = lx) with a doorway in the middle; the long sides are open.
  for (const double x : {0.0, lx - wallT}) {
    box(out, {x, 0, 0}, {x + wallT, h, (lz - doorW) / 2});
    box(out, {x, 0, (lz + doorW) / 2}, {x + wallT, h, lz});
    box(out, {x, doorH, (lz - doorW) / 2}, {x + wallT, h, (lz + doorW) / 2});
  }
  // Columns on a 4 m grid, jittered, of seeded widths; about one in eight is missing.
  for (int i = 1; i * spacing < lx - 1.0; ++i) {
    for (int k = 1; k * spacing < lz - 1.0; ++k) {
      const double jx = snapDm(rng.uniform(-0.5, 0.5)), jz = snapDm(rng.uniform(-0.5, 0.5));
      const double s = snapDm(rng.uniform(0.5, 1.0)) / 2;
      if (rng.chance(0.125)) continue;
      const double cx = i * spacing + jx, cz = k * spacing + jz;
      box(out, {cx - s, 0, cz - s}, {cx + s, h, cz + s});
    }
  }
  return out;
}

using Generator = std::vector<SolidBox> (*)(std::uint64_t);

struct Entry {
  const char* name;
  Generator make;
};
constexpr Entry kGenerators[] = {
    {"city", cityBoxes}, {"maze", mazeBoxes}, {"pillars", pillarsBoxes}, {"rooms", roomsBoxes}};

}  // namespace

std::vector<std::string> proceduralSceneNames() {
  std::vector<std::string> names;
  for (const Entry& e : kGenerators)
    names.emplace_back(e.name);
  return names;
}

std::vector<SolidBox> proceduralSceneBoxes(const std::string& name, std::uint64_t seed) {
  for (const Entry& e : kGenerators) {
    if (name == e.name) return e.make(seed);
  }
  std::string known;
  for (const Entry& e : kGenerators)
    known += std::string(known.empty() ? "" : ", ") + e.name;
  throw SceneError("unknown procedural scene \"" + name + "\" (known: " + known + ")");
}

TriangleMesh makeProceduralScene(const std::string& name, std::uint64_t seed) {
  return meshBoxUnion(proceduralSceneBoxes(name, seed));
}

// --- meshing the union of boxes ------------------------------------------------------------
// The box bounds define a rectilinear grid; a cell is solid when a box covers it. Every
// face between a solid and an empty cell (or the outside) is part of the boundary, facing
// the empty side. Per plane, such faces are merged greedily into rectangles.
TriangleMesh meshBoxUnion(const std::vector<SolidBox>& boxes) {
  std::vector<double> coords[3];
  for (const SolidBox& b : boxes) {
    for (int a = 0; a < 3; ++a) {
      coords[a].push_back(snapMm(b.lo[a]));
      coords[a].push_back(snapMm(b.hi[a]));
    }
  }
  for (auto& c : coords) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
  }
  TriangleMesh mesh;
  if (boxes.empty()) return mesh;
  const int n[3] = {static_cast<int>(coords[0].size()) - 1, static_cast<int>(coords[1].size()) - 1,
                    static_cast<int>(coords[2].size()) - 1};
  auto cellIndex = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(i) * n[1] + j) * n[2] + k;
  };
  std::vector<std::uint8_t> solid(static_cast<std::size_t>(n[0]) * n[1] * n[2], 0);
  auto index = [&](int a, double v) {
    return static_cast<int>(std::lower_bound(coords[a].begin(), coords[a].end(), snapMm(v)) -
                            coords[a].begin());
  };
  for (const SolidBox& b : boxes) {
    const int i0 = index(0, b.lo.x), i1 = index(0, b.hi.x);
    const int j0 = index(1, b.lo.y), j1 = index(1, b.hi.y);
    const int k0 = index(2, b.lo.z), k1 = index(2, b.hi.z);
    for (int i = i0; i < i1; ++i)
      for (int j = j0; j < j1; ++j)
        for (int k = k0; k < k1; ++k)
          solid[cellIndex(i, j, k)] = 1;
  }
  auto isSolid = [&](int c[3]) {
    for (int a = 0; a < 3; ++a) {
      if (c[a] < 0 || c[a] >= n[a]) return false;
    }
    return solid[cellIndex(c[0], c[1], c[2])] != 0;
  };

  // Grid points become vertices on first use.
  std::unordered_map<std::uint64_t, std::uint32_t> vertexOf;
  auto vertex = [&](int g[3]) {
    const std::uint64_t key =
        (static_cast<std::uint64_t>(g[0]) * (n[1] + 1) + g[1]) * (n[2] + 1) + g[2];
    const auto [it, fresh] =
        vertexOf.try_emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (fresh) mesh.vertices.push_back({coords[0][g[0]], coords[1][g[1]], coords[2][g[2]]});
    return it->second;
  };

  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;  // e_u x e_v = e_a
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(n[u]) * n[v]);
    for (const int s : {+1, -1}) {
      for (int p = 0; p < n[a]; ++p) {
        // Faces of layer p facing s: solid cell, empty neighbour.
        for (int iv = 0; iv < n[v]; ++iv) {
          for (int iu = 0; iu < n[u]; ++iu) {
            int c[3];
            c[a] = p;
            c[u] = iu;
            c[v] = iv;
            bool face = isSolid(c);
            if (face) {
              c[a] = p + s;
              face = !isSolid(c);
            }
            mask[static_cast<std::size_t>(iv) * n[u] + iu] = face ? 1 : 0;
          }
        }
        // Greedy rectangles: widest run along u, then as many rows along v as match.
        const int plane = s > 0 ? p + 1 : p;
        for (int iv = 0; iv < n[v]; ++iv) {
          for (int iu = 0; iu < n[u];) {
            if (!mask[static_cast<std::size_t>(iv) * n[u] + iu]) {
              ++iu;
              continue;
            }
            int wu = 1;
            while (iu + wu < n[u] && mask[static_cast<std::size_t>(iv) * n[u] + iu + wu])
              ++wu;
            int hv = 1;
            for (; iv + hv < n[v]; ++hv) {
              bool row = true;
              for (int q = 0; q < wu && row; ++q)
                row = mask[static_cast<std::size_t>(iv + hv) * n[u] + iu + q] != 0;
              if (!row) break;
            }
            for (int r = 0; r < hv; ++r)
              for (int q = 0; q < wu; ++q)
                mask[static_cast<std::size_t>(iv + r) * n[u] + iu + q] = 0;
            // Corners counter-clockwise in (u, v): normal +e_a; reversed for -e_a.
            std::uint32_t corner[4];
            const int cu[4] = {iu, iu + wu, iu + wu, iu};
            const int cv[4] = {iv, iv, iv + hv, iv + hv};
            for (int q = 0; q < 4; ++q) {
              int g[3];
              g[a] = plane;
              g[u] = cu[q];
              g[v] = cv[q];
              corner[q] = vertex(g);
            }
            if (s > 0) {
              mesh.triangles.push_back({corner[0], corner[1], corner[2]});
              mesh.triangles.push_back({corner[0], corner[2], corner[3]});
            } else {
              mesh.triangles.push_back({corner[0], corner[2], corner[1]});
              mesh.triangles.push_back({corner[0], corner[3], corner[2]});
            }
            iu += wu;
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace vtp
