// The free functions of plan_view.h over PlanRecords: stage names, search node points,
// labels and compare mode's rows.
#include <cmath>

#include "../view_text.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/widgets/plan_view.h"

namespace vtp {

using view_text::fixed;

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

std::string planLabel(const PlanRecords& r) {
  return std::string(name(r.query.strategy)) + ", alpha " + fixed(r.query.alpha, 1);
}

std::vector<ComparisonRow> comparisonRows(const PlanRecords& a, const PlanRecords& b,
                                          bool timings) {
  std::vector<ComparisonRow> rows;
  auto ok = [](const PlanRecords& r) { return r.result.status == PlanResult::Status::Ok; };
  // The path's metrics need a path; the search's counts are there either way (a plan
  // without a path still says how far its search went).
  auto cell = [&](const PlanRecords& r, double v, int digits, bool search = false) {
    if (!ok(r) && !search) return std::string("no path");
    if (std::isinf(v)) return std::string("none");
    return fixed(v, digits);
  };
  auto row = [&](const char* n, double va, double vb, int digits, double scale = 1.0,
                 bool search = false) {
    rows.push_back({n, cell(a, va * scale, digits, search), cell(b, vb * scale, digits, search)});
  };
  const PathMetrics& ma = a.smoothedMetrics;
  const PathMetrics& mb = b.smoothedMetrics;
  // In the scene's unit ("m" when it is 1): both plans are of one scene.
  const std::string u = lengthUnitName(a.lengthUnit), per = perLengthUnitName(a.lengthUnit);
  const int d2 = lengthDecimals(2, a.lengthUnit), d3 = lengthDecimals(3, a.lengthUnit);
  row(("length (" + u + ")").c_str(), ma.length, mb.length, d2);
  row("visibility (%)", ma.visibility, mb.visibility, 1, 100.0);
  row(("clearance static (" + u + ")").c_str(), ma.clearanceStatic, mb.clearanceStatic, d3);
  row(("clearance obstacles (" + u + ")").c_str(), ma.clearanceObstacles, mb.clearanceObstacles,
      d3);
  row(("smoothness (rad/" + per + ")").c_str(), ma.smoothness, mb.smoothness, 3);
  row("expanded", static_cast<double>(a.result.expanded), static_cast<double>(b.result.expanded), 0,
      1.0, true);
  row("edges tested", static_cast<double>(a.result.edgesTested),
      static_cast<double>(b.result.edgesTested), 0, 1.0, true);
  row("edges blocked", static_cast<double>(a.result.edgesBlocked),
      static_cast<double>(b.result.edgesBlocked), 0, 1.0, true);
  if (timings) row("search (ms)", a.result.searchMs, b.result.searchMs, 2, 1.0, true);
  return rows;
}

}  // namespace vtp
