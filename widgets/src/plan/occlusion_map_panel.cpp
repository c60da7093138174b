// The smoothing stage's occlusion map: the selected map's texels on its disk with every
// frustum's conic cut (frustumCut), and the same map face-on in a 2D panel at the bottom left
// with the node's candidate and chosen points and the panel's own legend.
#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>

#include "colored_quads.h"
#include "vtp/geometry/frustum_cut.h"

#include "../view_text.h"
#include "plan_view_impl.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

double PlanView::Impl::occlusionPanelScale() const {
  // Sizes at text scale 1, times this: the view's text scale, and at most what leaves the
  // scene a view (in compare mode's two small views the panel had covered most of each). A
  // view not laid out yet (a screenshot's, before its size is set) takes the sizes as
  // designed; layout() draws the step again once it has its size.
  vtkRenderer* ren = base.renderer();
  const int* viewSize = ren->GetSize();
  if (viewSize[0] < 64 || viewSize[1] < 64) return 1.0;
  return std::min({view_text::textScale(ren), 0.55 * viewSize[1] / (44.0 + 170.0 + 7.0 + 23.0),
                   0.75 * viewSize[0] / (16.0 + 170.0 + 7.0 + 6.0 + 166.0)});
}

void PlanView::Impl::drawOcclusionMap(const SmoothingRecord::Step* current, int n) {
  using Kind = SmoothingRecord::Step::Kind;
  const SmoothingRecord& rec = plan->smoothing;
  // The selected occlusion map, on its disk: the current step's node's, else the most
  // informative one (cut by a frustum, partly visible).
  int m = selectedMap;
  // Why this map: the caption says whose it is (a review found a skip step showing the map
  // of a node moved steps before, as if it were the step's own).
  std::string why = " (selected)";
  const bool selected = m >= 0 && m < static_cast<int>(rec.maps.size());
  if (!selected && current != nullptr && current->kind == Kind::Skip) {
    // A skip judges the straight way between the node's neighbours and uses no map: a map
    // shown here (with its candidate and chosen points) read as this step's.
    captionLine = "a skip uses no occlusion map: the node leaves the path";
    return;
  }
  if (!selected) {
    why = " (most telling of " + std::to_string(rec.maps.size()) + ")";
    m = rec.maps.empty() ? -1 : 0;
    int bestScore = -1;
    for (std::size_t k = 0; k < rec.maps.size(); ++k) {
      const OcclusionMap& om = rec.maps[k].map;
      const int score =
          2 * om.frustumCount() + std::min(om.visibleCount(), om.usedCount() - om.visibleCount());
      if (score > bestScore) {
        bestScore = score;
        m = static_cast<int>(k);
      }
    }
    if (current != nullptr && current->kind != Kind::Skip)
      for (std::size_t k = 0; k < rec.maps.size(); ++k)
        if (rec.maps[k].owner == current->owner) {
          m = static_cast<int>(k);
          why = " (this step's node)";
        }
  }
  if (m < 0) return;
  const OcclusionMap& om = rec.maps[static_cast<std::size_t>(m)].map;
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> quads;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(3);
  colors->SetName("rgb");
  const double h = om.texelSize() * 0.5;
  const Vec3 lift = om.disk().normal * (h * 0.05);
  std::array<std::size_t, 4> ofState{};  // texels drawn per state (the legend names these)
  for (int j = 0; j < om.texels(); ++j)
    for (int i = 0; i < om.texels(); ++i) {
      const TexelState st = om.state(i, j);
      if (st == TexelState::Outside) continue;
      ++ofState[static_cast<std::size_t>(st)];
      const MapPoint c{(i + 0.5) * 2.0 * h - om.disk().radius,
                       (j + 0.5) * 2.0 * h - om.disk().radius};
      vtkIdType ids[4];
      const double du[4] = {-h, h, h, -h}, dv[4] = {-h, -h, h, h};
      for (int q = 0; q < 4; ++q) {
        const Vec3 p = om.fromMap(MapPoint{c.u + du[q], c.v + dv[q]}) + lift;
        ids[q] = pts->InsertNextPoint(p.x, p.y, p.z);
      }
      quads->InsertNextCell(4, ids);
      const Color col = st == TexelState::Visible  ? kTexelVisible
                        : st == TexelState::Static ? kTexelStatic
                                                   : kTexelFrustum;
      colors->InsertNextTuple3(col.r * 255, col.g * 255, col.b * 255);
    }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetPolys(quads);
  poly->GetCellData()->SetScalars(colors);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  mapper->SetColorModeToDirectScalars();
  mapper->SetScalarModeToUseCellData();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->PickableOff();
  layers.addProps("occlusion map", {vtkSmartPointer<vtkProp>(actor.Get())});
  // Every frustum's conic cut of the disk's plane, on the disk.
  const Disk& disk = om.disk();
  std::vector<std::vector<Vec3>> cuts;
  for (const ShadowFrustum& f : plan->result.frusta)
    for (auto& c : frustumCut(f, disk))
      cuts.push_back(std::move(c));
  std::vector<Vec3> cutEnds;
  for (const auto& c : cuts) {
    const std::vector<Vec3> e = polylineEnds(c);
    cutEnds.insert(cutEnds.end(), e.begin(), e.end());
  }
  if (!cutEnds.empty()) {
    layers.addSegments("frustum cut", cutEnds, 0.8).color(kConic);
    entries.push_back({"frustum cut of the disk (conic)", kConic});
  }
  const int owner = rec.maps[static_cast<std::size_t>(m)].owner;
  const bool currentHere = current != nullptr && current->owner == owner;
  if (currentHere && (current->kind == Kind::Move || current->kind == Kind::Reject)) {
    const Vec3 cand[1] = {current->candidate};
    layers.addPoints("candidate", cand, 1.4).color(kEnds);
    entries.push_back({"candidate (minimiser on the disk)", kEnds});
  }
  // The same map face-on as a 2D panel at the bottom left (pixels): texels, the conic cuts,
  // the candidate and chosen points of its node's steps so far (this step's larger), and the
  // panel's legend at its right.
  {
    // Sizes at text scale 1, times u (occlusionPanelScale). kPad: the backdrop's margin round the
    // disk, so that a marker on the rim (9 px and its outline) stays on it (with 3 px, candidates
    // on the rim stuck out over the scene).
    const double u = occlusionPanelScale();
    occlusionPanelDrawnAt = u;
    const double kInset = 170.0 * u, kPad = 7.0 * u, kX0 = 16.0 * u, kY0 = 44.0 * u;
    auto font = [&](double points) {
      return std::max(7, static_cast<int>(std::lround(points * u)));
    };
    const double cell = kInset / om.texels();
    ColoredQuads texels;
    auto toPanel = [&](const Vec3& p, double& x, double& y) {
      const MapPoint mp = om.toMap(p);
      x = kX0 + (mp.u + disk.radius) / (2.0 * disk.radius) * kInset;
      y = kY0 + (mp.v + disk.radius) / (2.0 * disk.radius) * kInset;
    };
    texels.add(kX0 - kPad, kY0 - kPad, kInset + 2 * kPad, kInset + 2 * kPad, rgb(0x15171B));
    for (int j = 0; j < om.texels(); ++j)
      for (int i = 0; i < om.texels(); ++i) {
        const TexelState st = om.state(i, j);
        if (st == TexelState::Outside) continue;
        texels.add(kX0 + i * cell, kY0 + j * cell, cell, cell,
                   st == TexelState::Visible  ? kTexelVisible
                   : st == TexelState::Static ? kTexelStatic
                                              : kTexelFrustum);
      }
    // The conic cuts: a dark outline under a coloured line.
    vtkNew<vtkPoints> lp;
    vtkNew<vtkCellArray> ll;
    for (const auto& c : cuts) {
      ll->InsertNextCell(static_cast<vtkIdType>(c.size()));
      for (const Vec3& p : c) {
        double x, y;
        toPanel(p, x, y);
        ll->InsertCellPoint(lp->InsertNextPoint(x, y, 0.0));
      }
    }
    // Markers: a dark square under a coloured one.
    ColoredQuads markers;
    auto marker = [&](const Vec3& p, double size, const Color& col) {
      double x, y;
      toPanel(p, x, y);
      // A point that projects off the disk (a subDivide midpoint) sits at the panel's edge.
      x = std::clamp(x, kX0, kX0 + kInset);
      y = std::clamp(y, kY0, kY0 + kInset);
      for (int layer = 0; layer < 2; ++layer) {
        const double w = layer == 0 ? size + 2.0 : size;
        markers.add(x - 0.5 * w, y - 0.5 * w, w, w, layer == 0 ? rgb(0x101010) : col);
      }
    };
    bool candidates = false, chosen = false, midpoints = false;  // what the legend names
    for (int k = 0; k < n; ++k) {
      const auto& st = rec.steps[static_cast<std::size_t>(k)];
      if (st.owner != owner) continue;
      const double size = (k + 1 == n ? 9.0 : 5.0) * std::max(u, 0.7);
      if (st.kind == Kind::Move || st.kind == Kind::Reject) {
        marker(st.candidate, size, kEnds);
        candidates = true;
        if (st.kind == Kind::Move) {
          marker(st.after, size, palette::kHighlight);
          chosen = true;
        }
      } else if (st.kind == Kind::SubDivide && st.depth == 1) {
        marker(st.before, size, kSubDivide);  // the midpoint, projected
        marker(st.after, size, palette::kHighlight);
        midpoints = chosen = true;
      }
    }
    auto actor2D = [](vtkPolyData* input, bool cellColors, double width, const Color& col) {
      vtkNew<vtkPolyDataMapper2D> mapper2;
      mapper2->SetInputData(input);
      if (cellColors) {
        mapper2->SetColorModeToDirectScalars();
        mapper2->SetScalarModeToUseCellData();
      } else {
        mapper2->ScalarVisibilityOff();
      }
      auto a = vtkSmartPointer<vtkActor2D>::New();
      a->SetMapper(mapper2);
      a->GetProperty()->SetLineWidth(static_cast<float>(width));
      a->GetProperty()->SetColor(col.r, col.g, col.b);
      a->PickableOff();
      return vtkSmartPointer<vtkProp>(a);
    };
    vtkNew<vtkPolyData> lines2;
    lines2->SetPoints(lp);
    lines2->SetLines(ll);
    std::vector<vtkSmartPointer<vtkProp>> props = {
        actor2D(texels.polyData(), true, 1.0, kEnds), actor2D(lines2, false, 4.5, rgb(0x101010)),
        actor2D(lines2, false, 2.0, kConic), actor2D(markers.polyData(), true, 1.0, kEnds)};
    vtkNew<vtkTextActor> insetTitle;
    insetTitle->SetInput(("occlusion map, portal " +
                          std::to_string(rec.maps[static_cast<std::size_t>(m)].portal) +
                          " (face-on)")
                             .c_str());
    insetTitle->SetPosition(kX0 - kPad, kY0 + kInset + kPad + 3.0 * u);
    styleText(insetTitle->GetTextProperty(), font(13), palette::kText, true);
    props.push_back(insetTitle);
    // The panel's legend.
    struct Row {
      int swatch;  // 0 texel, 1 line, 2 marker
      Color color;
      const char* text;
    };
    // The texels' kinds, the lines and the markers where drawn (the legend said "in a frustum"
    // beside a map no frustum cuts).
    std::vector<Row> rows;
    if (ofState[static_cast<std::size_t>(TexelState::Visible)] > 0)
      rows.push_back({0, kTexelVisible, "visible texel"});
    if (ofState[static_cast<std::size_t>(TexelState::Static)] > 0)
      rows.push_back({0, kTexelStatic, "blocked by geometry"});
    if (ofState[static_cast<std::size_t>(TexelState::Frustum)] > 0)
      rows.push_back({0, kTexelFrustum, "in a frustum"});
    if (ll->GetNumberOfCells() > 0) rows.push_back({1, kConic, "frustum cut (conic)"});
    if (candidates) rows.push_back({2, kEnds, "candidate"});
    if (chosen) rows.push_back({2, palette::kHighlight, "chosen point"});
    if (midpoints) rows.push_back({2, kSubDivide, "subDivide midpoint"});
    const double kRowH = 16.0 * u, kLx = kX0 + kInset + kPad + 6.0 * u, kLw = 162.0 * u;
    const double top = kY0 + kInset + kPad;
    const double bottom = top - kRowH * static_cast<double>(rows.size()) - 8.0 * u;
    ColoredQuads legendQuads;
    legendQuads.add(kLx, bottom, kLw, top - bottom, rgb(0x15171B));
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const double y = top - 4.0 * u - kRowH * (static_cast<double>(r) + 1.0) + 3.0 * u;
      const Row& row = rows[r];
      if (row.swatch == 0) {
        legendQuads.add(kLx + 6 * u, y, 12 * u, 10 * u, row.color);
      } else if (row.swatch == 1) {
        legendQuads.add(kLx + 5 * u, y + 3 * u, 14 * u, 4 * u, rgb(0x101010));
        legendQuads.add(kLx + 5 * u, y + 4 * u, 14 * u, 2 * u, row.color);
      } else {
        legendQuads.add(kLx + 7 * u, y + 1 * u, 9 * u, 9 * u, rgb(0x101010));
        legendQuads.add(kLx + 8 * u, y + 2 * u, 7 * u, 7 * u, row.color);
      }
      vtkNew<vtkTextActor> t;
      t->SetInput(row.text);
      t->SetPosition(kLx + 26 * u, y - 1 * u);
      styleText(t->GetTextProperty(), font(12), palette::kText, false);
      t->GetTextProperty()->SetShadow(false);
      props.push_back(t);
    }
    props.insert(props.begin() + 4, actor2D(legendQuads.polyData(), true, 1.0, kEnds));
    layers.addProps("occlusion map inset", std::move(props));
    occlusionPanel = {0.0, 0.0, kLx + kLw + 4.0 * u, kY0 + kInset + kPad + 23.0 * u};
  }
  entries.push_back({"occlusion map (panel: face-on)", kTexelVisible});
  captionLine = "occlusion map of portal " +
                std::to_string(rec.maps[static_cast<std::size_t>(m)].portal) + why + ": " +
                std::to_string(om.visibleCount()) + " of " + std::to_string(om.usedCount()) +
                " texels visible";
  // Frusta and cuts where there are any (the panel's legend names their colours).
  if (om.frustumCount() > 0) captionLine += ", " + std::to_string(om.frustumCount()) + " in frusta";
  if (!cuts.empty())
    captionLine +=
        ", " + std::to_string(cuts.size()) + " conic cut" + (cuts.size() == 1 ? "" : "s");
}

}  // namespace vtp
