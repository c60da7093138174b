#include "vtp/visibility/visibility_table.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <new>
#include <string>
#include <utility>

namespace vtp {
namespace {

std::uint32_t clustersFor(std::uint64_t n) {
  return static_cast<std::uint32_t>((n + VisibilityTable::kCluster - 1) /
                                    VisibilityTable::kCluster);
}

std::uint64_t entriesFor(std::uint64_t clusters) {
  return clusters * (clusters + 1) / 2;
}

}  // namespace

VisibilityTable::VisibilityTable(std::uint32_t sphereCount)
    : VisibilityTable([sphereCount] {
        std::vector<std::uint32_t> order(sphereCount);
        for (std::uint32_t k = 0; k < sphereCount; ++k)
          order[k] = k;
        return order;
      }()) {}

VisibilityTable::VisibilityTable(std::vector<std::uint32_t> order)
    : n_(static_cast<std::uint32_t>(order.size())), order_(std::move(order)) {
  clusters_ = clustersFor(n_);
  position_.assign(n_, 0xffffffffu);
  for (std::uint32_t k = 0; k < n_; ++k) {
    const std::uint32_t s = order_[k];
    if (s >= n_ || position_[s] != 0xffffffffu)
      throw std::invalid_argument("the cluster order is not a permutation of the spheres");
    position_[s] = k;
  }
  try {
    entries_.assign(entriesFor(clusters_), kUniform);
    rows_.resize(clusters_);
    view_.resize(clusters_);
    owned_.assign(clusters_, 1);
  } catch (const std::bad_alloc&) {
    throw CapacityError("cannot allocate the block index of the visibility table of " +
                        std::to_string(n_) + " spheres (" + std::to_string(bytesAtLeast(n_) >> 20) +
                        " MiB)");
  }
}

std::uint64_t VisibilityTable::blockIndex(std::uint32_t a, std::uint32_t b) const {
  const std::uint64_t x = a;
  return x * (2 * static_cast<std::uint64_t>(clusters_) - x + 1) / 2 + (b - a);
}

bool VisibilityTable::blockUniform(std::uint32_t a, std::uint32_t b) const {
  return uniformValue(a, b).has_value();
}

std::optional<std::uint8_t> VisibilityTable::uniformValue(std::uint32_t a, std::uint32_t b) const {
  if (a > b) std::swap(a, b);
  const std::uint32_t e = entries_[blockIndex(a, b)];
  if (!(e & kUniform)) return std::nullopt;
  return static_cast<std::uint8_t>(e);
}

VisibilityTable::BlockKind VisibilityTable::blockKind(std::uint32_t a, std::uint32_t b) const {
  const std::optional<std::uint8_t> u = uniformValue(a, b);
  if (!u) return BlockKind::Stored;
  return *u == 0 ? BlockKind::Hidden : *u == 255 ? BlockKind::Visible : BlockKind::OtherUniform;
}

VisibilityTable::BlockCounts VisibilityTable::blockCounts(std::uint32_t a) const {
  BlockCounts c;
  for (std::uint32_t b = 0; b < clusters_; ++b) {
    if (b == a) continue;
    switch (blockKind(a, b)) {
      case BlockKind::Hidden:
        ++c.hidden;
        break;
      case BlockKind::Visible:
        ++c.visible;
        break;
      case BlockKind::OtherUniform:
        ++c.otherUniform;
        break;
      case BlockKind::Stored:
        ++c.stored;
        break;
    }
  }
  return c;
}

std::uint64_t VisibilityTable::storedBlocks() const {
  std::uint64_t m = 0;
  for (const std::uint32_t e : entries_)
    m += (e & kUniform) ? 0 : 1;
  return m;
}

std::uint64_t VisibilityTable::storedBytes() const {
  std::uint64_t m = 0;
  for (const std::span<const std::uint8_t>& r : view_)
    m += r.size();
  return m;
}

VisibilityTable::VisibilityTable(const VisibilityTable& o)
    : n_(o.n_),
      clusters_(o.clusters_),
      order_(o.order_),
      position_(o.position_),
      entries_(o.entries_),
      rows_(o.rows_),
      view_(o.view_),
      owned_(o.owned_),
      backing_(o.backing_) {
  for (std::uint32_t a = 0; a < clusters_; ++a)
    if (owned_[a]) rebind(a);  // the copies' own stores, not the original's
}

VisibilityTable& VisibilityTable::operator=(const VisibilityTable& o) {
  if (this != &o) {
    VisibilityTable copy(o);
    *this = std::move(copy);
  }
  return *this;
}

std::vector<VisibilityTable::RowStore> VisibilityTable::rowStores() const {
  std::vector<RowStore> out(clusters_);
  for (std::uint32_t a = 0; a < clusters_; ++a)
    out[a].assign(view_[a].begin(), view_[a].end());
  return out;
}

VisibilityTable::RowStore& VisibilityTable::own(std::uint32_t a) {
  if (!owned_[a]) {
    rows_[a].assign(view_[a].begin(), view_[a].end());
    owned_[a] = 1;
    rebind(a);
  }
  return rows_[a];
}

namespace {

std::uint64_t word(const std::uint8_t* p, std::uint32_t w) {
  std::uint64_t v;
  std::memcpy(&v, p + 8 * w, 8);
  return v;  // the format is little-endian, like every host this builds on
}

}  // namespace

std::uint8_t VisibilityTable::codedCell(const std::uint8_t* block, std::uint32_t k) {
  const std::uint32_t w = k >> 6, b = k & 63;
  const std::uint64_t mask = word(block, w);
  if (((mask >> b) & 1u) == 0) return ((word(block + kMaskBytes, w) >> b) & 1u) ? 255 : 0;
  std::uint32_t rank = static_cast<std::uint32_t>(std::popcount(mask & ((1ull << b) - 1)));
  for (std::uint32_t v = 0; v < w; ++v)
    rank += static_cast<std::uint32_t>(std::popcount(word(block, v)));
  return block[kCodedBytes + rank];
}

std::uint32_t VisibilityTable::codedSize(const std::uint8_t* block) {
  std::uint32_t x = 0;
  for (std::uint32_t v = 0; v < kBlockCells / 64; ++v)
    x += static_cast<std::uint32_t>(std::popcount(word(block, v)));
  return kCodedBytes + x;
}

std::uint8_t VisibilityTable::quantise(double v) {
  if (!(v > 0.0)) return 0;  // also NaN
  if (v >= 1.0) return 255;
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

std::uint8_t VisibilityTable::raw(std::uint32_t i, std::uint32_t j) const {
  if (i == j) return 255;
  std::uint32_t pi = position_[i], pj = position_[j];
  if (pi > pj) std::swap(pi, pj);
  const std::uint32_t a = pi / kCluster, b = pj / kCluster;
  return cell(a, entries_[blockIndex(a, b)], (pi % kCluster) * kCluster + pj % kCluster);
}

void VisibilityTable::rawRow(std::uint32_t i, std::uint8_t* out) const {
  if (i >= n_) return;
  const std::uint32_t pi = position_[i];
  const std::uint32_t a = pi / kCluster, r = pi % kCluster;
  for (std::uint32_t b = 0; b < clusters_; ++b) {
    const std::uint32_t base = b * kCluster;
    const std::uint32_t count = std::min(kCluster, n_ - base);
    const std::uint32_t* sphere = order_.data() + base;
    const bool below = b < a;  // block (b, a): our sphere is column r
    const std::uint32_t e = entries_[below ? blockIndex(b, a) : blockIndex(a, b)];
    if (e & kUniform) {
      const auto q = static_cast<std::uint8_t>(e);
      for (std::uint32_t k = 0; k < count; ++k)
        out[sphere[k]] = q;
    } else if (e & kCoded) {
      const std::uint8_t* block = stored(below ? b : a, e);
      for (std::uint32_t k = 0; k < count; ++k)
        out[sphere[k]] = codedCell(block, below ? k * kCluster + r : r * kCluster + k);
    } else if (below) {
      const std::uint8_t* cells = stored(b, e) + r;
      for (std::uint32_t k = 0; k < count; ++k)
        out[sphere[k]] = cells[k * kCluster];
    } else {
      const std::uint8_t* cells = stored(a, e) + r * kCluster;
      for (std::uint32_t k = 0; k < count; ++k)
        out[sphere[k]] = cells[k];
    }
  }
  out[i] = 255;
}

void VisibilityTable::cellsOf(std::uint32_t a, std::uint32_t e, std::uint8_t* out) const {
  for (std::uint32_t k = 0; k < kBlockCells; ++k)
    out[k] = cell(a, e, k);
}

void VisibilityTable::release(std::uint32_t a, std::uint32_t e) {
  if (e & kUniform) return;
  // Single-threaded use only (setRaw, rewriting a block): the blocks after it move down.
  const std::uint32_t offset = e & ~kCoded, size = storedSize(a, e);
  RowStore& store = own(a);
  store.erase(store.begin() + offset, store.begin() + offset + size);
  rebind(a);
  for (std::uint32_t c = a; c < clusters_; ++c) {
    std::uint32_t& x = entries_[blockIndex(a, c)];
    if (!(x & kUniform) && (x & ~kCoded) > offset) x -= size;
  }
}

void VisibilityTable::set(std::uint32_t i, std::uint32_t j, double v) {
  setRaw(i, j, quantise(v));
}

void VisibilityTable::setRaw(std::uint32_t i, std::uint32_t j, std::uint8_t q) {
  if (i == j) return;
  std::uint32_t pi = position_[i], pj = position_[j];
  if (pi > pj) std::swap(pi, pj);
  const std::uint32_t a = pi / kCluster, b = pj / kCluster;
  std::uint8_t cells[kBlockCells];
  cellsOf(a, entries_[blockIndex(a, b)], cells);
  const std::uint32_t ra = pi % kCluster, cb = pj % kCluster;
  cells[ra * kCluster + cb] = q;
  if (a == b) cells[cb * kCluster + ra] = q;
  setBlock(a, b, cells);
}

void VisibilityTable::setUniform(std::uint32_t a, std::uint32_t b, std::uint8_t q) {
  if (a > b) std::swap(a, b);
  std::uint32_t& e = entries_[blockIndex(a, b)];
  release(a, e);
  e = kUniform | q;
}

void VisibilityTable::setBlock(std::uint32_t a, std::uint32_t b, const std::uint8_t* cells) {
  if (a > b) throw std::invalid_argument("setBlock: a > b");
  const std::uint32_t rowsUsed = std::min(kCluster, n_ - a * kCluster);
  const std::uint32_t colsUsed = std::min(kCluster, n_ - b * kCluster);
  // The block's canonical cells: unused cells 0, a diagonal block symmetric with 255 on
  // its diagonal.
  std::uint8_t c[kBlockCells] = {};
  bool uniform = true;
  int value = -1;
  for (std::uint32_t r = 0; r < rowsUsed; ++r)
    for (std::uint32_t k = 0; k < colsUsed; ++k) {
      if (a == b && k <= r) continue;
      const std::uint8_t q = cells[r * kCluster + k];
      c[r * kCluster + k] = q;
      if (a == b) c[k * kCluster + r] = q;
      if (value < 0) value = q;
      uniform = uniform && q == value;
    }
  if (a == b)
    for (std::uint32_t r = 0; r < rowsUsed; ++r)
      c[r * kCluster + r] = 255;
  std::uint32_t& e = entries_[blockIndex(a, b)];
  release(a, e);
  if (uniform) {
    e = kUniform | static_cast<std::uint8_t>(value < 0 ? 255 : value);
    return;
  }
  RowStore& row = own(a);
  if (row.size() + kBlockCells > kCoded)
    throw CapacityError("a cluster row of the visibility table outgrew 1 GiB");
  std::uint32_t bytes = 0;
  for (const std::uint8_t q : c)
    bytes += (q == 0 || q == 255) ? 0 : 1;
  const auto offset = static_cast<std::uint32_t>(row.size());
  if (kCodedBytes + bytes < kBlockCells) {
    std::uint8_t block[kCodedBytes + kBlockCells] = {};
    std::uint32_t x = 0;
    for (std::uint32_t k = 0; k < kBlockCells; ++k) {
      const auto bit = static_cast<std::uint8_t>(1u << (k & 7));
      if (c[k] != 0 && c[k] != 255) {
        block[k >> 3] = static_cast<std::uint8_t>(block[k >> 3] | bit);
        block[kCodedBytes + x++] = c[k];
      } else if (c[k] == 255) {
        block[kMaskBytes + (k >> 3)] =
            static_cast<std::uint8_t>(block[kMaskBytes + (k >> 3)] | bit);
      }
    }
    row.insert(row.end(), block, block + kCodedBytes + x);
    e = kCoded | offset;
  } else {
    row.insert(row.end(), c, c + kBlockCells);
    e = offset;
  }
  rebind(a);
}

void VisibilityTable::shrinkToFit() {
  for (std::uint32_t a = 0; a < clusters_; ++a)
    if (owned_[a]) {
      rows_[a].shrink_to_fit();
      rebind(a);
    }
}

std::uint64_t VisibilityTable::bytes() const {
  return 8ull * n_ + 4ull * entries_.size() + storedBytes();
}

std::uint64_t VisibilityTable::bytesAtLeast(std::uint64_t n) {
  return 8 * n + 4 * entriesFor(clustersFor(n));
}

std::uint64_t VisibilityTable::maxSpheresWithin(std::uint64_t bytes) {
  std::uint64_t lo = 0, hi = 1ull << 32;  // bytesAtLeast(lo) <= bytes < bytesAtLeast(hi)
  if (bytesAtLeast(hi) <= bytes) return hi;
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    (bytesAtLeast(mid) <= bytes ? lo : hi) = mid;
  }
  return lo;
}

void VisibilityTable::checkParts(std::size_t entryCount, std::size_t rowCount) const {
  if (rowCount != clusters_)
    throw std::invalid_argument("block stores for " + std::to_string(rowCount) + " cluster rows, " +
                                std::to_string(clusters_) + " expected");
  if (entryCount != entries_.size())
    throw std::invalid_argument("the block index has " + std::to_string(entryCount) + " entries, " +
                                std::to_string(entries_.size()) + " expected for " +
                                std::to_string(n_) + " spheres");
}

VisibilityTable VisibilityTable::fromParts(std::vector<std::uint32_t> order,
                                           std::vector<std::uint32_t> entries,
                                           std::vector<RowStore> rowStores) {
  VisibilityTable t(std::move(order));
  t.checkParts(entries.size(), rowStores.size());
  t.entries_ = std::move(entries);
  t.rows_ = std::move(rowStores);
  for (std::uint32_t a = 0; a < t.clusters_; ++a)
    t.rebind(a);
  t.validate();
  return t;
}

VisibilityTable VisibilityTable::fromViews(std::vector<std::uint32_t> order,
                                           std::vector<std::uint32_t> entries,
                                           std::vector<std::span<const std::uint8_t>> rowStores,
                                           std::shared_ptr<const void> backing) {
  VisibilityTable t(std::move(order));
  t.checkParts(entries.size(), rowStores.size());
  t.entries_ = std::move(entries);
  t.view_ = std::move(rowStores);
  t.owned_.assign(t.clusters_, 0);
  t.backing_ = std::move(backing);
  t.validate();
  return t;
}

void VisibilityTable::validate() const {
  const VisibilityTable& t = *this;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> blocks;  // offset, entry
  for (std::uint32_t a = 0; a < t.clusters_; ++a) {
    const std::span<const std::uint8_t> row = t.view_[a];
    blocks.clear();
    for (std::uint32_t b = a; b < t.clusters_; ++b) {
      const std::uint32_t e = t.entries_[t.blockIndex(a, b)];
      if (e & kUniform) {
        if ((e & ~(kUniform | 0xffu)) != 0)
          throw std::invalid_argument("a uniform block's entry has stray bits");
        continue;
      }
      blocks.push_back({e & ~kCoded, e});
    }
    // The stored blocks must tile the row's store: in offset order, each starts where the
    // previous one ends, and the last ends with the store.
    std::sort(blocks.begin(), blocks.end());
    std::uint64_t at = 0;
    for (const auto& [offset, e] : blocks) {
      if (offset != at) throw std::invalid_argument("stored blocks overlap or leave gaps");
      const std::uint64_t need = (e & kCoded) ? kCodedBytes : kBlockCells;
      if (offset + need > row.size())
        throw std::invalid_argument("a block runs past its row's store");
      at = offset + t.storedSize(a, e);
      if (at > row.size()) throw std::invalid_argument("a block runs past its row's store");
    }
    if (at != row.size()) throw std::invalid_argument("stored bytes that no block names");
    // A diagonal block is symmetric with 255 on its diagonal.
    const std::uint32_t e = t.entries_[t.blockIndex(a, a)];
    if (!(e & kUniform)) {
      const std::uint32_t used = std::min(kCluster, t.n_ - a * kCluster);
      for (std::uint32_t r = 0; r < used; ++r)
        for (std::uint32_t k = r; k < used; ++k)
          if (t.cell(a, e, r * kCluster + k) != (k == r ? 255 : t.cell(a, e, k * kCluster + r)))
            throw std::invalid_argument("a diagonal block is not symmetric");
    }
  }
}

bool VisibilityTable::operator==(const VisibilityTable& o) const {
  if (n_ != o.n_ || order_ != o.order_ || entries_ != o.entries_) return false;
  for (std::uint32_t a = 0; a < clusters_; ++a)
    if (!std::equal(view_[a].begin(), view_[a].end(), o.view_[a].begin(), o.view_[a].end()))
      return false;
  return true;
}

}  // namespace vtp
