// The visibility table's blocks (docs/visibility.md) in the visibility stage: the table keeps
// the spheres in clusters of 16 (VisibilityTable::order) and the pairs of two clusters in one
// block, stored as one value when every pair of it has the same (uniform: settled by the
// block rule, or all alike) and a value per pair otherwise. For the source sphere's cluster,
// one box per cluster around its spheres' centres, coloured by its block with the source's
// cluster; the source's own cluster in white.

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>

#include "roadmap_view_impl.h"

namespace vtp {

using namespace roadmap_detail;

void RoadmapView::Impl::fillBlocks(bool on) {
  blocks = {};
  blockData->Initialize();
  blockData->Modified();
  if (!on || !map || map->spheres.empty() || map->visibility.size() != map->spheres.size()) return;
  const VisibilityTable& table = map->visibility;
  constexpr std::uint32_t kS = VisibilityTable::kCluster;
  const auto n = static_cast<std::uint32_t>(map->spheres.size());
  const auto source = static_cast<std::uint32_t>(std::clamp(step, 0, static_cast<int>(n) - 1));
  const std::uint32_t a = table.position(source) / kS;
  blocks.cluster = a;
  blocks.counts = table.blockCounts(a);

  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkUnsignedCharArray> rgbArray;
  rgbArray->SetName("rgb");
  rgbArray->SetNumberOfComponents(3);
  const double pad = glyphScale();
  for (std::uint32_t b = 0; b < table.clusterCount(); ++b) {
    Aabb box;
    for (std::uint32_t k = b * kS; k < std::min(n, (b + 1) * kS); ++k)
      box.extend(map->spheres[table.order()[k]].center);
    box.lo = box.lo - Vec3{pad, pad, pad};
    box.hi = box.hi + Vec3{pad, pad, pad};
    Color c = palette::kFocus;
    if (b != a) {
      switch (table.blockKind(a, b)) {
        case VisibilityTable::BlockKind::Stored:
          c = palette::kPortal;
          break;
        case VisibilityTable::BlockKind::Hidden:
          c = palette::kHit;
          break;
        case VisibilityTable::BlockKind::Visible:
          c = palette::kMiss;
          break;
        case VisibilityTable::BlockKind::OtherUniform:
          c = palette::kHighlight;
          break;
      }
    }
    const vtkIdType base = pts->GetNumberOfPoints();
    for (int corner = 0; corner < 8; ++corner)
      pts->InsertNextPoint(corner & 1 ? box.hi.x : box.lo.x, corner & 2 ? box.hi.y : box.lo.y,
                           corner & 4 ? box.hi.z : box.lo.z);
    const unsigned char rgbv[3] = {static_cast<unsigned char>(std::lround(c.r * 255)),
                                   static_cast<unsigned char>(std::lround(c.g * 255)),
                                   static_cast<unsigned char>(std::lround(c.b * 255))};
    // The 12 edges: corners differing in one bit.
    for (int corner = 0; corner < 8; ++corner)
      for (const int bit : {1, 2, 4})
        if (!(corner & bit)) {
          const vtkIdType ids[2] = {base + corner, base + (corner | bit)};
          lines->InsertNextCell(2, ids);
          rgbArray->InsertNextTypedTuple(rgbv);
        }
  }
  blockData->SetPoints(pts);
  blockData->SetLines(lines);
  blockData->GetCellData()->AddArray(rgbArray);
  blockData->Modified();
}

}  // namespace vtp
