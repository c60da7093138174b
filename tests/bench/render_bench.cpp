// Frame time of the roadmap view on llvmpipe: the `spheres` stage (instanced glyphs, no
// depth peeling) of a roadmap of N spheres, rendered off screen while the camera orbits.
// Needs an X server (xvfb-run). Prints ms per frame for each size:
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/release/tests/bench/vtp_bench_render
//     [--scene maze] [--frames 30]

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/widgets/offscreen.h"
#include "vtp/widgets/roadmap_view.h"

int main(int argc, char** argv) {
  std::string sceneName = "maze";
  int frames = 30;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--scene") == 0) sceneName = argv[i + 1];
    if (std::strcmp(argv[i], "--frames") == 0) frames = std::atoi(argv[i + 1]);
  }
  vtp::disableMultisampling();
  const vtp::TriangleMesh mesh = vtp::makeProceduralScene(sceneName, 1);
  const vtp::RayScene rays(mesh);
  std::printf("scene %s, %d frames per size, 1024 x 768, spheres stage (translucent)\n",
              sceneName.c_str(), frames);
  std::printf("%8s %12s %16s %18s\n", "spheres", "style", "ms/frame", "fps");
  // Smaller r_min, more spheres.
  for (const double rMin : {0.6, 0.4, 0.25, 0.15}) {
    vtp::SamplerParams params;
    params.rMin = rMin;
    params.rMax = 1.5;
    params.coverage = 0.9;
    auto map = std::make_shared<vtp::Roadmap>(
        vtp::buildRoadmap(rays, mesh, params, 0.1, /*visibilityRays=*/0, /*threads=*/0));
    vtp::RoadmapView view;
    view.setScene(mesh, mesh.bounds(), sceneName);
    view.setRoadmap(map);
    view.setStage(vtp::RoadmapStage::Spheres);
    view.setStep(static_cast<int>(map->spheres.size()));
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(1024, 768);
    view.attach(window);
    view.resetCamera(1024.0 / 768.0);
    for (const auto style : {vtp::SphereStyle::Translucent, vtp::SphereStyle::Wireframe}) {
      view.setSphereStyle(style);
      window->Render();  // the first frame builds the pipeline: not timed
      const auto t0 = std::chrono::steady_clock::now();
      for (int f = 0; f < frames; ++f) {
        view.renderer()->GetActiveCamera()->Azimuth(360.0 / frames);
        window->Render();
      }
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() /
          frames;
      std::printf("%8zu %12s %16.1f %18.1f\n", map->spheres.size(),
                  style == vtp::SphereStyle::Translucent ? "translucent" : "wireframe", ms,
                  1000.0 / ms);
    }
    view.detach(window);
  }
  return 0;
}
