#include "vtp/smoothing/smoothing_replay.h"

#include <algorithm>
#include <iterator>

namespace vtp {

const SmoothingRecord::SubDivision* subdivisionOfStep(const SmoothingRecord& rec, int k) {
  // Records are pushed in step order: the last one that starts at or before k.
  const auto it = std::upper_bound(
      rec.subdivisions.begin(), rec.subdivisions.end(), k,
      [](int step, const SmoothingRecord::SubDivision& d) { return step < d.firstStep; });
  if (it == rec.subdivisions.begin()) return nullptr;
  const SmoothingRecord::SubDivision& d = *std::prev(it);
  return k < d.firstStep + d.calls ? &d : nullptr;
}

std::vector<Vec3> smoothingPathAt(const SmoothingRecord& rec, int steps) {
  using Kind = SmoothingRecord::Step::Kind;
  const int n = std::clamp(steps, 0, static_cast<int>(rec.steps.size()));
  if (n == 0) return rec.initial;
  const int it = rec.steps[static_cast<std::size_t>(n - 1)].iteration;
  std::vector<Vec3> path = it > 0 && it - 1 < static_cast<int>(rec.iterations.size())
                               ? rec.iterations[static_cast<std::size_t>(it - 1)]
                               : rec.initial;
  int first = n - 1;
  while (first > 0 && rec.steps[static_cast<std::size_t>(first - 1)].iteration == it)
    --first;
  for (int k = first; k < n; ++k) {
    const auto& s = rec.steps[static_cast<std::size_t>(k)];
    const auto i = static_cast<std::size_t>(s.node);
    if (i >= path.size()) continue;
    if (s.kind == Kind::Move) {
      path[i] = s.after;
    } else if (s.kind == Kind::Skip) {
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
    } else if (s.kind == Kind::SubDivide) {
      // The points replace the node after the last call, when the result was accepted.
      const auto* d = subdivisionOfStep(rec, k);
      if (d != nullptr && d->accepted && k + 1 == d->firstStep + d->calls) {
        path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
        path.insert(path.begin() + static_cast<std::ptrdiff_t>(i), d->points.begin(),
                    d->points.end());
      }
    }
  }
  return path;
}

}  // namespace vtp
