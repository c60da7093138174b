#pragma once
// An allocator on 64-byte boundaries for the planner's hot arrays (internal to the planner).

#include <cstddef>
#include <new>
#include <vector>

namespace vtp::detail {

// Allocates on 64-byte boundaries, so that a 64-byte landmark row or a 32-byte node state
// never straddles two cache lines (std::vector only guarantees 16).
template <class T>
struct CacheAligned {
  using value_type = T;
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) {}  // NOLINT: rebinding
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new (n * sizeof(T), std::align_val_t{64}));
  }
  void deallocate(T* p, std::size_t) { ::operator delete (p, std::align_val_t{64}); }
  template <class U>
  bool operator==(const CacheAligned<U>&) const {
    return true;
  }
};
template <class T>
using AlignedVector = std::vector<T, CacheAligned<T>>;

}  // namespace vtp::detail
