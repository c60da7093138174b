// libFuzzer harness: the roadmap file reader (io/roadmap_file.h) on arbitrary bytes. Every
// input either decodes into a roadmap whose cross-references hold, or is refused with a
// RoadmapFileError; anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vtp/io/roadmap_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  try {
    const vtp::Roadmap map = vtp::decodeRoadmap(bytes, "fuzz.vtpmap");
    // What the planner relies on after a successful read.
    for (const vtp::Portal& p : map.portals)
      if (p.sphereA >= map.spheres.size() || p.sphereB >= map.spheres.size()) std::abort();
    for (const std::uint32_t c : map.component)
      if (c >= map.componentCount) std::abort();
  } catch (const vtp::RoadmapFileError&) {
  }
  return 0;
}
