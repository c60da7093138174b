#include "help_texts.h"

#include <QMap>

namespace vtp::studio {

QString glossaryHtml() {
  struct Term {
    const char* name;
    const char* text;
  };
  static const Term terms[] = {
      {"rc (camera radius)",
       "The radius of the ball the camera occupies. Every path keeps rc from the walls and "
       "from the obstacles; a roadmap is built for one rc and serves any smaller one."},
      {"sphere, usable ball",
       "The roadmap fills the free space with overlapping spheres. A sphere's usable ball is "
       "the part where the camera's center may go: its radius less rc (thesis 3, Fig. 3.1)."},
      {"portal",
       "The circle where two usable balls meet: a door from one sphere to the next. The "
       "coarse path goes from portal to portal (thesis 3, Fig. 3.1)."},
      {"graph, edge, node",
       "The nodes are the portals; an edge joins two portals of one sphere. A path is a "
       "chain of edges."},
      {"visibility table",
       "For every pair of spheres, the share of rays between them that no wall blocks: how "
       "well a camera in one sees a focus in the other (thesis 3.1)."},
      {"alpha",
       "The weight of visibility in the path's cost: 0 plans the shortest path, larger values "
       "pay length for keeping the focus in view (thesis 3.1)."},
      {"CCC (circle-to-circle connection)",
       "The volume an edge's camera sweeps between its two portals. An obstacle ball that "
       "meets it blocks the edge (thesis 3.4)."},
      {"regions 1 to 4",
       "When the two disks overlap (their chords cross in an X), their planes cut the CCC "
       "volume into four regions: 1 holds the axis between the centers, 3 is opposite it, 2 "
       "lies behind the first disk and 4 behind the second (thesis Fig. 3.5)."},
      {"regions13",
       "The strategy that tests the ball against regions 1 and 3 exactly: the volume the "
       "thesis chose."},
      {"hull",
       "The strategy that tests the ball against the convex hull of both disks, the safe "
       "volume: it never lets a path through an obstacle."},
      {"thesis test",
       "The thesis's 7 or 8 steps that decide quickly whether a ball meets the volume; fast, "
       "but its last steps can be wrong near the surface (false positives and negatives)."},
      {"shadow frustum",
       "The cone of space an obstacle ball hides from the focus point: a camera inside it "
       "cannot see the focus. It lowers the visibility of the edges it covers (thesis 4 and 4.1)."},
      {"occlusion map",
       "A raster over a portal's disk: which of its points see the focus past the walls and "
       "the frusta. Smoothing moves the path's points onto visible texels (thesis 5.1)."},
      {"texel", "One cell of an occlusion map."},
      {"subDivide",
       "The smoothing step for a point whose neighbours' straight connection meets an "
       "obstacle or enters a shadow frustum: it inserts points around the obstacle, the "
       "first on a texel that sees the focus (thesis 5.1)."},
      {"coarse path, smoothed path",
       "The coarse path runs through portal centers as the search found it; smoothing pulls "
       "it straight within the portals, keeping rc and the focus in view."},
      {"focus", "The point the camera keeps in view."},
  };
  QString h = "<h3>Glossary</h3><dl>";
  for (const Term& t : terms)
    h += QString("<dt><b>%1</b></dt><dd>%2</dd>").arg(t.name, t.text);
  return h + "</dl>";
}

QString stageTourHtml(const QString& stage) {
  static const QMap<QString, QString> tours = {
      {"predicate",
       "<b>Predicate Lab</b>: one connection (two disks, or a point and a disk, or two points) "
       "and an obstacle ball. The Verdicts panel gives every strategy's answer; select a thesis "
       "step (or press Ctrl+Right) to see what it computed. Drag the handles or edit the Case "
       "panel to move things; Examples opens named edge cases. (Thesis 3.2 to 3.4.)"},
      {"scene",
       "<b>Scene</b>: the mesh and the sampling domain, the box the roadmap fills. Press "
       "Build in the Roadmap parameters to compute the roadmap."},
      {"spheres",
       "<b>Spheres</b>: the sampler adds one sphere per step, each as large as the free space "
       "around its center allows, until the coverage target is met. The colour is the usable "
       "radius. (Thesis 3, Figs. 3.1 and 3.2.)"},
      {"portals",
       "<b>Portals</b>: one circle per pair of overlapping usable balls, in the order they were "
       "found. Narrow gaps have no portal when rc does not fit. (Thesis 3, Fig. 3.1.)"},
      {"graph",
       "<b>Graph</b>: edges join the portals of each sphere; the colours are the connected "
       "components. Start and goal need one component. (Thesis 3, Fig. 3.1.)"},
      {"visibility",
       "<b>Visibility</b>: step k colours every sphere by how well it sees sphere k (the "
       "visibility table). (Thesis 3.1.)"},
      {"search",
       "<b>Search</b>: A* over the portals, one expansion per step: the closed set, the open "
       "set and the best path to the expanded node; the step line gives g, h and f. "
       "(Thesis 3.1, and chapter 4 for the shadows.)"},
      {"obstacles",
       "<b>Obstacles</b>: every edge test against an obstacle, one per step: its CCC volume and "
       "the verdict; a blocked edge is marked. Click an edge to select its test, and open it in "
       "the Predicate Lab. (Thesis 3.1 and 3.4.)"},
      {"cones",
       "<b>Cones</b>: the shadow frustum of each obstacle from the focus, and the edges it "
       "covers coloured by the visibility they keep. (Thesis 4 and 4.1.)"},
      {"smoothing",
       "<b>Smoothing</b>: each step moves one point of the path within its portal, onto "
       "visible texels of the occlusion map shown in the panel; subDivide inserts points where "
       "the straight way meets an obstacle or a shadow. (Thesis 5 and 5.1.)"},
      {"camera",
       "<b>Camera</b>: the camera follows the smoothed path frame by frame; the inset is its "
       "own view, the timeline below shows when the focus is visible (click it to seek). "
       "Moving obstacles make it replan. (Thesis 2.1: Oskam's camera control.)"},
  };
  return tours.value(stage);
}

}  // namespace vtp::studio
