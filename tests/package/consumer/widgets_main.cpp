// Uses the installed vtp::widgets (find_package(vtp COMPONENTS widgets)): a small roadmap and
// the Explain panel's text of its visibility stage, which counts the table's blocks. Needs
// no X server (no window is opened). Exit 0 when the text names the blocks.
#include <cstdio>
#include <string>

#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/widgets/explain.h"

int main() {
  const vtp::TriangleMesh mesh = vtp::makeProceduralScene("rooms", 1);
  const vtp::RayScene scene(mesh);
  vtp::SamplerParams p;
  p.rMin = 0.3;
  p.coverage = 0.7;
  const vtp::Roadmap map = vtp::buildRoadmap(scene, mesh, p, 0.1, 32, 0);
  const vtp::Explanation e = vtp::explainRoadmapStep(map, vtp::RoadmapStage::Visibility, 0);
  std::printf("%s (%s)\n", e.title.c_str(), e.source.c_str());
  return e.text.find("blocks with the other clusters") != std::string::npos ? 0 : 1;
}
