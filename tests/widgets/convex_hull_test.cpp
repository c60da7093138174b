#include "vtp/widgets/convex_hull.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <utility>

#include "vtp/geometry/ccc.h"
#include "vtp/geometry/random_cases.h"

namespace vtp {
namespace {

// Every edge of a closed, consistently oriented mesh appears once in each direction.
bool closedAndOriented(const HullMesh& m) {
  std::map<std::pair<int, int>, int> edges;
  for (const auto& t : m.triangles)
    for (int e = 0; e < 3; ++e)
      ++edges[{t[e], t[(e + 1) % 3]}];
  for (const auto& [e, n] : edges)
    if (n != 1 || !edges.contains({e.second, e.first})) return false;
  return !m.triangles.empty();
}

TEST(ConvexHull, CubeWithInteriorPoints) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.push_back({double(i & 1), double((i >> 1) & 1), double(i >> 2)});
  pts.push_back({0.5, 0.5, 0.5});
  pts.push_back({0.2, 0.7, 0.4});
  const HullMesh m = convexHull(pts);
  EXPECT_FALSE(m.flat);
  EXPECT_TRUE(closedAndOriented(m));
  EXPECT_NEAR(meshVolume(m), 1.0, 1e-12);
  EXPECT_EQ(m.vertices.size(), 8u);
}

TEST(ConvexHull, FlatInputGivesPolygon) {
  std::vector<Vec3> pts;
  for (int k = 0; k < 12; ++k) {
    const double t = 2 * std::numbers::pi * k / 12;
    pts.push_back({std::cos(t), std::sin(t), 0.5});
  }
  pts.push_back({0.1, 0.1, 0.5});
  const HullMesh m = convexHull(pts);
  EXPECT_TRUE(m.flat);
  EXPECT_EQ(m.vertices.size(), 12u);
  EXPECT_EQ(m.triangles.size(), 10u);
}

TEST(ConvexHull, CollinearAndTinyInputsGiveNothing) {
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {0.5, 0.5, 0.5}};
  EXPECT_TRUE(convexHull(line).triangles.empty());
  const std::vector<Vec3> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_TRUE(convexHull(two).triangles.empty());
}

// A cylinder between two parallel unit disks one apart: volume pi, up to sampling.
TEST(ConvexHull, HullOfTwoDisksIsTheCylinder) {
  const Disk a{{0, 0, 0}, {0, 0, 1}, 1.0};
  const Disk b{{0, 0, 1}, {0, 0, 1}, 1.0};
  const HullMesh m = hullOfPieces(ClippedDisk::whole(a), ClippedDisk::whole(b), 256);
  EXPECT_TRUE(closedAndOriented(m));
  const double polygonArea = 0.5 * 256 * std::sin(2 * std::numbers::pi / 256);
  EXPECT_NEAR(meshVolume(m), polygonArea, 1e-9);
}

TEST(ConvexHull, ConeOfPointAndDisk) {
  const Disk d{{0, 0, 0}, {0, 0, 1}, 1.0};
  const HullMesh m = hullOfPieces(ClippedDisk::point({0.3, 0.2, 2.0}), ClippedDisk::whole(d), 512);
  EXPECT_TRUE(closedAndOriented(m));
  EXPECT_NEAR(meshVolume(m), std::numbers::pi * 2.0 / 3.0, 1e-3);
}

TEST(ConvexHull, ClippedPieceSamplesStayInTheHalfPlane) {
  const ClippedDisk p{Disk{{0, 0, 0}, {0, 0, 1}, 1.0}, true, {1, 0, 0}, 0.25};
  const auto s = boundarySamples(p, 64);
  ASSERT_FALSE(s.empty());
  for (const Vec3& q : s)
    EXPECT_LE(q.x, 0.25 + 1e-12);
  // The chord's end points are on the rim and on the clip line.
  const Vec3 end = s[s.size() - 1];
  EXPECT_NEAR(end.x, 0.25, 1e-12);
  EXPECT_NEAR(length(end), 1.0, 1e-12);
  const ClippedDisk empty{Disk{{0, 0, 0}, {0, 0, 1}, 1.0}, true, {1, 0, 0}, -2.0};
  EXPECT_TRUE(boundarySamples(empty).empty());
}

// The four region meshes of random overlapping CCCs are closed (or flat) and their
// volumes add up to the whole hull's.
TEST(ConvexHull, RegionMeshesPartitionTheVolume) {
  int checked = 0;
  for (std::uint64_t seed = 1; seed < 2000 && checked < 150; ++seed) {
    const PredicateCase c = randomCase(seed, CaseKind::CircleCircle);
    const Ccc ccc{c.diskA, c.diskB};
    if (!hasRegions(ccc)) continue;
    const double whole =
        meshVolume(hullOfPieces(ClippedDisk::whole(c.diskA), ClippedDisk::whole(c.diskB), 400));
    double sum = 0.0;
    for (int k = 1; k <= 4; ++k) {
      const auto p = regionPieces(ccc, k);
      const HullMesh m = hullOfPieces(p[0], p[1], 400);
      if (!m.flat && !m.triangles.empty()) {
        EXPECT_TRUE(closedAndOriented(m)) << "seed " << seed;
      }
      sum += meshVolume(m);
    }
    EXPECT_NEAR(sum, whole, 2e-3 * std::max(whole, 1e-3)) << "seed " << seed;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace vtp
