#pragma once
// Progress and cancellation of a long precomputation (roadmap build, visibility table),
// shared by the GUI's worker thread and the CLI's progress bar.
//
// Thread-safety: `report` may be called from any worker thread, but never from two at
// once (callers serialise it); it must return quickly. `cancel` is polled by the workers;
// once it reads true the computation throws BuildCancelled at the next check.

#include <atomic>
#include <functional>
#include <stdexcept>
#include <string_view>

namespace vtp {

struct Progress {
  // fraction in [0, 1] of the named stage (SPEC 7 stage names: "spheres", "portals",
  // "graph", "visibility").
  std::function<void(double fraction, std::string_view stage)> report;
  // Optional: what the stage has done so far, in words (the visibility table: "blocks 1,234
  // of 5,678 settled, 12.3 M rays"); called right after report, under the same rules.
  std::function<void(std::string_view detail)> note;
  std::atomic<bool>* cancel = nullptr;

  bool cancelled() const { return cancel != nullptr && cancel->load(std::memory_order_relaxed); }
};

class BuildCancelled : public std::runtime_error {
 public:
  BuildCancelled() : std::runtime_error("roadmap build cancelled") {}
};

}  // namespace vtp
