#pragma once
// Double2: two doubles as one value (GCC's and Clang's vector extension: an SSE2 register
// on x86-64, NEON on arm64), for the few hot loops of the planner that test one ball
// against many or reduce over landmarks (its per-sphere obstacle lists, its heuristic). Each
// lane computes exactly what the scalar code would, in the same operation order, so the
// results are the same bit for bit; max is exact in any order, so max reductions over
// pairs equal the scalar loops' (the compiler does not vectorise those on its own: it may
// not reorder them without -ffast-math).

#include <cstring>

namespace vtp {

using Double2 = double __attribute__((vector_size(16)));

inline Double2 load2(const double* p) {
  Double2 x;
  std::memcpy(&x, p, sizeof x);
  return x;
}
inline Double2 splat2(double v) {
  return Double2{v, v};
}
// std::max(a, b), lane by lane.
inline Double2 max2(Double2 a, Double2 b) {
  return a < b ? b : a;
}

}  // namespace vtp
