// One step of PlanView drawn from scratch (rebuild): the query's markers (focus, start,
// goal, obstacles with their camera-radius shells), then the current stage's layer, then the
// counts line.
#include <algorithm>

#include "../view_text.h"
#include "plan_view_impl.h"
#include "vtp/roadmap/scene_scale.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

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
  // And a cross through it along the three axes: a shape of its own, since its colour is
  // also CCC region 4's and component 4's (the picture review).
  const double arm = 2.6 * layers.glyphScale();
  const Vec3 cross[6] = {q.focus - Vec3{arm, 0, 0}, q.focus + Vec3{arm, 0, 0},
                         q.focus - Vec3{0, arm, 0}, q.focus + Vec3{0, arm, 0},
                         q.focus - Vec3{0, 0, arm}, q.focus + Vec3{0, 0, arm}};
  layers.addSegments("focus cross", cross, 2.0).color(kFocusMark);
  layers.addLabel("focus label", q.focus, "  focus", kFocusMark);
  const Vec3 ends[2] = {q.start, q.goal};
  layers.addPoints("start and goal", ends, 1.8).color(kEnds);
  layers.addLabel("start label", q.start, "  start", kEnds);
  layers.addLabel("goal label", q.goal, "  goal", kEnds);
  const bool apart = q.obstacles.size() <= kObstaclesDrawnApart;
  if (!apart) {
    std::vector<Ball> inflated;
    for (const Ball& b : q.obstacles)
      inflated.push_back({b.center, b.radius + q.cameraRadius});
    layers.addBalls("obstacles", q.obstacles).color(palette::kBall).specular(0.3);
    layers.addBalls("obstacles inflated", inflated).color(palette::kBall).opacity(0.15);
  }
  for (std::size_t k = 0; k < q.obstacles.size() && k < kObstaclesDrawnApart; ++k) {
    const Ball& b = q.obstacles[k];
    const std::string n = "obstacle " + std::to_string(k);
    if (apart) {
      layers.addBall(n, b, 32).color(palette::kBall).specular(0.3);
      layers.addBall(n + " inflated", Ball{b.center, b.radius + q.cameraRadius}, 32)
          .color(palette::kBall)
          .opacity(0.15);
    }
    std::string name = "O";  // (appended: GCC 12 warns of a false -Wrestrict for "O" + ...)
    name += std::to_string(k);
    layers.addLabel(n + " label", b.center + Vec3{0.0, b.radius + q.cameraRadius, 0.0}, name,
                    palette::kHit);
  }
  entries.push_back({"focus (cross)", kFocusMark});
  entries.push_back({"start, goal", kEnds});
  if (apart && !q.obstacles.empty())
    entries.push_back({"obstacles (shell: + camera radius)", palette::kBall});
  else if (!apart)
    entries.push_back({std::to_string(q.obstacles.size()) + " obstacles (shell: + camera " +
                           "radius), O0 to O" + std::to_string(kObstaclesDrawnApart - 1) +
                           " labelled",
                       palette::kBall});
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
  overlay.colorBar->SetVisibility(false);
  occlusionPanel = {};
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
      // What each number measures is named: the stages draw the coarse path, the smoothed
      // one or the camera's flight, and the counts line said "length" of the smoothed path
      // beside a coarse path drawn.
      const auto pct = [](double v) { return fixed(v * 100, 0) + " % visible"; };
      const std::string units = std::string(" ") + lengthUnitName(plan->lengthUnit);
      const int digits = lengthDecimals(2, plan->lengthUnit);
      const PathMetrics& c = plan->coarseMetrics;
      const PathMetrics& m = plan->smoothedMetrics;
      if (stage == PlanStage::Camera && plan->flightMetrics) {
        const PathMetrics& f = *plan->flightMetrics;
        std::size_t seen = 0;
        for (const std::uint8_t v : plan->frameFocusVisible)
          seen += v;
        const double frames =
            static_cast<double>(std::max<std::size_t>(1, plan->frameFocusVisible.size()));
        // Of the length and of the time: a slow stretch in view counts more frames.
        countsLine = "flight " + fixed(f.length, digits) + units + ", " +
                     fixed(f.visibility * 100, 0) + " % visible by length, " +
                     fixed(100.0 * static_cast<double>(seen) / frames, 0) + " % by time   " +
                     std::to_string(plan->flightReplans) + " replans: expanded " +
                     std::to_string(plan->flightExpanded) + ", edges " +
                     std::to_string(plan->flightEdgesTested) + " tested, " +
                     std::to_string(plan->flightEdgesBlocked) + " blocked";
      } else {
        countsLine = "coarse " + fixed(c.length, digits) + units + ", " + pct(c.visibility) +
                     "   smoothed " + fixed(m.length, digits) + units + ", " + pct(m.visibility) +
                     "   expanded " + std::to_string(r.expanded) + "   edges " +
                     std::to_string(r.edgesTested) + " tested, " + std::to_string(r.edgesBlocked) +
                     " blocked";
      }
      // The heuristic's refinement (planner.h, Heuristic), when the search ran that long.
      const bool flightShown = stage == PlanStage::Camera && plan->flightMetrics.has_value();
      if (r.staticSettled > 0 && !flightShown)
        refineLine = "heuristic refined after expansion " +
                     std::to_string(refinementStart(plan->query.staticRefineAfter)) +
                     " by a static A* from the goal: " +
                     counted(plan->search.settledByRefinement.size(), "portal", "portals") +
                     " settled in " + std::to_string(r.staticSettled) +
                     " steps";  // (a portal whose cost drops is processed again)
    } else {
      countsLine = "no path: " + r.reason;
    }
    // What vtp plan notes of the focus, said here too (a drag had taken it below the floor
    // with nothing said: a new user's trial).
    std::string note;
    const Vec3& focus = plan->query.focus;
    if (map() != nullptr && !map()->domain.empty() && !map()->domain.contains(focus))
      note =
          "note: the focus is outside the roadmap's domain; the camera looks at it from "
          "inside the domain";
    for (std::size_t k = 0; k < plan->query.obstacles.size() && note.empty(); ++k)
      if (contains(plan->query.obstacles[k], focus))
        note = "note: O" + std::to_string(k) +
               " holds the focus: a ball holding the focus casts no shadow (SPEC 3)";
    if (!note.empty()) refineLine = refineLine.empty() ? note : refineLine + "\n" + note;
  } else if (!plan) {
    // Without a roadmap nothing plans: said, not "planning..." for ever (a new user's trial).
    stepLine = map() == nullptr ? "no roadmap: build one (Roadmap dock, Ctrl+B) or open one to "
                                  "plan the query"
               : preview        ? "planning..."
                                : "no plan: set a query and press Plan";
  }
  updateTexts();
}

}  // namespace vtp
