#include "vtp/visibility/visibility_table.h"

#include <algorithm>
#include <cmath>
#include <cstring>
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

void VisibilityTable::rawRow(std::uint32_t i, std::uint8_t* out) const {
  if (i >= n_) return;
  // Column i of rows j < i: index(j, i) = row j's start + (i - j - 1); row j + 1 starts
  // n - j - 1 entries after row j.
  std::uint64_t rowStart = 0;
  for (std::uint32_t j = 0; j < i; ++j) {
    out[j] = q_[rowStart + (i - j - 1)];
    rowStart += n_ - j - 1;
  }
  out[i] = 255;
  // Row i itself, contiguous: entries (i, i + 1) .. (i, n - 1).
  if (i + 1 < n_) std::memcpy(out + i + 1, q_.data() + rowStart, n_ - i - 1);
}

void VisibilityTable::set(std::uint32_t i, std::uint32_t j, double v) {
  setRaw(i, j, quantise(v));
}

void VisibilityTable::setRaw(std::uint32_t i, std::uint32_t j, std::uint8_t q) {
  if (i == j) return;
  q_[index(i, j)] = q;
}

}  // namespace vtp
