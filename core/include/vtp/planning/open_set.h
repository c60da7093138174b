#pragma once
// OpenSet: the planner's A* open set, a radix heap (Ahuja, Mehlhorn, Orlin and Tarjan 1990)
// on the bits of f, in base 16. Entries leave by smaller f, then smaller node. A radix heap
// needs the keys taken out never to decrease, which a consistent heuristic guarantees up to
// rounding: a key pushed below the last one taken out (by an ulp) is raised to it.
//
// How it works: a non-negative double's bits order like the double, so they serve as an
// unsigned key, read as 16 hexadecimal digits. An entry whose key equals the last key
// taken out sits in bucket 0; any other differs from it first at some digit position p
// (0 lowest), where its digit v is the larger, and sits in bucket (p, v). Buckets in (p, v)
// order hold ascending keys (a lower position means more leading digits shared with the
// last key). Taking out empties bucket 0, smallest node first; when it is empty, the first
// non-empty bucket (a bit per bucket finds it) gives the new last key, its least, and its
// entries, which share every digit from p up with that key, move to lower positions; no
// other entry moves. An entry moves at most 16 times, in practice 1.8 times on
// willowgarage_office's queries (4.7 in base 2), and with none of a binary heap's
// unpredictable sift-down comparisons. Memory is kept across clear() for the next query.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <limits>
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
    occupied_.fill(0);
    size_ = 0;
    last_ = 0;
  }
  void push(const OpenEntry& e) {
    const std::uint64_t key = std::max(std::bit_cast<std::uint64_t>(e.f + 0.0), last_);
    put({key, e.node});
    ++size_;
  }
  // Calls f(entry) for every entry, in no particular order.
  template <class F>
  void forEach(F&& f) const {
    for (const std::vector<Item>& b : buckets_)
      for (const Item& it : b)
        f(OpenEntry{std::bit_cast<double>(it.key), it.node});
  }
  // Gives every entry a new key: newKey(entry) returns it, or infinity to drop the entry.
  // New keys must not be below the old ones (a heuristic that only grows); one below the
  // last key taken out is raised to it, as in push().
  template <class F>
  void rekey(F&& newKey) {
    spare_.clear();
    for (std::vector<Item>& b : buckets_) {
      spare_.insert(spare_.end(), b.begin(), b.end());
      b.clear();
    }
    occupied_.fill(0);
    size_ = 0;
    for (const Item& it : spare_) {
      const double f = newKey(OpenEntry{std::bit_cast<double>(it.key), it.node});
      if (f < std::numeric_limits<double>::infinity()) push({f, it.node});
    }
  }
  // The least entry (f as stored: raised to the last key taken out when pushed below it).
  // Precondition: !empty().
  OpenEntry pop() {
    if (buckets_[0].empty()) {
      std::size_t w = 0;
      while (occupied_[w] == 0)
        ++w;
      const std::size_t i = 64 * w + static_cast<std::size_t>(std::countr_zero(occupied_[w])) + 1;
      occupied_[w] &= occupied_[w] - 1;  // bucket i is emptied below
      std::vector<Item>& from = buckets_[i];
      std::uint64_t least = from.front().key;
      for (const Item& it : from)
        least = std::min(least, it.key);
      last_ = least;
      for (const Item& it : from)
        put(it);  // all into bucket 0 or buckets of lower positions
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
  // 0 for the last key, else 1 + 16 p + v (p: the highest differing digit, v: key's digit).
  std::size_t bucketOf(std::uint64_t key) const {
    if (key == last_) return 0;
    const unsigned p = (63u - static_cast<unsigned>(std::countl_zero(key ^ last_))) / 4u;
    return 1 + 16 * p + ((key >> (4 * p)) & 15u);
  }
  [[gnu::always_inline]] void put(const Item& it) {
    const std::size_t b = bucketOf(it.key);
    buckets_[b].push_back(it);
    if (b > 0) occupied_[(b - 1) / 64] |= std::uint64_t{1} << ((b - 1) % 64);
  }
  std::array<std::vector<Item>, 257> buckets_;
  std::vector<Item> spare_;                  // rekey()'s buffer, kept for the next call
  std::array<std::uint64_t, 4> occupied_{};  // bit b - 1: bucket b (1 to 256) is not empty
  std::size_t size_ = 0;
  std::uint64_t last_ = 0;
};

}  // namespace vtp
