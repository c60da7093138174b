// The Explain texts of the plan stages (explain.h): search, obstacles, cones, smoothing,
// camera.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include "explain_text.h"
#include "refusal_text.h"
#include "view_text.h"
#include "vtp/geometry/segment.h"
#include "vtp/planning/path.h"
#include "vtp/planning/search_replay.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/smoothing/smoothing_replay.h"
#include "vtp/widgets/explain.h"

namespace vtp {
using namespace explain_text;

namespace {
Explanation explainPlanStepOf(const Roadmap& map, const PlanRecords& plan, PlanStage stage,
                              int step, int edgeTest);
}  // namespace

Explanation explainPlanStep(const Roadmap& map, const PlanRecords& plan, PlanStage stage, int step,
                            int edgeTest) {
  Explanation e = explainPlanStepOf(map, plan, stage, step, edgeTest);
  // A query without a path says so first, whatever the stage: its steps end early (or
  // there are none) for that reason, as the view's overlay says.
  if (plan.result.status != PlanResult::Status::Ok) {
    const std::string why =
        "This query has no path: " +
        (plan.result.reason.empty() ? std::string("the search found none") : plan.result.reason) +
        ".";
    e.text = e.text.empty() ? why : why + "\n\n" + e.text;
  }
  return e;
}

namespace {
Explanation explainPlanStepOf(const Roadmap& map, const PlanRecords& plan, PlanStage stage,
                              int step, int edgeTest) {
  const std::string u = lengthUnitName(plan.lengthUnit);  // "m" in a metre scene
  const LengthShift shift(plan.lengthUnit);
  Explanation e;
  const Query& q = plan.query;
  switch (stage) {
    case PlanStage::Search: {
      e.source = "thesis 3.1 (search) and 4 (shadows)";
      const auto& ex = plan.search.expansions;
      if (step <= 0 || step > static_cast<int>(ex.size())) {
        e.title = "Search: before the first expansion";
        e.text =
            "A* starts from the start point, attached to the portals of its sphere. Each "
            "step expands the open node with the smallest f = g + h.";
        return e;
      }
      const auto& x = ex[static_cast<std::size_t>(step - 1)];
      const SearchState before = searchStateAt(plan.search, map.portals.size(), step - 1);
      e.title = "Search, step " + std::to_string(step) + ": expanded " + nodeName(plan, x.node);
      if (step == 1)
        e.text = "The search begins at the start, f = g + h = " + len(x.f) + ".\n\n";
      else
        e.text = "Of the " + view_text::counted(before.open.size(), "node", "nodes") +
                 " open before this step, " + nodeName(plan, x.node) +
                 " had the smallest f = g + h = " + len(x.f) + ", so A* expanded it.\n\n";
      e.text += "g = " + len(x.g) + ": the cost of the best path found to it";
      if (x.parent != kNoIndex) e.text += ", reached from " + nodeName(plan, x.parent);
      e.text +=
          ". Each edge costs its length times (1 + alpha (1 - v)) (alpha = " + num(q.alpha, 1) +
          "), v its sphere's visibility of the focus's sphere times the share of the edge "
          "outside obstacles' shadows.\n\nh = " +
          len(x.f - x.g) + ": the " + std::string(name(q.heuristic)) +
          " heuristic's estimate of the cost still to the goal; it never exceeds the true "
          "cost, so the path is optimal when the goal is expanded.";
      if (q.heuristic == Heuristic::Visibility) {
        e.text +=
            " It is the largest of three lower bounds: the straight-line distance to the goal; "
            "graph distances measured from a few landmark portals (by the triangle "
            "inequality); and, where the focus is poorly visible, the extra cost alpha (1 - v) "
            "of the length that must pass there.";
        const SearchRecord& r = plan.search;
        const bool refined = !r.settledByRefinement.empty() || r.refinedAfter > 0;
        if (refined && static_cast<std::uint64_t>(step) > r.refinedAfter) {
          // The refinement ran before this step: is this node's h its exact static cost?
          const auto settled =
              std::find_if(r.settledByRefinement.begin(), r.settledByRefinement.end(),
                           [&](const SearchRecord::Settled& t) { return t.portal == x.node; });
          e.text += " After expansion " + std::to_string(r.refinedAfter) +
                    " the search refined it: an A* from the goal towards the start over the "
                    "static costs (no obstacles, no shadows, which only raise costs) gave " +
                    view_text::counted(r.settledByRefinement.size(), "portal", "portals") +
                    " their exact static cost to the goal (the pale green points).";
          if (settled != r.settledByRefinement.end())
            e.text +=
                " This node is one of them: its h is that exact cost, " + len(settled->cost) + ".";
          else if (x.node != r.goalNode)
            e.text +=
                " This node is not one of them: its h is the larger of the bound above "
                "and what the refinement proved (its cost to the goal is at least the "
                "refinement's last key minus the bound towards the start).";
        } else if (refined) {
          e.text += " After expansion " + std::to_string(r.refinedAfter) +
                    " the search refines it with the exact static cost to the goal, computed "
                    "by an A* from the goal towards the start (no obstacles, no shadows).";
        }
      }
      if (x.node == plan.search.goalNode)
        e.text += "\n\nThe goal is expanded: the search ends, with cost " + len(x.g) + ".";
      return e;
    }
    case PlanStage::Obstacles: {
      e.source = "thesis 3.1 and 3.4";
      const auto& tests = plan.search.edgeTests;
      if (edgeTest < 0 || edgeTest >= static_cast<int>(tests.size())) {
        e.title = "Obstacles: no edge test shown";
        e.text = q.obstacles.empty()
                     ? "The query has no obstacles: every edge the search reaches is still "
                       "tested, and every test is free. Step forward to see them one by one."
                     : "Step forward to see the edge tests one by one.";
        return e;
      }
      const auto& t = tests[static_cast<std::size_t>(edgeTest)];
      e.title = "Edge test " + std::to_string(edgeTest + 1) + ": " + nodeName(plan, t.from) +
                " to " + nodeName(plan, t.to);
      // An edge from the start or to the goal joins a point and a portal (a cone, thesis
      // 3.3); start to goal directly, two points (a segment, thesis 3.2).
      const bool fromPoint = t.from == plan.search.startNode || t.to == plan.search.goalNode;
      const bool pointToPoint = t.from == plan.search.startNode && t.to == plan.search.goalNode;
      const std::string volume =
          q.strategy == Strategy::Sphere ? "the edge's whole parent sphere"
          : pointToPoint                 ? "the segment from the start to the goal"
          : q.strategy == Strategy::Segment
              ? (fromPoint ? "the segment from the point to the portal's center"
                           : "the segment between the portals' centers")
          : fromPoint ? std::string(q.strategy == Strategy::Hull ? "the convex hull of"
                                                                 : "by the thesis's steps,") +
                            " the cone from the point to the portal's disk"
          : q.strategy == Strategy::Hull ? "the convex hull of its two portals"
                                         : "regions 1 and 3 of the volume between its portals";
      e.text =
          "An edge is tested when the search reaches it (the start's and the goal's edges "
          "before the search begins): does an obstacle ball, inflated by the camera radius "
          "rc = " +
          len(q.cameraRadius) + " " + u +
          ", meet the volume the camera may sweep along it? Strategy " +
          std::string(name(q.strategy)) + " tests " + volume + ".\n\n";
      if (t.blocked) {
        e.text += "Obstacle O" + std::to_string(t.obstacle) + " meets it: the edge is blocked";
        if (q.strategy == Strategy::Thesis && t.thesisStep > 0)
          e.text +=
              ", decided at step " + std::to_string(t.thesisStep) + " of the thesis's procedure";
        e.text += ". The search must go around.";
      } else {
        e.text += "No obstacle meets it: the edge is free";
        if (t.penalty < 1.0)
          e.text += ", but shadows cover part of it: its visibility is multiplied by " +
                    num(t.penalty, 2);
        e.text += ".";
      }
      if (const auto pc = edgeTestCase(map, plan, edgeTest)) {
        const PredicateResult pr = evaluate(*pc);
        e.text += "\n\nThe same edge against " +
                  std::string(t.blocked ? "that obstacle" : "the obstacle nearest its middle") +
                  ": the thesis's procedure decides " + (pr.thesis.intersects ? "hit" : "miss") +
                  " at step " + std::to_string(pr.thesis.step) + "; the hull test says " +
                  (pr.hull ? "hit" : "miss") + ", gap " + len(pr.gap) + " " + u + ".";
      }
      e.text +=
          "\n\n\"Open edge test in the Lab\" (Plan dock) opens it in the Predicate Lab as a case, "
          "to step through the test.";
      return e;
    }
    case PlanStage::Cones: {
      e.source = "thesis 4 and 4.1";
      const auto& fr = plan.result.frusta;
      if (fr.empty()) {
        e.title = "Cones: no shadow frusta";
        e.text =
            "No obstacle casts a shadow from the focus (there are none, or the focus is "
            "inside them).";
        return e;
      }
      std::size_t shaded = 0;
      for (const auto& t : plan.search.edgeTests)
        if (!t.blocked && t.penalty < 1.0) ++shaded;
      if (step <= 0 || step > static_cast<int>(fr.size())) {
        e.title = "Cones: " + view_text::counted(fr.size(), "shadow frustum", "shadow frusta");
        e.text = "Every obstacle that does not contain the focus hides a cone of space from it. " +
                 view_text::counted(shaded, "tested edge passes", "tested edges pass") +
                 " through shadow; their visibility drops with the share they spend in it, so "
                 "with alpha > 0 the path prefers edges that keep the focus in view.";
        return e;
      }
      const ShadowFrustum& s = fr[static_cast<std::size_t>(step - 1)];
      const double d = distance(s.cone.vertex, s.occluder.center);
      const double half =
          std::acos(std::clamp(s.cone.cosHalfAngle, -1.0, 1.0)) * 180.0 / std::numbers::pi;
      e.title = "Cones, step " + std::to_string(step) + ": frustum " + std::to_string(step);
      e.text = "The obstacle at " + point(s.occluder.center) + " (radius " +
               len(s.occluder.radius) + " " + u + ") is " + len(d) + " " + u +
               " from the focus. Its shadow is the cone from the focus "
               "around it, half-angle asin(r / d) = " +
               num(half, 1) + " degrees (" + num(half * std::numbers::pi / 180.0) +
               " rad), beyond the circle where the cone touches the ball: a camera in it "
               "cannot see the focus.\n\nOf all the search's tested edges, " +
               view_text::counted(shaded, "passes", "pass") +
               " through the shadow of this or another obstacle.";
      return e;
    }
    case PlanStage::Smoothing: {
      e.source = "thesis 5 and 5.1";
      using Kind = SmoothingRecord::Step::Kind;
      const SmoothingRecord& rec = plan.smoothing;
      if (step <= 0 || step > static_cast<int>(rec.steps.size())) {
        e.title = "Smoothing: the coarse path";
        e.text =
            "The coarse path runs through portal centers. Smoothing moves each inner point "
            "within its portal to shorten the path, skips points that are not needed, and "
            "where the straight way past a point meets an obstacle or enters a shadow "
            "frustum, inserts points around it (subDivide).";
        return e;
      }
      const auto& s = rec.steps[static_cast<std::size_t>(step - 1)];
      // (Node numbers count the path as it is at that moment: a skip removes a point, a
      // subDivide inserts some; the coarse node it came from stays the same.)
      e.title =
          "Smoothing, step " + std::to_string(step) + ": iteration " +
          std::to_string(s.iteration + 1) + ", node " + std::to_string(s.node) +
          (s.owner >= 0 && s.owner != s.node ? " (coarse node " + std::to_string(s.owner) + ")"
                                             : std::string());
      const double moved = distance(s.before, s.after);
      switch (s.kind) {
        case Kind::Move: {
          e.text = "Node " + std::to_string(s.node) + " moved " + len(moved) + " " + u +
                   " within its portal, toward the point of the disk that minimises the "
                   "sum of the distances to its two neighbours (the candidate).";
          if (distance(s.target, s.candidate) > 1e-9)
            e.text +=
                "\n\nThe candidate's texel of the occlusion map does not see the focus: "
                "the move aimed at the best texel that does, " +
                len(distance(s.target, s.candidate)) + " " + u + " from the candidate.";
          if (s.halvings > 0)
            e.text += "\n\nThe whole move was refused: " + refusalText(s.refused) + ". Halved " +
                      view_text::counted(static_cast<std::size_t>(s.halvings), "time", "times") +
                      " toward the old position, it was taken there.";
          break;
        } break;
        case Kind::Skip: {
          const double saved = distance(s.wayFrom, s.before) + distance(s.before, s.wayTo) -
                               distance(s.wayFrom, s.wayTo);
          e.text = "Node " + std::to_string(s.node) +
                   " was skipped: the straight segment between its neighbours keeps the camera "
                   "radius rc from the walls, meets no inflated obstacle and " +
                   std::string(s.frustumRule
                                   ? "enters no shadow frustum (thesis 5.1: a way that meets an "
                                     "obstacle or its cone calls for subDivide instead)"
                                   : "is not held to the frustum rule: a neighbour lies inside "
                                     "a frustum (thesis 5.1, cases 1 to 3)") +
                   ". The path is " + len(saved) + " " + u +
                   " shorter without the point, which sat " + len(moved) + " " + u +
                   " from that segment.";
          if (s.visibilityKept)
            e.text +=
                "\n\nThe node's portal has an occlusion map, so the skip was also checked to "
                "keep the path's static view of the focus (it does).";
          break;
        }
        case Kind::SubDivide: {
          std::string met;
          if (s.metObstacle >= 0)
            met = "meets obstacle O" + std::to_string(s.metObstacle) + " (inflated by rc) along " +
                  len(s.obstacleLength) + " " + u;
          if (s.metFrustum >= 0)
            met += (met.empty() ? "" : " and ") + std::string("runs ") + len(s.frustumLength) +
                   " " + u + " inside shadow frustum " + std::to_string(s.metFrustum + 1);
          if (met.empty())
            met =
                "meets no obstacle or frustum any more (only the length limit "
                "is left)";
          e.text = "subDivide, depth " + std::to_string(s.depth) + ": the straight way from " +
                   (s.depth <= 1 ? std::string("the previous to the next point")
                                 : std::string("one end of this half to the other")) +
                   " (" + len(distance(s.wayFrom, s.wayTo)) + " " + u + ") " + met +
                   ", so a point is inserted: " +
                   std::string(s.depth <= 1
                                   ? "the closest texel of the portal's occlusion map that sees "
                                     "the focus"
                                   : "pushed out of the frusta and obstacles it met") +
                   ", " + len(moved) + " " + u + " from the middle of the segment.";
          if (const auto* d = subdivisionOfStep(rec, step - 1);
              d != nullptr && step == d->firstStep + d->calls)
            e.text += d->accepted
                          ? "\n\nThe last call: the inserted points are accepted and frozen."
                          : "\n\nThe last call: the result is rejected; the node is "
                            "smoothed regularly instead.";
          break;
        }
        case Kind::Reject:
          e.text = "The move of node " + std::to_string(s.node) +
                   " was rejected. The whole move was "
                   "refused: " +
                   refusalText(s.refused) + "; halved " +
                   view_text::counted(static_cast<std::size_t>(s.halvings), "time", "times") +
                   " toward the old position it was still refused, so the node stays.";
          break;
      }
      return e;
    }
    case PlanStage::Camera: {
      e.source = "thesis 2.1 (Oskam's camera control)";
      const auto& frames = plan.cameraFrames();
      if (frames.empty()) {
        e.title = "Camera: no frames";
        e.text = "There is no path to follow.";
        return e;
      }
      const auto k =
          static_cast<std::size_t>(std::clamp(step, 0, static_cast<int>(frames.size()) - 1));
      const CameraFrame& f = frames[k];
      const bool seen = k < plan.frameFocusVisible.size() && plan.frameFocusVisible[k] != 0;
      e.title = "Camera, frame " + std::to_string(k) + ": t = " + num(f.t, 2) + " s";
      e.text =
          "The camera is at " + point(f.position) + ", " + len(distance(f.position, f.target)) +
          " " + u +
          " from the eased point on the path that it follows (a critically damped "
          "spring pulls it there: it does not oscillate, but it lags a moving point and may pass "
          "it by a little where that point stops, as at the goal), moving at " +
          len(length(f.velocity), 2) + " " + u + "/s. It looks at " + point(f.lookAt) +
          ", a point that a second damped spring pulls toward the focus (" +
          len(distance(f.lookAt, plan.query.focus)) + " " + u + " from it now). It " +
          (seen ? "sees" : "does not see") + " the focus in this frame";
      if (seen) {
        e.text += ".";
      } else {
        // What is in between: an obstacle where it is at this frame's time, else the scene.
        const std::vector<Ball> now = obstaclesAt(plan.obstacles, f.t);
        int blocker = -1;
        for (std::size_t o = 0; o < now.size() && blocker < 0; ++o)
          if (blocksSight(now[o], f.position, plan.query.focus)) blocker = static_cast<int>(o);
        e.text += blocker >= 0 ? ": obstacle O" + std::to_string(blocker) +
                                     " is in between, where it is at this time."
                               : ": the scene's geometry (a wall) is in between.";
      }
      if (!plan.flightFrames.empty())
        e.text += "\n\nThe obstacles move: the planner replanned " +
                  view_text::counted(plan.flightReplans, "time", "times") + " during the flight (" +
                  std::to_string(plan.flightFailedReplans) + " failed), from the carrot's place " +
                  "on the path" +
                  (plan.flightCameraReplans > 0
                       ? "; " + std::to_string(plan.flightCameraReplans) +
                             " of them from the camera's, where an obstacle held it back."
                       : ".");
      return e;
    }
  }
  return e;
}
}  // namespace

}  // namespace vtp
