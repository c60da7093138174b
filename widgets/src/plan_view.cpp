#include "vtp/widgets/plan_view.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkLegendBoxActor.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

#include "vtp/geometry/ccc.h"
#include "vtp/widgets/color.h"
#include "vtp/widgets/convex_hull.h"
#include "vtp/widgets/layers.h"
#include "vtp/widgets/roadmap_view.h"

#include "view_text.h"

namespace vtp {

using view_text::counted;
using view_text::fixed;
using view_text::makeTable;
using view_text::styleText;

namespace {

// Gives `actor` a closed rectangle (x0, y0)-(x1, y1) in its renderer's normalized viewport.
void setViewportFrame(vtkActor2D* actor, double x0, double y0, double x1, double y1) {
  vtkNew<vtkPoints> points;
  const double xy[5][2] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}};
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(5);
  for (const auto& q : xy)
    lines->InsertCellPoint(points->InsertNextPoint(q[0], q[1], 0.0));
  vtkNew<vtkPolyData> frame;
  frame->SetPoints(points);
  frame->SetLines(lines);
  vtkNew<vtkCoordinate> normalized;
  normalized->SetCoordinateSystemToNormalizedViewport();
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(frame);
  mapper->SetTransformCoordinate(normalized);
  actor->SetMapper(mapper);
}

// Plan colours (Okabe-Ito where they carry meaning).
constexpr Color kClosed = rgb(0x9A9A9A);
constexpr Color kOpen = rgb(0x0072B2);
constexpr Color kBlocked = rgb(0xD55E00);
constexpr Color kFree = rgb(0x009E73);
constexpr Color kFocusMark = rgb(0xCC79A7);
constexpr Color kEnds = rgb(0xF2F2F2);
constexpr Color kPath = rgb(0xF0F0F0);
constexpr Color kTrajectory = rgb(0x56B4E9);
constexpr Color kTexelVisible = rgb(0x009E73);
constexpr Color kTexelStatic = rgb(0x4A4A4A);
constexpr Color kTexelFrustum = rgb(0xE69F00);
constexpr Color kSubDivide = rgb(0xCC79A7);
constexpr Color kConic = rgb(0xD55E00);  // a frustum's cut of a disk's plane
constexpr Color kTimelineSeen = rgb(0x009E73);
constexpr Color kTimelineHidden = rgb(0xD55E00);

// Ray exit distance from the box (the ray starts inside), else the farthest corner.
double clipToBox(const Vec3& o, const Vec3& d, const Aabb& box) {
  double tExit = std::numeric_limits<double>::infinity();
  const double oc[3] = {o.x, o.y, o.z}, dc[3] = {d.x, d.y, d.z};
  const double lo[3] = {box.lo.x, box.lo.y, box.lo.z}, hi[3] = {box.hi.x, box.hi.y, box.hi.z};
  bool inside = true;
  for (int k = 0; k < 3; ++k) {
    if (oc[k] < lo[k] || oc[k] > hi[k]) inside = false;
    if (std::abs(dc[k]) < 1e-12) continue;
    const double t = ((dc[k] > 0 ? hi[k] : lo[k]) - oc[k]) / dc[k];
    tExit = std::min(tExit, t);
  }
  if (inside && std::isfinite(tExit)) return tExit;
  return distance(box.lo, box.hi);
}

// Axis-aligned rectangles, each in its own colour, for a 2D overlay (pixel coordinates).
class ColoredQuads {
 public:
  ColoredQuads() { colors_->SetNumberOfComponents(3); }
  // The rectangle with corners (ax, ay) and (bx, by).
  void addCorners(double ax, double ay, double bx, double by, const Color& c) {
    const vtkIdType ids[4] = {
        points_->InsertNextPoint(ax, ay, 0.0), points_->InsertNextPoint(bx, ay, 0.0),
        points_->InsertNextPoint(bx, by, 0.0), points_->InsertNextPoint(ax, by, 0.0)};
    cells_->InsertNextCell(4, ids);
    colors_->InsertNextTuple3(c.r * 255, c.g * 255, c.b * 255);
  }
  // The rectangle at (x, y) of size w x h.
  void add(double x, double y, double w, double h, const Color& c) {
    addCorners(x, y, x + w, y + h, c);
  }
  // Sets out's points, polygons and cell colours to these rectangles.
  void fill(vtkPolyData* out) const {
    out->SetPoints(points_);
    out->SetPolys(cells_);
    out->GetCellData()->SetScalars(colors_);
  }
  vtkSmartPointer<vtkPolyData> polyData() const {
    auto out = vtkSmartPointer<vtkPolyData>::New();
    fill(out);
    return out;
  }

 private:
  vtkNew<vtkPoints> points_;
  vtkNew<vtkCellArray> cells_;
  vtkNew<vtkUnsignedCharArray> colors_;
};

std::vector<Vec3> polylineEnds(const std::vector<Vec3>& pts) {
  std::vector<Vec3> ends;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
    ends.push_back(pts[i]);
    ends.push_back(pts[i + 1]);
  }
  return ends;
}

}  // namespace

const char* stageName(PlanStage s) {
  switch (s) {
    case PlanStage::Search:
      return "search";
    case PlanStage::Obstacles:
      return "obstacles";
    case PlanStage::Cones:
      return "cones";
    case PlanStage::Smoothing:
      return "smoothing";
    case PlanStage::Camera:
      return "camera";
  }
  return "search";
}

std::optional<PlanStage> planStageFromName(std::string_view name) {
  for (PlanStage s : kPlanStages)
    if (name == stageName(s)) return s;
  return std::nullopt;
}

Vec3 searchNodePoint(const Roadmap& map, const PlanRecords& plan, std::uint32_t node) {
  if (node < map.portals.size()) return map.portals[node].disk.center;
  if (node == plan.search.startNode) return plan.query.start;
  return plan.query.goal;
}

std::optional<PredicateCase> edgeTestCase(const Roadmap& map, const PlanRecords& plan,
                                          int edgeTest) {
  const auto& tests = plan.search.edgeTests;
  if (edgeTest < 0 || edgeTest >= static_cast<int>(tests.size()) || plan.query.obstacles.empty())
    return std::nullopt;
  const auto& t = tests[static_cast<std::size_t>(edgeTest)];
  const std::size_t P = map.portals.size();
  PredicateCase c;
  c.id = "edge-test-" + std::to_string(edgeTest + 1);
  const Vec3 a = searchNodePoint(map, plan, t.from), b = searchNodePoint(map, plan, t.to);
  if (t.from < P && t.to < P) {
    c.kind = CaseKind::CircleCircle;
    c.diskA = map.portals[t.from].disk;
    c.diskB = map.portals[t.to].disk;
  } else if (t.from < P || t.to < P) {
    c.kind = CaseKind::PointCircle;
    c.pointA = t.from < P ? b : a;
    c.diskB = map.portals[t.from < P ? t.from : t.to].disk;
  } else {
    c.kind = CaseKind::PointPoint;
    c.pointB = b;
  }
  if (c.kind != CaseKind::PointCircle)
    c.pointA = c.kind == CaseKind::PointPoint ? a : c.diskA.center;
  if (c.kind != CaseKind::PointPoint) c.pointB = c.diskB.center;
  std::size_t k = 0;
  if (t.obstacle >= 0 && t.obstacle < static_cast<int>(plan.query.obstacles.size())) {
    k = static_cast<std::size_t>(t.obstacle);
  } else {
    const Vec3 mid = (a + b) * 0.5;
    for (std::size_t i = 1; i < plan.query.obstacles.size(); ++i)
      if (distance(plan.query.obstacles[i].center, mid) <
          distance(plan.query.obstacles[k].center, mid))
        k = i;
  }
  const Ball& o = plan.query.obstacles[k];
  c.ball = Ball{o.center, o.radius + plan.query.cameraRadius};
  if (t.sphere != kNoIndex && t.sphere < map.spheres.size()) c.parent = map.spheres[t.sphere];
  return c;
}

SearchState searchStateAt(const Roadmap& map, const PlanRecords& plan, int expansions) {
  SearchState out;
  const SearchRecord& rec = plan.search;
  const std::size_t nodes = map.portals.size() + 2;
  const int n = std::clamp(expansions, 0, static_cast<int>(rec.expansions.size()));
  std::vector<std::vector<std::size_t>> from(nodes);
  for (std::size_t k = 0; k < rec.edgeTests.size(); ++k) {
    const auto& t = rec.edgeTests[k];
    if (t.blocked || t.from >= nodes || t.to >= nodes) continue;
    from[t.from].push_back(k);
  }
  std::vector<std::uint32_t> parent(nodes, kNoIndex);
  std::vector<std::uint8_t> closed(nodes, 0), open(nodes, 0);
  // Replay: each expansion closes its node, with the parent A* reached it from; the free
  // edges tested from it open their ends.
  for (int k = 0; k < n; ++k) {
    const auto& e = rec.expansions[static_cast<std::size_t>(k)];
    if (e.node >= nodes) continue;
    parent[e.node] = e.parent < nodes ? e.parent : kNoIndex;
    closed[e.node] = 1;
    for (std::size_t i : from[e.node])
      open[rec.edgeTests[i].to] = 1;
  }
  for (std::uint32_t v = 0; v < nodes; ++v) {
    if (closed[v])
      out.closed.push_back(v);
    else if (open[v])
      out.open.push_back(v);
  }
  if (n > 0) {
    std::uint32_t v = rec.expansions[static_cast<std::size_t>(n - 1)].node;
    for (std::size_t guard = 0; v != kNoIndex && guard < nodes; ++guard) {
      out.bestPath.push_back(v);
      v = parent[v];
    }
    std::reverse(out.bestPath.begin(), out.bestPath.end());
  }
  return out;
}

const SmoothingRecord::SubDivision* subdivisionOfStep(const SmoothingRecord& rec, int k) {
  // Records are pushed in step order: the last one that starts at or before k.
  const auto it = std::upper_bound(
      rec.subdivisions.begin(), rec.subdivisions.end(), k,
      [](int step, const SmoothingRecord::SubDivision& d) { return step < d.firstStep; });
  if (it == rec.subdivisions.begin()) return nullptr;
  const SmoothingRecord::SubDivision& d = *std::prev(it);
  return k < d.firstStep + d.calls ? &d : nullptr;
}

std::vector<Vec3> smoothingPathAt(const SmoothingRecord& rec, int steps) {
  using Kind = SmoothingRecord::Step::Kind;
  const int n = std::clamp(steps, 0, static_cast<int>(rec.steps.size()));
  if (n == 0) return rec.initial;
  const int it = rec.steps[static_cast<std::size_t>(n - 1)].iteration;
  std::vector<Vec3> path = it > 0 && it - 1 < static_cast<int>(rec.iterations.size())
                               ? rec.iterations[static_cast<std::size_t>(it - 1)]
                               : rec.initial;
  int first = n - 1;
  while (first > 0 && rec.steps[static_cast<std::size_t>(first - 1)].iteration == it)
    --first;
  for (int k = first; k < n; ++k) {
    const auto& s = rec.steps[static_cast<std::size_t>(k)];
    const auto i = static_cast<std::size_t>(s.node);
    if (i >= path.size()) continue;
    if (s.kind == Kind::Move) {
      path[i] = s.after;
    } else if (s.kind == Kind::Skip) {
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
    } else if (s.kind == Kind::SubDivide) {
      // The points replace the node after the last call, when the result was accepted.
      const auto* d = subdivisionOfStep(rec, k);
      if (d != nullptr && d->accepted && k + 1 == d->firstStep + d->calls) {
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
        path.insert(path.begin() + static_cast<std::ptrdiff_t>(i), d->points.begin(),
                    d->points.end());
      }
    }
  }
  return path;
}

std::vector<std::vector<Vec3>> frustumCut(const ShadowFrustum& s, const Disk& d, int samples) {
  std::vector<std::vector<Vec3>> out;
  const Vec3 f = s.cone.vertex, a = s.cone.axis, n = d.normal;
  const double cosA = s.cone.cosHalfAngle, sinA = std::sqrt(std::max(0.0, 1.0 - cosA * cosA));
  const double h = dot(n, d.center - f);  // the plane: n·(x - f) = h
  const double tNear = s.nearOffset / cosA;
  if (std::abs(h) < 1e-12 || cosA <= 0.0) return out;
  const Vec3 b1 = normalized(anyPerpendicular(a)), b2 = cross(a, b1);
  // The generator at angle psi meets the plane at x = f + t g (t > 0); the conic's points in
  // the frustum and the disk are those with t >= tNear and |x - c| <= r.
  auto hit = [&](double psi, Vec3& x) {
    const Vec3 g = a * cosA + (b1 * std::cos(psi) + b2 * std::sin(psi)) * sinA;
    const double ng = dot(n, g);
    if (std::abs(ng) < 1e-15) return false;
    const double t = h / ng;
    if (!(t >= tNear) || !std::isfinite(t)) return false;
    x = f + g * t;
    return distanceSquared(x, d.center) <= d.radius * d.radius;
  };
  // The boundary between psi values in and out, by bisection (in at `in`).
  auto edge = [&](double in, double outPsi) {
    Vec3 p;
    for (int k = 0; k < 48; ++k) {
      const double mid = 0.5 * (in + outPsi);
      if (hit(mid, p))
        in = mid;
      else
        outPsi = mid;
    }
    hit(in, p);
    return p;
  };
  const int m = std::max(8, samples);
  const double step = 2.0 * std::numbers::pi / m;
  std::vector<Vec3> run;
  bool prevIn = false, firstAtZero = false;
  for (int k = 0; k <= m; ++k) {
    const double psi = k * step;
    Vec3 x;
    const bool in = hit(psi, x);
    if (k == 0) firstAtZero = in;
    if (in && !prevIn && k > 0) run.push_back(edge(psi, psi - step));
    if (in) run.push_back(x);
    if (!in && prevIn) {
      run.push_back(edge(psi - step, psi));
      out.push_back(std::move(run));
      run.clear();
    }
    prevIn = in;
  }
  if (!run.empty()) {
    // In at psi = 2 pi, which is psi = 0: the run continues the first one (when that one
    // was closed at some psi, it started at 0).
    if (!out.empty() && firstAtZero) {
      run.pop_back();
      run.insert(run.end(), out.front().begin(), out.front().end());
      out.front() = std::move(run);
    } else {
      out.push_back(std::move(run));
    }
  }
  // The chord of the touching circle's disk on the plane (the frustum's near cap), clipped
  // to the disk: the line where the cap plane a·(x - f) = nearOffset meets the disk's plane.
  const Vec3 u = cross(a, n);
  const double uu = lengthSquared(u);
  if (uu > 1e-18) {
    const double an = dot(a, n);
    const double h1 = dot(a, f) + s.nearOffset, h2 = dot(n, d.center);
    const Vec3 x0 = (a * (h1 - h2 * an) + n * (h2 - h1 * an)) * (1.0 / (1.0 - an * an));
    const Vec3 dir = u * (1.0 / std::sqrt(uu));
    const Vec3 capCenter = f + a * s.nearOffset;
    const double capRadius = tNear * sinA;
    double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
    auto clip = [&](const Vec3& c, double r) {
      const Vec3 w = x0 - c;
      const double b = dot(w, dir), disc = b * b - (lengthSquared(w) - r * r);
      if (disc <= 0.0) return false;
      lo = std::max(lo, -b - std::sqrt(disc));
      hi = std::min(hi, -b + std::sqrt(disc));
      return true;
    };
    if (clip(capCenter, capRadius) && clip(d.center, d.radius) && lo < hi)
      out.push_back({x0 + dir * lo, x0 + dir * hi});
  }
  return out;
}

std::string planLabel(const PlanRecords& r) {
  return std::string(name(r.query.strategy)) + ", alpha " + fixed(r.query.alpha, 1);
}

std::vector<ComparisonRow> comparisonRows(const PlanRecords& a, const PlanRecords& b,
                                          bool timings) {
  std::vector<ComparisonRow> rows;
  auto ok = [](const PlanRecords& r) { return r.result.status == PlanResult::Status::Ok; };
  auto cell = [&](const PlanRecords& r, double v, int digits) {
    if (!ok(r)) return std::string("no path");
    if (std::isinf(v)) return std::string("none");
    return fixed(v, digits);
  };
  auto row = [&](const char* n, double va, double vb, int digits, double scale = 1.0) {
    rows.push_back({n, cell(a, va * scale, digits), cell(b, vb * scale, digits)});
  };
  const PathMetrics& ma = a.smoothedMetrics;
  const PathMetrics& mb = b.smoothedMetrics;
  row("length (m)", ma.length, mb.length, 2);
  row("visibility (%)", ma.visibility, mb.visibility, 1, 100.0);
  row("clearance static (m)", ma.clearanceStatic, mb.clearanceStatic, 3);
  row("clearance obstacles (m)", ma.clearanceObstacles, mb.clearanceObstacles, 3);
  row("smoothness (rad/m)", ma.smoothness, mb.smoothness, 3);
  row("expanded", static_cast<double>(a.result.expanded), static_cast<double>(b.result.expanded),
      0);
  row("edges blocked", static_cast<double>(a.result.edgesBlocked),
      static_cast<double>(b.result.edgesBlocked), 0);
  if (timings) row("search (ms)", a.result.searchMs, b.result.searchMs, 2);
  return rows;
}

struct PlanView::Impl {
  explicit Impl(RoadmapView& b) : base(b), layers(b.renderer()) {}

  RoadmapView& base;
  Layers layers;
  std::shared_ptr<const PlanRecords> plan;
  std::optional<Query> preview;
  bool shown = false;
  PlanStage stage = PlanStage::Search;
  int step = 0;
  // Each stage's own step; a stage not visited yet opens at its last step.
  std::map<PlanStage, int> stageStep;
  int selectedEdge = -1;
  int selectedMap = -1;
  vtkNew<vtkTextActor> title;
  vtkNew<vtkTextActor> stepLabel;
  vtkNew<vtkTextActor> counts;
  vtkNew<vtkTextActor> caption;
  vtkNew<vtkLegendBoxActor> legend;
  vtkNew<vtkScalarBarActor> colorBar;
  vtkSmartPointer<vtkLookupTable> penaltyTable;
  struct Entry {
    std::string text;
    Color color;
  };
  std::vector<Entry> entries;
  std::size_t legendChars = 8;
  std::string stepLine, countsLine, captionLine;
  std::string refineLine;          // under the counts: the heuristic's refinement, when it ran
  vtkNew<vtkRenderer> cameraView;  // the camera stage's second view
  vtkNew<vtkTextActor> insetText;
  vtkNew<vtkActor2D> insetFrame;
  vtkNew<vtkCallbackCommand> onStart;
  unsigned long startTag = 0;
  // The camera stage's timeline strip, laid out in pixels at render time (layoutTimeline).
  bool timelineOn = false;
  vtkNew<vtkPolyData> timelineCells;
  vtkNew<vtkActor2D> timeline;
  vtkNew<vtkTextActor> timelineTitle;
  vtkNew<vtkTextActor> timelineTime;
  double timelineRect[4] = {0.0, 0.0, 0.0, 0.0};  // x0, y0, x1, y1 (display pixels)
  // Compare mode: the label before the title and a frame in its colour.
  std::string compareLabel;
  Color compareColor;
  vtkNew<vtkActor2D> compareFrame;
  // Frame times of the camera stage and the end of the last frame's cell.
  double frameTime(std::size_t i) const;
  double timelineEnd() const;
  void layoutTimeline(double w, double k, double margin);

  // Text, legend and colour bar placed in pixels at render time (designed at 800 x 600,
  // scaled with the viewport like RoadmapView's).
  static void layoutCallback(vtkObject*, unsigned long, void* self, void*) {
    static_cast<Impl*>(self)->layout();
  }
  void layout();

  void setup();
  void rebuild();
  void drawQuery(const Query& q);
  void drawSearch();
  void drawObstacles();
  void drawCones();
  void drawSmoothing();
  void drawCamera();
  void drawPolyline(const std::string& name, const std::vector<Vec3>& pts, const Color& c,
                    double width);
  void updateTexts();
  int lastStep() const;
  double scale() const;
  const Roadmap* map() const { return base.roadmap(); }
};

void PlanView::Impl::setup() {
  vtkRenderer* ren = base.renderer();
  const double ys[4] = {0.985, 0.945, 0.91, 0.02};
  vtkTextActor* texts[4] = {title.Get(), stepLabel.Get(), counts.Get(), caption.Get()};
  for (int i = 0; i < 4; ++i) {
    texts[i]->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    texts[i]->GetPositionCoordinate()->SetValue(0.012, ys[i]);
    texts[i]->GetTextProperty()->SetVerticalJustificationToTop();
    texts[i]->PickableOff();
    texts[i]->SetVisibility(false);
    ren->AddViewProp(texts[i]);
  }
  caption->GetTextProperty()->SetVerticalJustificationToBottom();
  caption->GetPositionCoordinate()->SetValue(0.012, 0.02);
  styleText(title->GetTextProperty(), 17, palette::kText, true);
  styleText(stepLabel->GetTextProperty(), 15, palette::kHighlight, false);
  styleText(counts->GetTextProperty(), 14, palette::kText, false);
  styleText(caption->GetTextProperty(), 14, palette::kText, false);

  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.08, 0.09, 0.11);
  legend->SetBackgroundOpacity(0.75);
  legend->BorderOff();
  legend->LockBorderOff();
  legend->ScalarVisibilityOff();
  legend->SetPadding(4);
  styleText(legend->GetEntryTextProperty(), 14, palette::kText, false);
  legend->GetEntryTextProperty()->SetShadow(false);
  legend->PickableOff();
  legend->SetVisibility(false);
  ren->AddViewProp(legend);

  penaltyTable = makeTable(&viridis, 0.0, 1.0);
  colorBar->SetLookupTable(penaltyTable);
  // SPEC 3: v(e) = v_static * (1 - covered): the share of the edge's visibility its
  // shadows leave (1: untouched, 0: in shadow all along).
  colorBar->SetTitle("visibility kept\n(1 - shadowed)");
  colorBar->SetOrientationToVertical();
  colorBar->SetNumberOfLabels(5);
  colorBar->SetLabelFormat("%.2f");
  colorBar->UnconstrainedFontSizeOn();
  colorBar->SetBarRatio(0.3);
  colorBar->SetTextPositionToPrecedeScalarBar();
  colorBar->SetMaximumWidthInPixels(140);
  styleText(colorBar->GetTitleTextProperty(), 14, palette::kText, true);
  styleText(colorBar->GetLabelTextProperty(), 13, palette::kText, false);
  colorBar->GetTitleTextProperty()->SetShadow(false);
  colorBar->GetLabelTextProperty()->SetShadow(false);
  colorBar->DrawBackgroundOn();
  colorBar->GetBackgroundProperty()->SetColor(0.08, 0.09, 0.11);
  colorBar->GetBackgroundProperty()->SetOpacity(0.75);
  colorBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  colorBar->GetPositionCoordinate()->SetValue(0.85, 0.2);
  colorBar->SetWidth(0.14);
  colorBar->SetHeight(0.4);
  colorBar->PickableOff();
  colorBar->SetVisibility(false);
  ren->AddViewProp(colorBar);
  cameraView->SetViewport(0.0, 0.0, 0.34, 0.34);
  cameraView->SetLayer(0);
  cameraView->SetBackground(0.06, 0.07, 0.09);
  cameraView->InteractiveOff();
  cameraView->SetDraw(false);
  styleText(insetText->GetTextProperty(), 13, palette::kText, true);
  insetText->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  insetText->GetPositionCoordinate()->SetValue(0.03, 0.9);
  insetText->GetTextProperty()->SetVerticalJustificationToTop();
  {
    // A frame around the second view, in its normalized viewport.
    setViewportFrame(insetFrame, 0.002, 0.002, 0.998, 0.998);
    insetFrame->GetProperty()->SetColor(palette::kText.r, palette::kText.g, palette::kText.b);
    insetFrame->GetProperty()->SetLineWidth(2.0);
  }
  {
    // The timeline: cells coloured per frame (direct colours), rebuilt at layout.
    vtkNew<vtkPolyDataMapper2D> tm;
    tm->SetInputData(timelineCells);
    tm->SetColorModeToDirectScalars();
    tm->SetScalarModeToUseCellData();
    timeline->SetMapper(tm);
    timeline->PickableOff();
    timeline->SetVisibility(false);
    ren->AddViewProp(timeline);
    for (vtkTextActor* t : {timelineTitle.Get(), timelineTime.Get()}) {
      styleText(t->GetTextProperty(), 13, palette::kText, false);
      t->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
      t->PickableOff();
      t->SetVisibility(false);
      ren->AddViewProp(t);
    }
    timelineTitle->SetInput("timeline (click to seek)");
    timelineTime->GetTextProperty()->SetJustificationToRight();
  }
  {
    // Compare mode's frame around the whole view, in its normalized viewport.
    setViewportFrame(compareFrame, 0.002, 0.003, 0.998, 0.997);
    compareFrame->GetProperty()->SetLineWidth(4.0);
    compareFrame->PickableOff();
    compareFrame->SetVisibility(false);
    ren->AddViewProp(compareFrame);
  }
  onStart->SetCallback(&Impl::layoutCallback);
  onStart->SetClientData(this);
  startTag = ren->AddObserver(vtkCommand::StartEvent, onStart);
}

double PlanView::Impl::frameTime(std::size_t i) const {
  const auto& frames = plan->cameraFrames();
  return i < frames.size() ? frames[i].t : timelineEnd();
}

double PlanView::Impl::timelineEnd() const {
  const auto& frames = plan->cameraFrames();
  if (frames.empty()) return 0.0;
  const double dt =
      frames.size() > 1 ? (frames.back().t - frames.front().t) / (frames.size() - 1.0) : 1.0;
  return frames.back().t + (dt > 0.0 ? dt : 1.0);
}

// The strip along the bottom, right of the camera view and left of the axes marker: one cell
// per run of frames with the same focus visibility, the current frame as a yellow bar.
void PlanView::Impl::layoutTimeline(double w, double k, double margin) {
  const auto& frames = plan->cameraFrames();
  const double x0 = (cameraView->GetDraw() ? 0.34 * w : 0.0) + 2.0 * margin;
  const double x1 = std::max(x0 + 40.0, 0.86 * w - margin);
  const double y0 = margin + 2.0 * k, y1 = y0 + 16.0 * k;
  timelineRect[0] = x0;
  timelineRect[1] = y0;
  timelineRect[2] = x1;
  timelineRect[3] = y1;
  const double t0 = frames.front().t, t1 = timelineEnd();
  auto X = [&](double t) { return x0 + (x1 - x0) * (t - t0) / std::max(t1 - t0, 1e-12); };
  ColoredQuads quads;
  auto box = [&](double ax, double ay, double bx, double by, const Color& c) {
    quads.addCorners(ax, ay, bx, by, c);
  };
  box(x0 - 2.0, y0 - 2.0, x1 + 2.0, y1 + 2.0, rgb(0x101010));
  auto seen = [&](std::size_t i) {
    return i < plan->frameFocusVisible.size() && plan->frameFocusVisible[i] != 0;
  };
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i + 1;
    while (j < frames.size() && seen(j) == seen(i))
      ++j;
    box(X(frameTime(i)), y0, X(frameTime(j)), y1, seen(i) ? kTimelineSeen : kTimelineHidden);
    i = j;
  }
  // Whole seconds as ticks below the strip.
  for (double t = std::ceil(t0); t <= t1; t += 1.0)
    box(X(t) - 0.5, y0 - 2.0 - 4.0 * k, X(t) + 0.5, y0 - 2.0, palette::kText);
  const auto f = static_cast<std::size_t>(std::clamp(step, 0, lastStep()));
  const double xc = 0.5 * (X(frameTime(f)) + X(frameTime(f + 1)));
  const double half = std::max(1.5, 1.5 * k);
  box(xc - half - 1.5, y0 - 5.0 * k, xc + half + 1.5, y1 + 5.0 * k, rgb(0x101010));
  box(xc - half, y0 - 4.0 * k, xc + half, y1 + 4.0 * k, palette::kHighlight);
  quads.fill(timelineCells);
  timelineCells->Modified();
  view_text::fitFont(timelineTitle->GetTextProperty(), 13, k);
  view_text::fitFont(timelineTime->GetTextProperty(), 13, k);
  timelineTitle->GetPositionCoordinate()->SetValue(x0, y1 + 5.0 * k);
  timelineTime->GetPositionCoordinate()->SetValue(x1, y1 + 5.0 * k);
  timelineTime->SetInput(
      ("t = " + fixed(frames[f].t) + " of " + fixed(frames.back().t) + " s").c_str());
}

double PlanView::Impl::scale() const {
  if (const Roadmap* m = map()) {
    const double d = distance(m->domain.lo, m->domain.hi);
    if (d > 0.0) return d * 0.008;
  }
  return 0.05;
}

int PlanView::Impl::lastStep() const {
  if (!plan) return 0;
  switch (stage) {
    case PlanStage::Search:
      return static_cast<int>(plan->search.expansions.size());
    case PlanStage::Obstacles:
      return static_cast<int>(plan->search.edgeTests.size());
    case PlanStage::Cones:
      return static_cast<int>(plan->result.frusta.size());
    case PlanStage::Smoothing:
      return static_cast<int>(plan->smoothing.steps.size());
    case PlanStage::Camera:
      return std::max(0, static_cast<int>(plan->cameraFrames().size()) - 1);
  }
  return 0;
}

void PlanView::Impl::drawPolyline(const std::string& name, const std::vector<Vec3>& pts,
                                  const Color& c, double width) {
  if (pts.size() < 2) return;
  const std::vector<Vec3> ends = polylineEnds(pts);
  layers.addSegments(name, ends, width).color(c);
}

void PlanView::Impl::drawQuery(const Query& q) {
  const Vec3 f[1] = {q.focus};
  layers.addPoints("focus", f, 2.2).color(kFocusMark);
  layers.addLabel("focus label", q.focus, "  focus", kFocusMark);
  const Vec3 ends[2] = {q.start, q.goal};
  layers.addPoints("start and goal", ends, 1.8).color(kEnds);
  layers.addLabel("start label", q.start, "  start", kEnds);
  layers.addLabel("goal label", q.goal, "  goal", kEnds);
  for (std::size_t k = 0; k < q.obstacles.size(); ++k) {
    const Ball& b = q.obstacles[k];
    const std::string n = "obstacle " + std::to_string(k);
    layers.addBall(n, b, 32).color(palette::kBall).specular(0.3);
    layers.addBall(n + " inflated", Ball{b.center, b.radius + q.cameraRadius}, 32)
        .color(palette::kBall)
        .opacity(0.15);
    layers.addLabel(n + " label", b.center + Vec3{0.0, b.radius + q.cameraRadius, 0.0},
                    "O" + std::to_string(k), palette::kHit);
  }
  entries.push_back({"focus", kFocusMark});
  entries.push_back({"start, goal", kEnds});
  if (!q.obstacles.empty())
    entries.push_back({"obstacles (shell: + camera radius)", palette::kBall});
}

void PlanView::Impl::drawSearch() {
  const SearchState st = searchStateAt(*map(), *plan, step);
  std::vector<Vec3> closed, open, best;
  for (auto v : st.closed)
    closed.push_back(searchNodePoint(*map(), *plan, v));
  for (auto v : st.open)
    open.push_back(searchNodePoint(*map(), *plan, v));
  for (auto v : st.bestPath)
    best.push_back(searchNodePoint(*map(), *plan, v));
  if (!closed.empty()) layers.addPoints("closed set", closed, 0.9).color(kClosed);
  if (!open.empty()) layers.addPoints("open set", open, 1.1).color(kOpen);
  drawPolyline("best path", best, palette::kHighlight, 2.2);
  if (!best.empty()) {
    const Vec3 cur[1] = {best.back()};
    layers.addPoints("current node", cur, 1.6).color(palette::kHighlight);
  }
  entries.push_back({"closed set (" + std::to_string(closed.size()) + ")", kClosed});
  entries.push_back({"open set (" + std::to_string(open.size()) + ")", kOpen});
  entries.push_back({"best path to the expanded node", palette::kHighlight});
  const auto& ex = plan->search.expansions;
  if (step > 0 && step <= static_cast<int>(ex.size())) {
    const auto& e = ex[static_cast<std::size_t>(step - 1)];
    const std::string node = e.node == plan->search.startNode  ? "start"
                             : e.node == plan->search.goalNode ? "goal"
                                                               : "portal " + std::to_string(e.node);
    stepLine = "step " + std::to_string(step) + " of " + std::to_string(ex.size()) + ": expanded " +
               node + "  g = " + fixed(e.g) + "  f = " + fixed(e.f);
  } else {
    stepLine = "step 0 of " + std::to_string(ex.size()) + ": before the first expansion";
  }
}

void PlanView::Impl::drawObstacles() {
  const auto& tests = plan->search.edgeTests;
  const int n = std::clamp(step, 0, static_cast<int>(tests.size()));
  std::vector<Vec3> blocked, freeEnds;
  for (int k = 0; k < n; ++k) {
    const auto& t = tests[static_cast<std::size_t>(k)];
    auto& dst = t.blocked ? blocked : freeEnds;
    dst.push_back(searchNodePoint(*map(), *plan, t.from));
    dst.push_back(searchNodePoint(*map(), *plan, t.to));
  }
  if (!freeEnds.empty()) layers.addSegments("free edges", freeEnds, 0.8).color(kFree);
  if (!blocked.empty()) layers.addSegments("blocked edges", blocked, 1.4).color(kBlocked);
  entries.push_back({"edges tested: free", kFree});
  entries.push_back({"edges tested: blocked", kBlocked});
  const int sel =
      selectedEdge >= 0 && selectedEdge < static_cast<int>(tests.size()) ? selectedEdge : n - 1;
  stepLine = "step " + std::to_string(n) + " of " + std::to_string(tests.size()) + " edge tests";
  if (sel < 0) return;
  const auto& t = tests[static_cast<std::size_t>(sel)];
  const std::size_t P = map()->portals.size();
  const Vec3 a = searchNodePoint(*map(), *plan, t.from), b = searchNodePoint(*map(), *plan, t.to);
  if (t.from < P && t.to < P) {
    const Ccc ccc{map()->portals[t.from].disk, map()->portals[t.to].disk};
    for (const RegionMesh& r : cccRegionMeshes(ccc, 48))
      layers.addHull("region " + std::to_string(r.region), r.mesh)
          .color(palette::kRegion[r.region])
          .opacity(0.6);
    layers.addDisk("edge disk A", ccc.a).color(palette::kDisk);
    layers.addDisk("edge disk B", ccc.b).color(palette::kDisk);
    if (hasRegions(ccc)) {
      entries.push_back({"region 1 (axis)", palette::kRegion[1]});
      entries.push_back({"region 2 (behind D1)", palette::kRegion[2]});
      entries.push_back({"region 3 (opposite 1)", palette::kRegion[3]});
      entries.push_back({"region 4 (behind D2)", palette::kRegion[4]});
    } else {
      entries.push_back({"CCC volume (disjoint disks)", palette::kRegion[1]});
    }
  } else if (t.from < P || t.to < P) {
    const std::uint32_t portal = t.from < P ? t.from : t.to;
    const Vec3 p = t.from < P ? b : a;
    layers
        .addHull("region 1", hullOfPieces(ClippedDisk::point(p),
                                          ClippedDisk::whole(map()->portals[portal].disk), 48))
        .color(palette::kRegion[1])
        .opacity(0.45);
    layers.addDisk("edge disk", map()->portals[portal].disk).color(palette::kDisk);
    entries.push_back({"oblique cone (point to circle)", palette::kRegion[1]});
  }
  const Vec3 ends[2] = {a, b};
  layers.addSegments("selected edge", ends, 2.0).color(palette::kHighlight);
  auto nodeName = [&](std::uint32_t v) {
    return v == plan->search.startNode  ? std::string("start")
           : v == plan->search.goalNode ? std::string("goal")
                                        : "portal " + std::to_string(v);
  };
  captionLine = "edge test " + std::to_string(sel + 1) + ": " + nodeName(t.from) + " -> " +
                nodeName(t.to) +
                (t.blocked ? ", blocked by O" + std::to_string(t.obstacle) : ", free");
  captionLine += " (" + std::string(name(plan->query.strategy)) + ")";
  // The thesis procedure on the same edge and ball: which step decides, and where.
  if (const auto pc = edgeTestCase(*map(), *plan, sel)) {
    const PredicateResult pr = evaluate(*pc);
    captionLine += "\nthesis: step " + std::to_string(pr.thesis.step) + " decides " +
                   (pr.thesis.intersects ? "hit" : "miss");
    if (pr.thesis.region > 0)
      captionLine += " (ball center in region " + std::to_string(pr.thesis.region) + ")";
    captionLine +=
        ";  hull: " + std::string(pr.hull ? "hit" : "miss") + ", gap " + fixed(pr.gap, 3) + " m";
  }
}

void PlanView::Impl::drawCones() {
  const auto& frusta = plan->result.frusta;
  const int n = step == 0 ? static_cast<int>(frusta.size())
                          : std::clamp(step, 0, static_cast<int>(frusta.size()));
  for (int k = 0; k < n; ++k) {
    const ShadowFrustum& s = frusta[static_cast<std::size_t>(k)];
    const double len = clipToBox(s.cone.vertex, s.cone.axis, map()->domain);
    layers.addFrustum("frustum " + std::to_string(k), s, len)
        .color(palette::kFrustum)
        .opacity(k + 1 == step ? 0.5 : 0.35);
  }
  if (n > 0) entries.push_back({"shadow frusta", palette::kFrustum});
  // Edges tested (free ones) coloured by penalty.
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> pen;
  for (const auto& t : plan->search.edgeTests) {
    if (t.blocked || t.penalty > 0.999) continue;  // only the edges the cones touch
    const Vec3 a = searchNodePoint(*map(), *plan, t.from), b = searchNodePoint(*map(), *plan, t.to);
    const vtkIdType i0 = pts->InsertNextPoint(a.x, a.y, a.z);
    const vtkIdType i1 = pts->InsertNextPoint(b.x, b.y, b.z);
    const vtkIdType ids[2] = {i0, i1};
    lines->InsertNextCell(2, ids);
    pen->InsertNextValue(t.penalty);
  }
  if (lines->GetNumberOfCells() > 0) {
    vtkNew<vtkPolyData> poly;
    poly->SetPoints(pts);
    poly->SetLines(lines);
    poly->GetCellData()->SetScalars(pen);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetLookupTable(penaltyTable);
    mapper->SetScalarRange(0.0, 1.0);
    mapper->SetScalarModeToUseCellData();
    mapper->ScalarVisibilityOn();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetLineWidth(3.0);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
    layers.addProps("edges by penalty", {vtkSmartPointer<vtkProp>(actor.Get())});
  }
  drawPolyline("coarse path", pathPoints(plan->result.coarse), palette::kHighlight, 1.8);
  entries.push_back({"coarse path", palette::kHighlight});
  entries.push_back({"edges in shadow (by visibility kept)", viridis(0.3)});
  colorBar->SetVisibility(true);
  stepLine = step == 0 ? (frusta.size() == 1 ? std::string("the only frustum")
                                             : "all " + std::to_string(frusta.size()) + " frusta")
                       : "frustum " + std::to_string(n) + " of " + std::to_string(frusta.size());
}

void PlanView::Impl::drawSmoothing() {
  using Kind = SmoothingRecord::Step::Kind;
  const SmoothingRecord& rec = plan->smoothing;
  const int n = std::clamp(step, 0, static_cast<int>(rec.steps.size()));
  const SmoothingRecord::Step* current =
      n > 0 ? &rec.steps[static_cast<std::size_t>(n - 1)] : nullptr;
  const SmoothingRecord::SubDivision* call = n > 0 ? subdivisionOfStep(rec, n - 1) : nullptr;
  const std::vector<Vec3> path = smoothingPathAt(rec, n);
  // Frozen points: those of the subDivides accepted up to this step.
  std::vector<Vec3> frozen;
  for (const auto& d : rec.subdivisions)
    if (d.accepted && d.firstStep + d.calls <= n && &d != call)
      frozen.insert(frozen.end(), d.points.begin(), d.points.end());
  drawPolyline("coarse path", rec.initial, kClosed, 0.8);
  drawPolyline("smoothed path", path, palette::kHighlight, 2.0);
  entries.push_back({"coarse path", kClosed});
  entries.push_back({"path after this step", palette::kHighlight});
  if (!frozen.empty()) {
    layers.addPoints("subDivide points", frozen, 1.2).color(kSubDivide);
    entries.push_back({"points of accepted subDivides (frozen)", kSubDivide});
  }
  static const char* kinds[] = {"move", "skip", "subDivide", "rejected move"};
  if (current != nullptr) {
    const Vec3 moved[2] = {current->before, current->after};
    layers.addPoints("moved node", std::span<const Vec3>(moved + 1, 1), 1.8).color(palette::kHit);
    layers.addSegments("move", moved, 1.2).color(palette::kHit);
    entries.push_back(
        {current->kind == Kind::SubDivide ? "this call: midpoint -> point" : "this step's node",
         palette::kHit});
    stepLine = "step " + std::to_string(n) + " of " + std::to_string(rec.steps.size()) +
               ": iteration " + std::to_string(current->iteration + 1) + ", " +
               kinds[static_cast<int>(current->kind)] + " of node " + std::to_string(current->node);
  } else {
    stepLine = "step 0 of " + std::to_string(rec.steps.size()) + ": the coarse path";
  }
  if (current != nullptr && call != nullptr) {
    // This subDivide: its calls so far (midpoint -> point), the points they inserted, and the
    // chain they make between the node's neighbours (the node's replacement if accepted).
    const int done = n - call->firstStep;  // calls so far, this one included
    const bool last = done == call->calls;
    std::vector<Vec3> calls, inserted;
    for (int k = call->firstStep; k < n; ++k) {
      const auto& s = rec.steps[static_cast<std::size_t>(k)];
      calls.push_back(s.before);
      calls.push_back(s.after);
    }
    for (const Vec3& p : call->points)
      for (int k = call->firstStep; k < n; ++k)
        if (rec.steps[static_cast<std::size_t>(k)].after == p) {
          inserted.push_back(p);
          break;
        }
    if (calls.size() > 2) layers.addSegments("subDivide calls", calls, 0.7).color(kSubDivide);
    const std::vector<Vec3> before = smoothingPathAt(rec, call->firstStep);
    const auto i = static_cast<std::size_t>(call->node);
    if (i > 0 && i + 1 < before.size()) {
      std::vector<Vec3> chain{before[i - 1]};
      chain.insert(chain.end(), inserted.begin(), inserted.end());
      chain.push_back(before[i + 1]);
      drawPolyline("subDivide chain", chain, kSubDivide, last && call->accepted ? 1.4 : 0.9);
    }
    if (!inserted.empty()) {
      layers.addPoints("subDivide inserted", inserted, 1.5).color(kSubDivide);
      entries.push_back({"this subDivide: inserted points, chain", kSubDivide});
    }
    stepLine += " (call " + std::to_string(done) + " of " + std::to_string(call->calls) +
                ", depth " + std::to_string(current->depth) +
                "): " + std::to_string(inserted.size()) + " point" +
                (inserted.size() == 1 ? "" : "s");
    if (last) stepLine += call->accepted ? ", accepted" : ", rejected (regular smoothing)";
  }
  // The selected occlusion map, on its disk: the current step's node's, else the most
  // informative one (cut by a frustum, partly visible).
  int m = selectedMap;
  if (m < 0 || m >= static_cast<int>(rec.maps.size())) {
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
        if (rec.maps[k].owner == current->owner) m = static_cast<int>(k);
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
  for (int j = 0; j < om.texels(); ++j)
    for (int i = 0; i < om.texels(); ++i) {
      const TexelState st = om.state(i, j);
      if (st == TexelState::Outside) continue;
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
    entries.push_back({"frustum cut of the map's disk (conic)", kConic});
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
    constexpr double kInset = 170.0, kX0 = 12.0, kY0 = 40.0;
    const double cell = kInset / om.texels();
    ColoredQuads texels;
    auto toPanel = [&](const Vec3& p, double& x, double& y) {
      const MapPoint mp = om.toMap(p);
      x = kX0 + (mp.u + disk.radius) / (2.0 * disk.radius) * kInset;
      y = kY0 + (mp.v + disk.radius) / (2.0 * disk.radius) * kInset;
    };
    texels.add(kX0 - 3, kY0 - 3, kInset + 6, kInset + 6, rgb(0x15171B));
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
    for (int k = 0; k < n; ++k) {
      const auto& st = rec.steps[static_cast<std::size_t>(k)];
      if (st.owner != owner) continue;
      const double size = k + 1 == n ? 9.0 : 5.0;
      if (st.kind == Kind::Move || st.kind == Kind::Reject) {
        marker(st.candidate, size, kEnds);
        if (st.kind == Kind::Move) marker(st.after, size, palette::kHighlight);
      } else if (st.kind == Kind::SubDivide && st.depth == 1) {
        marker(st.before, size, kSubDivide);  // the midpoint, projected
        marker(st.after, size, palette::kHighlight);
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
    insetTitle->SetPosition(kX0, kY0 + kInset + 6);
    styleText(insetTitle->GetTextProperty(), 13, palette::kText, true);
    props.push_back(insetTitle);
    // The panel's legend.
    struct Row {
      int swatch;  // 0 texel, 1 line, 2 marker
      Color color;
      const char* text;
    };
    const Row rows[] = {{0, kTexelVisible, "visible texel"},
                        {0, kTexelStatic, "blocked by geometry"},
                        {0, kTexelFrustum, "in a frustum"},
                        {1, kConic, "frustum cut (conic)"},
                        {2, kEnds, "candidate"},
                        {2, palette::kHighlight, "chosen point"},
                        {2, kSubDivide, "subDivide midpoint"}};
    constexpr double kRowH = 16.0, kLx = kX0 + kInset + 10.0, kLw = 162.0;
    const double top = kY0 + kInset + 3.0;
    const double bottom = top - kRowH * std::size(rows) - 8.0;
    ColoredQuads legendQuads;
    legendQuads.add(kLx, bottom, kLw, top - bottom, rgb(0x15171B));
    for (std::size_t r = 0; r < std::size(rows); ++r) {
      const double y = top - 4.0 - kRowH * (static_cast<double>(r) + 1.0) + 3.0;
      const Row& row = rows[r];
      if (row.swatch == 0) {
        legendQuads.add(kLx + 6, y, 12, 10, row.color);
      } else if (row.swatch == 1) {
        legendQuads.add(kLx + 5, y + 3, 14, 4, rgb(0x101010));
        legendQuads.add(kLx + 5, y + 4, 14, 2, row.color);
      } else {
        legendQuads.add(kLx + 7, y + 1, 9, 9, rgb(0x101010));
        legendQuads.add(kLx + 8, y + 2, 7, 7, row.color);
      }
      vtkNew<vtkTextActor> t;
      t->SetInput(row.text);
      t->SetPosition(kLx + 26, y - 1);
      styleText(t->GetTextProperty(), 12, palette::kText, false);
      t->GetTextProperty()->SetShadow(false);
      props.push_back(t);
    }
    props.insert(props.begin() + 4, actor2D(legendQuads.polyData(), true, 1.0, kEnds));
    layers.addProps("occlusion map inset", std::move(props));
  }
  entries.push_back({"occlusion map on its disk (panel: face-on)", kTexelVisible});
  captionLine = "occlusion map of portal " +
                std::to_string(rec.maps[static_cast<std::size_t>(m)].portal) + ": " +
                std::to_string(om.visibleCount()) + " of " + std::to_string(om.usedCount()) +
                " texels visible, " + std::to_string(om.frustumCount()) + " in frusta, " +
                std::to_string(cuts.size()) + " conic cut" + (cuts.size() == 1 ? "" : "s");
}

void PlanView::Impl::drawCamera() {
  const auto& frames = plan->cameraFrames();
  const bool flight = !plan->flightFrames.empty();
  cameraView->SetDraw(!frames.empty());
  drawPolyline("smoothed path", plan->smoothed.points, kClosed, 0.8);
  entries.push_back({"smoothed path", kClosed});
  if (frames.empty()) {
    stepLine = "no frames";
    return;
  }
  std::vector<Vec3> traj;
  for (const auto& f : frames)
    traj.push_back(f.position);
  drawPolyline("trajectory", traj, kTrajectory, 1.4);
  const auto& f = frames[static_cast<std::size_t>(std::clamp(step, 0, lastStep()))];
  const Vec3 cam[1] = {f.position};
  layers.addPoints("camera", cam, 2.0).color(palette::kHighlight);
  const Vec3 dir = f.lookAt - f.position;
  const double len = std::min(length(dir), scale() * 25.0);
  const Vec3 tip = length(dir) > 0.0 ? f.position + dir * (len / length(dir)) : f.position;
  const Vec3 view[2] = {f.position, tip};
  layers.addSegments("view direction", view, 2.0).color(palette::kHighlight);
  const Vec3 sight[2] = {tip, f.lookAt};
  layers.addSegments("line of sight", sight, 0.5).color(kFocusMark);
  entries.push_back({"camera trajectory", kTrajectory});
  entries.push_back({"camera, view direction", palette::kHighlight});
  timelineOn = true;
  entries.push_back({"timeline: focus visible", kTimelineSeen});
  entries.push_back({"timeline: focus hidden", kTimelineHidden});
  stepLine = "frame " + std::to_string(step) + " of " + std::to_string(frames.size() - 1) +
             ": t = " + fixed(f.t) + " s";
  if (flight) {
    // The moving obstacles where they are at the frame's time.
    const std::vector<Ball> now = obstaclesAt(plan->obstacles, f.t);
    for (std::size_t k = 0; k < now.size(); ++k)
      layers.addBall("obstacle " + std::to_string(k) + " at t", now[k], 32)
          .color(palette::kHit)
          .opacity(0.7);
    entries.push_back({"obstacles at this frame's time", palette::kHit});
    stepLine += "  (flight: " + counted(plan->flightReplans, "replan", "replans") + ", " +
                std::to_string(plan->flightFailedReplans) + " failed)";
  }
  // The second view: every 3D actor of the scene seen from the frame's camera.
  cameraView->RemoveAllViewProps();
  // (GetViewProps, not GetActors: that one updates billboard labels, which needs a window.)
  // The camera's own marks (its point, view line, trajectory) would sit in its eye.
  std::vector<vtkProp*> own;
  for (const char* n : {"camera", "view direction", "line of sight", "trajectory", "smoothed path"})
    if (Layer* l = layers.find(n))
      for (const auto& p : l->props())
        own.push_back(p.Get());
  vtkPropCollection* props = base.renderer()->GetViewProps();
  props->InitTraversal();
  for (vtkProp* p = props->GetNextProp(); p != nullptr; p = props->GetNextProp())
    if (auto* a = vtkActor::SafeDownCast(p);
        a != nullptr && a->GetVisibility() && std::find(own.begin(), own.end(), p) == own.end())
      cameraView->AddActor(a);
  const std::size_t fi = static_cast<std::size_t>(std::clamp(step, 0, lastStep()));
  const bool seen = fi < plan->frameFocusVisible.size() && plan->frameFocusVisible[fi] != 0;
  insetText->SetInput(seen ? "camera view: focus visible" : "camera view: focus hidden");
  const Color c = seen ? kFree : kBlocked;
  insetText->GetTextProperty()->SetColor(c.r, c.g, c.b);
  cameraView->AddViewProp(insetText);
  cameraView->AddViewProp(insetFrame);
  vtkCamera* eye = cameraView->GetActiveCamera();
  eye->SetPosition(f.position.x, f.position.y, f.position.z);
  eye->SetFocalPoint(f.lookAt.x, f.lookAt.y, f.lookAt.z);
  eye->SetViewUp(0.0, 1.0, 0.0);
  eye->SetViewAngle(60.0);
  const double far = map() ? distance(map()->domain.lo, map()->domain.hi) * 2.0 : 100.0;
  eye->SetClippingRange(std::max(plan->query.cameraRadius * 0.5, 0.02), far);
  captionLine = std::string("focus ") + (seen ? "visible" : "hidden") +
                " from the camera at frame " + std::to_string(fi);
}

void PlanView::Impl::updateTexts() {
  vtkTextActor* texts[4] = {title.Get(), stepLabel.Get(), counts.Get(), caption.Get()};
  for (vtkTextActor* t : texts)
    t->SetVisibility(shown);
  legend->SetVisibility(shown && !entries.empty());
  for (vtkProp* p :
       {static_cast<vtkProp*>(timeline.Get()), static_cast<vtkProp*>(timelineTitle.Get()),
        static_cast<vtkProp*>(timelineTime.Get())})
    p->SetVisibility(shown && timelineOn);
  compareFrame->SetVisibility(shown && !compareLabel.empty());
  if (!shown) {
    colorBar->SetVisibility(false);
    return;
  }
  std::string sceneName = base.titleText();
  if (auto c = sceneName.find(':'); c != std::string::npos) sceneName = sceneName.substr(0, c);
  std::string t = sceneName + ": " + stageName(stage);
  if (plan && !compareLabel.empty()) {
    // Compare mode: the plan's label and parameters first, in the label's colour.
    t = compareLabel + ": " + planLabel(*plan) + "   (" + t + ", rc " +
        fixed(plan->query.cameraRadius) + ")";
  } else if (plan) {
    t += "  (" + std::string(name(plan->query.strategy)) + ", alpha " +
         fixed(plan->query.alpha, 1) + ", rc " + fixed(plan->query.cameraRadius) + ")";
  }
  const Color tc = compareLabel.empty() ? palette::kText : compareColor;
  title->GetTextProperty()->SetColor(tc.r, tc.g, tc.b);
  compareFrame->GetProperty()->SetColor(compareColor.r, compareColor.g, compareColor.b);
  title->SetInput(t.c_str());
  stepLabel->SetInput(stepLine.c_str());
  counts->SetInput((refineLine.empty() ? countsLine : countsLine + "\n" + refineLine).c_str());
  caption->SetInput(captionLine.c_str());
  vtkNew<vtkPlaneSource> square;
  square->Update();
  legend->SetNumberOfEntries(static_cast<int>(entries.size()));
  std::size_t chars = 8;
  for (int i = 0; i < static_cast<int>(entries.size()); ++i) {
    double c[3] = {entries[i].color.r, entries[i].color.g, entries[i].color.b};
    legend->SetEntry(i, square->GetOutput(), entries[i].text.c_str(), c);
    chars = std::max(chars, entries[i].text.size());
  }
  legendChars = chars;
}

void PlanView::Impl::layout() {
  vtkRenderer* ren = base.renderer();
  const double k = view_text::textScale(ren);
  const int* size = ren->GetSize();
  const double w = std::max(size[0], 1), h = std::max(size[1], 1);
  auto fit = [k](vtkTextProperty* tp, int designed) { view_text::fitFont(tp, designed, k); };
  fit(title->GetTextProperty(), 17);
  fit(stepLabel->GetTextProperty(), 15);
  fit(counts->GetTextProperty(), 14);
  fit(caption->GetTextProperty(), 14);
  fit(legend->GetEntryTextProperty(), 14);
  fit(colorBar->GetTitleTextProperty(), 14);
  fit(colorBar->GetLabelTextProperty(), 13);
  const double margin = 8.0 * k;
  const double lineH[3] = {24.0 * k, 22.0 * k, 21.0 * k};
  double y = h - margin;
  vtkTextActor* lines[3] = {title.Get(), stepLabel.Get(), counts.Get()};
  for (int i = 0; i < 3; ++i) {
    lines[i]->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
    lines[i]->GetPositionCoordinate()->SetValue(margin, y);
    y -= lineH[i];
  }
  caption->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  caption->GetPositionCoordinate()->SetValue(margin,
                                             (cameraView->GetDraw() ? 0.34 * h : 0.0) + margin);
  // The legend at the right below the text block, the colour bar below it.
  const double entriesN = static_cast<double>(legend->GetNumberOfEntries());
  const double lw = std::min((6.6 * static_cast<double>(legendChars) + 30.0) * k, 0.5 * w);
  const double lh = (19.0 * entriesN + 8.0) * k;
  const double top = y - margin;
  legend->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
  legend->GetPositionCoordinate()->SetValue((w - lw - margin) / w, (top - lh) / h);
  legend->GetPosition2Coordinate()->SetValue(lw / w, lh / h);
  const double bw = 120.0 * k;
  const double barTop = top - lh - margin;
  const double bh = std::clamp(barTop - 0.18 * h, 60.0 * k, 260.0 * k);
  colorBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  colorBar->GetPositionCoordinate()->SetValue((w - bw - margin) / w, (barTop - bh) / h);
  colorBar->SetWidth(bw / w);
  colorBar->SetHeight(bh / h);
  if (shown && timelineOn && plan && !plan->cameraFrames().empty())
    layoutTimeline(w, k, margin);
  else
    std::fill(std::begin(timelineRect), std::end(timelineRect), 0.0);
}

void PlanView::Impl::rebuild() {
  cameraView->SetDraw(false);
  cameraView->RemoveAllViewProps();
  timelineOn = false;
  layers.clear();
  entries.clear();
  stepLine.clear();
  countsLine.clear();
  refineLine.clear();
  captionLine.clear();
  colorBar->SetVisibility(false);
  if (!shown) {
    updateTexts();
    return;
  }
  layers.setGlyphScale(scale());
  if (plan)
    drawQuery(plan->query);
  else if (preview)
    drawQuery(*preview);
  if (plan && map() != nullptr) {
    const PlanResult& r = plan->result;
    if (r.status == PlanResult::Status::Ok || stage == PlanStage::Search ||
        stage == PlanStage::Obstacles) {
      switch (stage) {
        case PlanStage::Search:
          drawSearch();
          break;
        case PlanStage::Obstacles:
          drawObstacles();
          break;
        case PlanStage::Cones:
          drawCones();
          break;
        case PlanStage::Smoothing:
          drawSmoothing();
          break;
        case PlanStage::Camera:
          drawCamera();
          break;
      }
    }
    if (r.status == PlanResult::Status::Ok) {
      const PathMetrics& m = plan->smoothedMetrics;
      countsLine = "length " + fixed(m.length) + " m   visibility " + fixed(m.visibility * 100, 0) +
                   " %   expanded " + std::to_string(r.expanded) + "   edges " +
                   std::to_string(r.edgesTested) + " tested, " + std::to_string(r.edgesBlocked) +
                   " blocked";
      // The heuristic's refinement (planner.h, Heuristic), when the search ran that long.
      if (r.staticSettled > 0)
        refineLine = "heuristic refined at expansion " +
                     std::to_string(plan->query.staticRefineAfter) +
                     ": exact static cost to the goal (" + std::to_string(r.staticSettled) +
                     " portals settled)";
    } else {
      countsLine = "no path: " + r.reason;
    }
  } else if (!plan) {
    stepLine = preview ? "planning..." : "no plan: set a query and press Plan";
  }
  updateTexts();
}

PlanView::PlanView(RoadmapView& base) : impl_(std::make_unique<Impl>(base)) {
  impl_->setup();
}

PlanView::~PlanView() {
  impl_->layers.clear();
  vtkRenderer* ren = impl_->base.renderer();
  ren->RemoveObserver(impl_->startTag);
  for (vtkProp* p :
       {static_cast<vtkProp*>(impl_->title.Get()), static_cast<vtkProp*>(impl_->stepLabel.Get()),
        static_cast<vtkProp*>(impl_->counts.Get()), static_cast<vtkProp*>(impl_->caption.Get()),
        static_cast<vtkProp*>(impl_->legend.Get()), static_cast<vtkProp*>(impl_->colorBar.Get()),
        static_cast<vtkProp*>(impl_->timeline.Get()),
        static_cast<vtkProp*>(impl_->timelineTitle.Get()),
        static_cast<vtkProp*>(impl_->timelineTime.Get()),
        static_cast<vtkProp*>(impl_->compareFrame.Get())})
    ren->RemoveViewProp(p);
}

void PlanView::setPlan(std::shared_ptr<const PlanRecords> plan) {
  impl_->plan = std::move(plan);
  impl_->selectedEdge = -1;  // indices of the previous plan's records
  impl_->selectedMap = -1;
  if (impl_->plan) impl_->preview.reset();
  impl_->step = std::clamp(impl_->step, 0, impl_->lastStep());
  impl_->rebuild();
}

const PlanRecords* PlanView::plan() const {
  return impl_->plan.get();
}

void PlanView::setQueryPreview(const Query& q) {
  impl_->preview = q;
  impl_->plan.reset();
  impl_->rebuild();
}

void PlanView::setShown(bool on) {
  if (impl_->shown == on) return;
  impl_->shown = on;
  for (const char* l : {roadmap_layer::kText, roadmap_layer::kLegend, roadmap_layer::kColorBar})
    impl_->base.setLayerVisible(l, !on);
  impl_->rebuild();
}

bool PlanView::shown() const {
  return impl_->shown;
}

void PlanView::setStage(PlanStage s) {
  if (s != impl_->stage) {
    impl_->stageStep[impl_->stage] = impl_->step;
    const auto it = impl_->stageStep.find(s);
    impl_->stage = s;
    impl_->step = it != impl_->stageStep.end() ? it->second : impl_->lastStep();
  }
  impl_->step = std::clamp(impl_->step, 0, impl_->lastStep());
  impl_->rebuild();
}

PlanStage PlanView::stage() const {
  return impl_->stage;
}
int PlanView::lastStep() const {
  return impl_->lastStep();
}
int PlanView::step() const {
  return impl_->step;
}

void PlanView::setStep(int step) {
  impl_->step = std::clamp(step, 0, impl_->lastStep());
  impl_->rebuild();
}

void PlanView::setSelectedEdge(int edgeTest) {
  impl_->selectedEdge = edgeTest;
  impl_->rebuild();
}

void PlanView::setSelectedMap(int map) {
  impl_->selectedMap = map;
  impl_->rebuild();
}

void PlanView::attachCameraView(vtkRenderWindow* window) {
  if (!window->HasRenderer(impl_->cameraView)) window->AddRenderer(impl_->cameraView);
}

void PlanView::detachCameraView(vtkRenderWindow* window) {
  if (window->HasRenderer(impl_->cameraView)) window->RemoveRenderer(impl_->cameraView);
}

int PlanView::timelineFrameAt(double x, double y) const {
  const Impl& i = *impl_;
  const double* r = i.timelineRect;
  if (!i.shown || !i.plan || i.stage != PlanStage::Camera || !i.timelineOn || r[2] <= r[0])
    return -1;
  constexpr double kSlack = 6.0;  // pixels above and below the strip still seek
  if (x < r[0] - 2.0 || x > r[2] + 2.0 || y < r[1] - kSlack || y > r[3] + kSlack) return -1;
  const auto& frames = i.plan->cameraFrames();
  const double t0 = frames.front().t, t1 = i.timelineEnd();
  const double t = t0 + (t1 - t0) * std::clamp((x - r[0]) / (r[2] - r[0]), 0.0, 1.0);
  // The frame whose cell [t_k, t_k+1) holds t.
  const auto it = std::upper_bound(frames.begin(), frames.end(), t,
                                   [](double v, const CameraFrame& f) { return v < f.t; });
  const int k = static_cast<int>(it - frames.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(frames.size()) - 1);
}

void PlanView::setCompareLabel(const std::string& label, const Color& color) {
  impl_->compareLabel = label;
  impl_->compareColor = color;
  impl_->rebuild();
}

const std::string& PlanView::compareLabel() const {
  return impl_->compareLabel;
}

int PlanView::pickEdgeTest(double x, double y) const {
  const Impl& i = *impl_;
  vtkRenderer* ren = i.base.renderer();
  if (!i.plan || i.stage != PlanStage::Obstacles || i.map() == nullptr ||
      ren->GetRenderWindow() == nullptr)
    return -1;
  auto project = [ren](const Vec3& p, double& px, double& py) {
    ren->SetWorldPoint(p.x, p.y, p.z, 1.0);
    ren->WorldToDisplay();
    const double* d = ren->GetDisplayPoint();
    px = d[0];
    py = d[1];
  };
  constexpr double kPixels = 6.0;
  double best = kPixels;
  int found = -1;
  const auto& tests = i.plan->search.edgeTests;
  const int n = std::clamp(i.step, 0, static_cast<int>(tests.size()));
  for (int k = 0; k < n; ++k) {
    const auto& t = tests[static_cast<std::size_t>(k)];
    double ax, ay, bx, by;
    project(searchNodePoint(*i.map(), *i.plan, t.from), ax, ay);
    project(searchNodePoint(*i.map(), *i.plan, t.to), bx, by);
    const double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
    const double u = l2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / l2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(ax + u * dx - x, ay + u * dy - y);
    // Ties (shared end points): the later test, as drawn on top.
    if (d <= best) {
      best = d;
      found = k;
    }
  }
  return found;
}

int PlanView::shownEdgeTest() const {
  const Impl& i = *impl_;
  if (!i.plan || i.stage != PlanStage::Obstacles) return -1;
  const int n = static_cast<int>(i.plan->search.edgeTests.size());
  if (i.selectedEdge >= 0 && i.selectedEdge < n) return i.selectedEdge;
  return std::min(i.step, n) - 1;
}

std::optional<Ball> PlanView::shownEdgeExtent() const {
  const int k = shownEdgeTest();
  if (k < 0 || impl_->map() == nullptr) return std::nullopt;
  const auto c = edgeTestCase(*impl_->map(), *impl_->plan, k);
  if (!c) return std::nullopt;
  // Bounding box of the end pieces and the ball.
  Vec3 lo = c->ball.center - Vec3{c->ball.radius, c->ball.radius, c->ball.radius};
  Vec3 hi = c->ball.center + Vec3{c->ball.radius, c->ball.radius, c->ball.radius};
  auto grow = [&](const Vec3& p, double r) {
    lo = Vec3{std::min(lo.x, p.x - r), std::min(lo.y, p.y - r), std::min(lo.z, p.z - r)};
    hi = Vec3{std::max(hi.x, p.x + r), std::max(hi.y, p.y + r), std::max(hi.z, p.z + r)};
  };
  grow(c->kind == CaseKind::CircleCircle ? c->diskA.center : c->pointA,
       c->kind == CaseKind::CircleCircle ? c->diskA.radius : 0.0);
  grow(c->kind == CaseKind::PointPoint ? c->pointB : c->diskB.center,
       c->kind == CaseKind::PointPoint ? 0.0 : c->diskB.radius);
  return Ball{(lo + hi) * 0.5, 0.5 * distance(lo, hi)};
}

std::string PlanView::titleText() const {
  return impl_->title->GetInput() ? impl_->title->GetInput() : "";
}
std::string PlanView::stepText() const {
  return impl_->stepLine;
}
std::string PlanView::countsText() const {
  return impl_->refineLine.empty() ? impl_->countsLine
                                   : impl_->countsLine + "   " + impl_->refineLine;
}

}  // namespace vtp
