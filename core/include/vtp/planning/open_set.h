#pragma once
// OpenSet: the planner's A* open set, a radix heap (Ahuja, Mehlhorn, Orlin and Tarjan 1990)
// on the bits of f. Entries leave by smaller f, then smaller node. A radix heap needs the
// keys taken out never to decrease, which a consistent heuristic guarantees up to rounding:
// a key pushed below the last one taken out (by an ulp) is raised to it.
//
// How it works: a non-negative double's bits order like the double, so they serve as an
// unsigned key. An entry sits in bucket k when the highest bit in which its key differs
// from the last key taken out is k - 1 (bucket 0: equal to it). Taking out empties bucket
// 0, smallest node first; when it is empty, the first non-empty bucket's least key becomes
// the last key and its entries move into lower buckets (a bit per bucket finds it). An
// entry moves down at most 64 times and in practice a few (4.7 on willowgarage_office's
// queries): none of a binary heap's unpredictable sift-down comparisons.
// Push and pop are amortised O(64); memory is kept across clear() for the next query.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

namespace vtp {

struct OpenEntry {
  double f = 0.0;  // >= 0 (-0 counts as 0); NaN is not allowed
  std::uint32_t node = 0;
};

class OpenSet {
 public:
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  void clear() {
    for (auto& b : buckets_)
      b.clear();
    size_ = 0;
    last_ = 0;
    occupied_ = 0;
  }
  void push(const OpenEntry& e) {
    const std::uint64_t key = std::max(std::bit_cast<std::uint64_t>(e.f + 0.0), last_);
    put({key, e.node});
    ++size_;
  }
  // The least entry (f as stored: raised to the last key taken out when pushed below it).
  // Precondition: !empty().
  OpenEntry pop() {
    if (buckets_[0].empty()) {
      // The first non-empty bucket (a bit per bucket: no walk over the empty ones).
      const std::size_t i = static_cast<std::size_t>(std::countr_zero(occupied_)) + 1;
      std::vector<Item>& from = buckets_[i];
      occupied_ &= ~(std::uint64_t{1} << (i - 1));
      std::uint64_t least = from.front().key;
      for (const Item& it : from)
        least = std::min(least, it.key);
      last_ = least;
      for (const Item& it : from)
        put(it);  // all into buckets below i
      from.clear();
    }
    std::vector<Item>& equal = buckets_[0];
    std::size_t best = 0;
    for (std::size_t k = 1; k < equal.size(); ++k)
      if (equal[k].node < equal[best].node) best = k;
    const Item out = equal[best];
    equal[best] = equal.back();
    equal.pop_back();
    --size_;
    return {std::bit_cast<double>(out.key), out.node};
  }

 private:
  struct Item {
    std::uint64_t key;
    std::uint32_t node;
  };
  std::size_t bucketOf(std::uint64_t key) const {
    return key == last_ ? 0 : 64 - static_cast<std::size_t>(std::countl_zero(key ^ last_));
  }
  void put(const Item& it) {
    const std::size_t b = bucketOf(it.key);
    buckets_[b].push_back(it);
    if (b > 0) occupied_ |= std::uint64_t{1} << (b - 1);
  }
  std::array<std::vector<Item>, 65> buckets_;
  std::size_t size_ = 0;
  std::uint64_t last_ = 0;
  std::uint64_t occupied_ = 0;  // bit k - 1: bucket k (1 to 64) is not empty
};

}  // namespace vtp
