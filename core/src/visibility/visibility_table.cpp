#include "vtp/visibility/visibility_table.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <string>

namespace vtp {

VisibilityTable::VisibilityTable(std::uint32_t sphereCount) : n_(sphereCount) {
  const std::uint64_t bytes = bytesFor(sphereCount);
  if (sphereCount > kMaxSpheres) {
    throw CapacityError("the visibility table of " + std::to_string(sphereCount) +
                        " spheres would need " + std::to_string(bytes >> 20) + " MiB; at most " +
                        std::to_string(kMaxSpheres) + " spheres (" +
                        std::to_string(bytesFor(kMaxSpheres) >> 20) +
                        " MiB) are supported: raise r_min or lower the coverage target");
  }
  try {
    q_.assign(static_cast<std::size_t>(bytes), 0);
  } catch (const std::bad_alloc&) {
    throw CapacityError("cannot allocate the visibility table of " + std::to_string(sphereCount) +
                        " spheres (" + std::to_string(bytes >> 20) + " MiB)");
  }
}

std::uint64_t VisibilityTable::index(std::uint32_t i, std::uint32_t j) const {
  if (i > j) std::swap(i, j);
  const std::uint64_t a = i;
  // Rows 0..i-1 hold (n-1) + (n-2) + ... + (n-i) entries.
  return a * (2 * static_cast<std::uint64_t>(n_) - a - 1) / 2 + (j - a - 1);
}

std::uint8_t VisibilityTable::quantise(double v) {
  if (!(v > 0.0)) return 0;  // also NaN
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

double VisibilityTable::get(std::uint32_t i, std::uint32_t j) const {
  return dequantise(raw(i, j));
}

std::uint8_t VisibilityTable::raw(std::uint32_t i, std::uint32_t j) const {
  if (i == j) return 255;
  return q_[index(i, j)];
}

void VisibilityTable::set(std::uint32_t i, std::uint32_t j, double v) {
  setRaw(i, j, quantise(v));
}

void VisibilityTable::setRaw(std::uint32_t i, std::uint32_t j, std::uint8_t q) {
  if (i == j) return;
  q_[index(i, j)] = q;
}

}  // namespace vtp
