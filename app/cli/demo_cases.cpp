#include "demo_cases.h"

namespace vtp::cli {

std::string_view demoCasesJson() {
  // Hand-made: the two disks of "overlapping-ccc" cross in the line x = 0, y = 0.2887,
  // with the ball at the midpoint of the centers (region 1); "disjoint-ccc" is a pipe
  // segment of two parallel portals with a ball grazing its side; the other kinds have a
  // ball near the volume; "frustum" has two occluders whose shadows overlap on the segment.
  return R"({"cases": [
  {"id": "overlapping-ccc", "kind": "circle-circle",
   "a": {"center": [0, 0, 0], "normal": [1, 0, 0], "radius": 1},
   "b": {"center": [0.5, 0, 0], "normal": [0.5, 0.8660254037844386, 0], "radius": 1},
   "ball": {"center": [0.25, 0, 0], "radius": 0.1},
   "parent": {"center": [0.25, 0, 0], "radius": 1.2}},
  {"id": "disjoint-ccc", "kind": "circle-circle",
   "a": {"center": [0, 0, 0], "normal": [0, 0, 1], "radius": 0.5},
   "b": {"center": [0, 0, 2], "normal": [0, 0, 1], "radius": 0.5},
   "ball": {"center": [0.8, 0, 1], "radius": 0.25},
   "parent": {"center": [0, 0, 1], "radius": 1.2}},
  {"id": "point-circle", "kind": "point-circle",
   "a": {"point": [0, 0, 2]},
   "b": {"center": [0, 0, 0], "normal": [0, 0, 1], "radius": 1},
   "ball": {"center": [0.7, 0, 0.8], "radius": 0.2}},
  {"id": "point-point", "kind": "point-point",
   "a": {"point": [0, 0, 0]}, "b": {"point": [2, 0, 0]},
   "ball": {"center": [1, 0.3, 0], "radius": 0.25}},
  {"id": "frustum", "kind": "segment-frustum",
   "a": {"point": [-2, 5, 0]}, "b": {"point": [2, 5, 0]},
   "focus": [0, 0, 0],
   "balls": [{"center": [-0.5, 2, 0], "radius": 0.3}, {"center": [0, 2.5, 0], "radius": 0.3}]}
]}
)";
}

}  // namespace vtp::cli
