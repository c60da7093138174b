// Frame time of the roadmap view on llvmpipe: the `spheres` stage (no depth peeling) of a
// roadmap of N spheres, rendered off screen while the camera orbits. Needs an X server
// (xvfb-run). Prints ms per frame (mean and median) and fps (from the mean) for each size
// and path: translucent spheres as forced glyphs (the path before impostors), translucent
// spheres as the view draws them by itself (impostors from vtp::kSphereImpostorsFrom
// spheres) with the ratio of the two, and wireframe spheres (always glyphs); a first row
// without spheres gives the fixed cost of the frame (mesh, texts, colour bar):
//   xvfb-run -a -s "-screen 0 1280x1024x24" build/release/tests/bench/vtp_bench_render
//     [--scene maze] [--frames 30]

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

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
  std::printf("scene %s, %d frames per row, 1024 x 768, spheres stage, camera orbiting\n",
              sceneName.c_str(), frames);
  std::printf("%8s %12s %22s %10s %8s %8s %9s\n", "spheres", "style", "path", "ms/frame", "median",
              "fps", "vs glyphs");
  // Smaller r_min, more spheres; the first row shows none (the mesh, texts, colour bar).
  for (const double rMin : {0.0, 0.6, 0.4, 0.25, 0.15}) {
    vtp::SamplerParams params;
    params.rMin = rMin > 0.0 ? rMin : 0.6;
    params.rMax = 1.5;
    params.coverage = 0.9;
    auto map = std::make_shared<vtp::Roadmap>(
        vtp::buildRoadmap(rays, mesh, params, 0.1, /*visibilityRays=*/0, /*threads=*/0));
    vtp::RoadmapView view;
    view.setScene(mesh, mesh.bounds(), sceneName);
    view.setRoadmap(map);
    view.setStage(vtp::RoadmapStage::Spheres);
    view.setStep(rMin > 0.0 ? static_cast<int>(map->spheres.size()) : 0);
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetSize(1024, 768);
    view.attach(window);
    view.resetCamera(1024.0 / 768.0);

    // Mean and median ms per frame over one orbit, the first frame (pipeline set-up) not
    // timed. The median shrugs off frames slowed by other processes.
    struct Timing {
      double mean = 0.0, median = 0.0;
    };
    auto msPerFrame = [&] {
      window->Render();
      std::vector<double> ms;
      for (int f = 0; f < frames; ++f) {
        const auto t0 = std::chrono::steady_clock::now();
        view.renderer()->GetActiveCamera()->Azimuth(360.0 / frames);
        window->Render();
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count());
      }
      Timing t;
      for (const double m : ms)
        t.mean += m / frames;
      std::sort(ms.begin(), ms.end());
      t.median = ms[ms.size() / 2];
      return t;
    };
    struct Row {
      vtp::SphereStyle style;
      vtp::SphereRendering rendering;
    };
    // Forced glyphs first (the path before impostors), then what the view picks by itself.
    const Row rows[] = {{vtp::SphereStyle::Translucent, vtp::SphereRendering::Glyphs},
                        {vtp::SphereStyle::Translucent, vtp::SphereRendering::Auto},
                        {vtp::SphereStyle::Wireframe, vtp::SphereRendering::Auto}};
    double glyphMs = 0.0;
    for (const Row& r : rows) {
      view.setSphereStyle(r.style);
      view.setSphereRendering(r.rendering);
      const Timing t = msPerFrame();
      const double ms = t.mean;
      const bool forced = r.rendering == vtp::SphereRendering::Glyphs;
      if (forced) glyphMs = ms;
      const bool translucent = r.style == vtp::SphereStyle::Translucent;
      char ratio[16] = "";
      if (translucent && !forced) std::snprintf(ratio, sizeof ratio, "%.2fx", glyphMs / ms);
      const bool shown = view.shown().spheres > 0;
      const std::string path = view.sphereRenderingText() + (forced && shown ? " (forced)" : "");
      std::printf("%8zu %12s %22s %10.1f %8.1f %8.1f %9s\n", view.shown().spheres,
                  translucent ? "translucent" : "wireframe", path.c_str(), ms, t.median,
                  1000.0 / ms, ratio);
      std::fflush(stdout);
      if (rMin == 0.0) break;  // nothing to compare without spheres
    }
    view.detach(window);
  }
  return 0;
}
