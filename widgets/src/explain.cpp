#include "vtp/widgets/explain.h"

#include <algorithm>
#include <cmath>

#include "component_rank.h"
#include "explain_text.h"
#include "view_text.h"
#include "vtp/roadmap/scene_scale.h"
#include "vtp/widgets/roadmap_view.h"

namespace vtp {
using namespace explain_text;

Explanation explainRoadmapStep(const Roadmap& map, RoadmapStage stage, int step,
                               double lengthUnit) {
  const std::string u = lengthUnitName(lengthUnit);  // "m" in a metre scene
  const LengthShift shift(lengthUnit);
  Explanation e;
  const double rc = map.cameraRadius;
  switch (stage) {
    case RoadmapStage::Scene: {
      const Vec3 size = map.domain.size();
      e.title = "Scene: the mesh and the sampling domain";
      e.source = "thesis 3, Fig. 3.1";
      e.text =
          "The roadmap fills the sampling domain, a box of " + len(size.x, 2) + " x " +
          len(size.y, 2) + " x " + len(size.z, 2) + " " + u +
          ", with spheres of free space. It is built for a camera of radius rc_b = " + len(rc) +
          " " + u +
          " and serves any camera up to that radius: every path keeps the query's camera "
          "radius rc (at most rc_b) from the walls.";
      return e;
    }
    case RoadmapStage::Spheres: {
      e.source = "thesis 3, Figs. 3.1 and 3.2";
      if (step <= 0 || step > static_cast<int>(map.spheres.size())) {
        e.title = "Spheres: none yet";
        e.text =
            "Step forward to add the spheres one by one, in the order the sampler placed them.";
        return e;
      }
      const auto k = static_cast<std::size_t>(step - 1);
      const Ball& b = map.spheres[k];
      e.title = "Spheres, step " + std::to_string(step) + ": sphere " + std::to_string(k);
      e.text = "The sampler drew candidate points from a low-discrepancy sequence over the domain";
      if (k < map.insertions.size()) {
        const SphereInsertion& in = map.insertions[k];
        e.text += "; candidate " + std::to_string(in.candidate) + " became this sphere, after " +
                  std::to_string(in.rejectedBefore) +
                  " rejected since the previous one (inside a sphere already, inside geometry, or "
                  "too close to a wall)";
      }
      e.text += ".\n\nIts usable ball, where the camera's center may go, has center " +
                point(b.center) + " and radius " + len(b.radius) + " " + u +
                ": the smallest of the distance to the nearest wall less rc_b = " + len(rc) + " " +
                u + ", r_max = " + len(map.params.rMax, 2) + " " + u +
                ", and the distance to the nearest earlier sphere's center (no sphere may "
                "contain another's center, thesis Fig. 3.2). So the nearest wall is at least " +
                len(b.radius + rc) + " " + u + " from the center.";
      if (k < map.insertions.size())
        e.text +=
            "\n\nThe coverage estimate (the share of free sample points inside a sphere) "
            "is now " +
            num(map.insertions[k].coverageEstimate, 5) + "; the sampler stops once it reaches " +
            num(map.params.coverage, 5) + ".";
      // (A ball may stick out of the domain: the planner uses it clipped to the domain.)
      if (!map.domain.empty() &&
          (b.center.x - b.radius < map.domain.lo.x || b.center.y - b.radius < map.domain.lo.y ||
           b.center.z - b.radius < map.domain.lo.z || b.center.x + b.radius > map.domain.hi.x ||
           b.center.y + b.radius > map.domain.hi.y || b.center.z + b.radius > map.domain.hi.z))
        e.text +=
            "\n\nThe ball reaches beyond the sampling domain: the planner uses only its part "
            "inside the domain (paths never leave it).";
      return e;
    }
    case RoadmapStage::Portals: {
      e.source = "thesis 3, Fig. 3.1";
      if (step <= 0 || step > static_cast<int>(map.portals.size())) {
        e.title = "Portals: none yet";
        e.text = "Step forward to add the portals, the circles where two usable balls meet.";
        return e;
      }
      const auto k = static_cast<std::size_t>(step - 1);
      const Portal& p = map.portals[k];
      const Ball& a = map.spheres[p.sphereA];
      const Ball& b = map.spheres[p.sphereB];
      e.title = "Portals, step " + std::to_string(step) + ": portal " + std::to_string(k);
      e.text = "The usable balls of spheres " + std::to_string(p.sphereA) + " (radius " +
               len(a.radius) + " " + u + ") and " + std::to_string(p.sphereB) + " (radius " +
               len(b.radius) + " " + u + ") overlap: their centers are " +
               len(distance(a.center, b.center)) + " " + u + " apart, less than " +
               len(a.radius + b.radius) + " " + u +
               ". Where their surfaces meet is this circle, of radius " + len(p.disk.radius) + " " +
               u + " around " + point(p.disk.center) +
               ".\n\nThe camera passes from one sphere to the other through it. A gap narrower "
               "than the camera has no portal, because the usable balls shrink by rc_b.";
      return e;
    }
    case RoadmapStage::Graph: {
      e.source = "thesis 3, Fig. 3.1";
      if (step <= 0 || step > static_cast<int>(map.edges.size())) {
        e.title = "Graph: nodes only";
        e.text =
            "The nodes are the portals. Step forward to add the edges, each joining two "
            "portals of one sphere.";
        return e;
      }
      const auto k = static_cast<std::size_t>(step - 1);
      const GraphEdge& g = map.edges[k];
      e.title = "Graph, step " + std::to_string(step) + ": edge " + std::to_string(k);
      e.text = "Portals " + std::to_string(g.portalA) + " and " + std::to_string(g.portalB) +
               " both lie on sphere " + std::to_string(g.sphere) +
               ", so the camera can go straight from one to the other inside it: an edge of "
               "length " +
               len(g.length) + " " + u + ".";
      if (g.portalA < map.component.size())
        e.text += "\n\nThey belong to " + componentOfPortal(map, rankComponents(map), g.portalA) +
                  ", of " + view_text::counted(map.componentCount, "component", "components") +
                  " numbered by size as in the legend; a start and a goal in different "
                  "components have no path.";
      return e;
    }
    case RoadmapStage::Visibility: {
      e.source = "thesis 3.1";
      const std::size_t n = map.spheres.size();
      if (n == 0 || map.visibility.size() != n) {
        e.title = "Visibility: no table";
        e.text = "This roadmap has no visibility table (built with K = 0 rays).";
        return e;
      }
      const auto src = static_cast<std::uint32_t>(std::clamp(step, 0, static_cast<int>(n) - 1));
      std::size_t hidden = 0, seen = 0;
      double sum = 0.0;
      for (std::uint32_t j = 0; j < n; ++j) {
        if (j == src) continue;
        const double v = map.visibility.get(src, j);
        sum += v;
        if (v <= 0.0) ++hidden;
        if (v >= 1.0) ++seen;
      }
      const std::size_t others = n - 1;
      e.title = "Visibility from sphere " + std::to_string(src);
      e.text = "Each other sphere is coloured by the share of rays between it and sphere " +
               std::to_string(src) +
               " that no wall blocks (up to K = " + std::to_string(map.visibilityRays) +
               " rays per pair, fewer where a block of pairs agrees early).\n\n"
               "Of the " +
               view_text::counted(others, "other sphere", "other spheres") + ", " +
               std::to_string(seen) + " see it fully, " + std::to_string(hidden) +
               " not at all, and " + std::to_string(others - seen - hidden) +
               " in part; the mean is " +
               num(others > 0 ? sum / static_cast<double>(others) : 0.0, 2) +
               ". The search reads the focus's sphere's row: an edge in a sphere that sees "
               "it poorly costs more (alpha), so the path prefers spheres that keep the "
               "focus in view.";
      // The table's blocks of the source's cluster row (docs/visibility.md).
      const VisibilityTable& t = map.visibility;
      const std::uint32_t cluster = t.position(src) / VisibilityTable::kCluster;
      const VisibilityTable::BlockCounts counts = t.blockCounts(cluster);
      const std::size_t hiddenBlocks = counts.hidden, visibleBlocks = counts.visible,
                        otherBlocks = counts.otherUniform, mixedBlocks = counts.stored;
      const std::size_t rowBlocks = t.clusterCount() - 1;
      // The boxes are drawn by default only up to kBlocksShownUpTo spheres: say so where
      // the colours below name nothing drawn (a review of the cafe's 4,992 spheres).
      const std::string boxesNote =
          map.spheres.size() > kBlocksShownUpTo
              ? " (The boxes are drawn by default up to " + std::to_string(kBlocksShownUpTo) +
                    " spheres, and this roadmap has " + std::to_string(map.spheres.size()) +
                    ": turn on the layer \"" + roadmap_layer::kBlocks + "\" to see them.)"
              : std::string();
      e.text += "\n\nThe table keeps the spheres in clusters of " +
                std::to_string(VisibilityTable::kCluster) +
                " neighbours and the pairs of two "
                "clusters in one block. Sphere " +
                std::to_string(src) + " is in cluster " + std::to_string(cluster) +
                " (the white box). Of its " + view_text::counted(rowBlocks, "block", "blocks") +
                " with the other clusters, " + std::to_string(hiddenBlocks) +
                (hiddenBlocks == 1 ? " is" : " are") +
                " all hidden (one value for every pair; orange boxes), " +
                std::to_string(visibleBlocks) + " all visible (green)";
      if (otherBlocks > 0)
        e.text += ", " + std::to_string(otherBlocks) + " one other value for every pair";
      const bool blockRule = map.earlyStopRays > 0 && map.earlyStopRays < map.visibilityRays;
      e.text += blockRule ? ": one number each, mostly settled by one ray per pair that all "
                            "agreed. "
                          : ": one number each, because all their pairs came out alike (this "
                            "table was built without the block rule: K = " +
                                std::to_string(map.visibilityRays) +
                                " rays is no more than the early stop's " +
                                std::to_string(map.earlyStopRays) + "). ";
      e.text += std::to_string(mixedBlocks) + (mixedBlocks == 1 ? " is" : " are") +
                (blockRule ? " mixed (blue): their pairs were refined by quadrants, quarters "
                             "and the pair rule, and are stored a value per pair."
                           : " mixed (blue), stored a value per pair.");
      e.text += boxesNote;
      return e;
    }
  }
  return e;
}

std::string explanationHtml(const Explanation& e) {
  std::string out = "<h3>" + html(e.title) + "</h3>";
  std::size_t at = 0;
  while (at <= e.text.size()) {
    const std::size_t end = e.text.find("\n\n", at);
    out += "<p>" +
           html(e.text.substr(at, end == std::string::npos ? std::string::npos : end - at)) +
           "</p>";
    if (end == std::string::npos) break;
    at = end + 2;
  }
  if (!e.source.empty()) out += "<p><i>From " + html(e.source) + ".</i></p>";
  return out;
}

}  // namespace vtp
