#pragma once
// VisibilityTable: V[i][j], the fraction of K segments between uniform points of balls i
// and j that the static geometry does not block (SPEC 2.4). Symmetric, V[i][i] = 1,
// stored quantised to 8 bits (q = round(255 v), so the rounding error is at most 1/510)
// in the upper triangle without the diagonal: n (n - 1) / 2 bytes for n spheres, row i
// contiguous. 10,000 spheres need 50 MB; kMaxSpheres = 92,000 needs 3.94 GiB. Beyond it
// the constructor throws CapacityError (before allocating), never an out-of-memory crash.
//
// Thread-safety: const members from many threads; set() of distinct pairs from many
// threads (each pair is its own byte).

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace vtp {

class CapacityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VisibilityTable {
 public:
  VisibilityTable() = default;
  // All zero. Throws CapacityError when sphereCount > kMaxSpheres or the allocation fails.
  explicit VisibilityTable(std::uint32_t sphereCount);

  std::uint32_t size() const { return n_; }
  double get(std::uint32_t i, std::uint32_t j) const;
  void set(std::uint32_t i, std::uint32_t j, double v);      // clamps to [0, 1], quantises
  std::uint8_t raw(std::uint32_t i, std::uint32_t j) const;  // 255 on the diagonal
  void setRaw(std::uint32_t i, std::uint32_t j, std::uint8_t q);
  // raw(i, j) for every j into out[0 .. size()) (one walk, no per-entry index arithmetic).
  void rawRow(std::uint32_t i, std::uint8_t* out) const;
  const std::vector<std::uint8_t>& data() const { return q_; }
  std::vector<std::uint8_t>& data() { return q_; }

  static std::uint8_t quantise(double v);
  static double dequantise(std::uint8_t q) { return q / 255.0; }

  // Bytes a table of n spheres needs; the largest n supported.
  static std::uint64_t bytesFor(std::uint64_t n) { return n < 2 ? 0 : n * (n - 1) / 2; }
  static constexpr std::uint32_t kMaxSpheres = 92'000;  // about 4 GiB

  // Offset of pair (i, j), i != j, in data().
  std::uint64_t index(std::uint32_t i, std::uint32_t j) const;

 private:
  std::uint32_t n_ = 0;
  std::vector<std::uint8_t> q_;
};

}  // namespace vtp
