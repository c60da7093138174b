// The smoothing stage (SPEC 7 `smoothing`): the path after N smoothing steps (replayed,
// smoothingPathAt), the moved node, the frozen points of accepted subDivides and, at a
// subDivide step, its calls and inserted points; then the occlusion map (occlusion_map_panel.cpp).

#include <algorithm>

#include "vtp/smoothing/smoothing_replay.h"

#include "../refusal_text.h"
#include "../view_text.h"
#include "plan_view_impl.h"

namespace vtp {

using namespace plan_palette;
using view_text::counted;
using view_text::fixed;
using view_text::styleText;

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
  // The coarse path white, as in the cones stage (grey, it was lost on the grey floor).
  drawPolyline("coarse path", rec.initial, kPath, 0.8);
  drawPolyline("smoothed path", path, palette::kHighlight, 2.0);
  entries.push_back({"coarse path", kPath});
  entries.push_back({"path after this step", palette::kHighlight});
  if (!frozen.empty()) {
    layers.addPoints("subDivide points", frozen, 1.2).color(kFrozen);
    entries.push_back({"frozen subDivide points", kFrozen});
  }
  static const char* kinds[] = {"move", "skip", "subDivide", "rejected move"};
  if (current != nullptr) {
    const Vec3 moved[2] = {current->before, current->after};
    if (current->kind == Kind::Reject) {
      // The node stays where it was; the move it aimed at is drawn apart, thin, as refused.
      layers.addPoints("moved node", std::span<const Vec3>(moved, 1), 1.8).color(palette::kHit);
      // Over the disk and the candidate's mark (often the very target), so it shows; the
      // node over both (a refused move shorter than the marks still shows the node).
      layers.addPoints("refused target", std::span<const Vec3>(moved + 1, 1), 1.5).color(kBlocked);
      layers.addSegments("move", moved, 0.8).color(kBlocked);
      layers.raise("move");
      layers.raise("refused target");
      layers.raise("moved node");
      entries.push_back({"this step's node (it stays)", palette::kHit});
      entries.push_back({distance(current->target, current->candidate) < 1e-12
                             ? "the move refused, and its target (the candidate)"
                             : "the move refused, and its target",
                         kBlocked});
    } else {
      layers.addPoints("moved node", std::span<const Vec3>(moved + 1, 1), 1.8).color(palette::kHit);
      layers.addSegments("move", moved, 1.2).color(palette::kHit);
      entries.push_back(
          {current->kind == Kind::SubDivide ? "this call: midpoint -> point" : "this step's node",
           palette::kHit});
    }
    stepLine = "step " + std::to_string(n) + " of " + std::to_string(rec.steps.size()) +
               ": iteration " + std::to_string(current->iteration + 1) + ", " +
               kinds[static_cast<int>(current->kind)] + " of node " + std::to_string(current->node);
    if (current->kind == Kind::Reject && current->refused != SmoothingRecord::Step::Refusal::None)
      stepLine += " (refused: " + refusalText(current->refused, true) + ")";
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
      entries.push_back({"this subDivide's points and chain", kSubDivide});
    }
    stepLine += " (call " + std::to_string(done) + " of " + std::to_string(call->calls) +
                ", depth " + std::to_string(current->depth) +
                "): " + std::to_string(inserted.size()) + " point" +
                (inserted.size() == 1 ? "" : "s");
    if (last) stepLine += call->accepted ? ", accepted" : ", rejected (regular smoothing)";
  }
  drawOcclusionMap(current, n);
}

}  // namespace vtp
