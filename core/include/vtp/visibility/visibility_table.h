#pragma once
// VisibilityTable: V[i][j], the fraction of K segments between uniform points of balls i
// and j that the static geometry does not block (SPEC 2.4). Symmetric, V[i][i] = 1, values
// quantised to 8 bits (q = round(255 v), rounding error at most 1/510).
//
// Storage in blocks (docs/visibility.md): the spheres are put in a cluster order (`order()`,
// position -> sphere) in which every run of kCluster = 16 positions is one spatial cluster.
// The pairs of clusters a <= b form one block of 16 x 16 pairs, cells numbered row * 16 +
// column (row = position in cluster a, column = position in b; a diagonal block holds both
// halves). A block is stored in the smallest of three forms:
//  - uniform: every pair hidden, or every pair visible (one value in its 4-byte index entry);
//  - coded: the pairs that are 0 or 1 as bits, the others as bytes: a 32-byte mask of the
//    cells stored as bytes, a 32-byte bitmap of the others' values (1 = visible), then one
//    byte per masked cell in cell order (64 + x bytes for x such cells; chosen while x < 192);
//  - dense: 256 bytes, one per pair.
// get() and raw() are O(1): two position lookups, one index entry, at most four popcounts
// and one byte. Memory: 8 n bytes of order, 4 bytes per block (n^2 / 128 bytes for the index)
// and at most 256 bytes per stored block; bytes() tells, bytesAtLeast(n) is the index's
// share, known before the build.
//
// Thread-safety: const members from many threads. setBlock()/setUniform() of different
// blocks from many threads when each cluster row `a` is written by one thread at a time
// (coded and dense blocks are appended to their row's store). setRaw() is for
// single-threaded use.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <vector>

namespace vtp {

class CapacityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class VisibilityTable {
 public:
  static constexpr std::uint32_t kCluster = 16;
  static constexpr std::uint32_t kBlockCells = kCluster * kCluster;
  static constexpr std::uint32_t kMaskBytes = kBlockCells / 8;
  static constexpr std::uint32_t kCodedBytes = 2 * kMaskBytes;  // a coded block without bytes

  VisibilityTable() = default;
  // All zero (every block uniform 0) in the identity order.
  explicit VisibilityTable(std::uint32_t sphereCount);
  // All zero in the given cluster order: a permutation of 0 .. order.size() - 1. Throws
  // std::invalid_argument when it is not one.
  explicit VisibilityTable(std::vector<std::uint32_t> order);

  std::uint32_t size() const { return n_; }
  double get(std::uint32_t i, std::uint32_t j) const { return dequantise(raw(i, j)); }
  std::uint8_t raw(std::uint32_t i, std::uint32_t j) const;  // 255 on the diagonal
  void set(std::uint32_t i, std::uint32_t j, double v);      // clamps to [0, 1], quantises
  void setRaw(std::uint32_t i, std::uint32_t j, std::uint8_t q);
  // raw(i, j) for every j into out[0 .. size()) (one walk over the blocks of i's cluster).
  void rawRow(std::uint32_t i, std::uint8_t* out) const;

  static std::uint8_t quantise(double v);
  static double dequantise(std::uint8_t q) { return q / 255.0; }

  // --- Blocks ---
  std::uint32_t clusterCount() const { return clusters_; }
  const std::vector<std::uint32_t>& order() const { return order_; }  // position -> sphere
  std::uint32_t position(std::uint32_t sphere) const { return position_[sphere]; }
  std::uint64_t blockCount() const { return entries_.size(); }
  std::uint64_t blockIndex(std::uint32_t a, std::uint32_t b) const;  // a <= b
  bool blockUniform(std::uint32_t a, std::uint32_t b) const;         // either order
  // The value q of every pair of a uniform block (either order), nullopt for a stored one.
  std::optional<std::uint8_t> uniformValue(std::uint32_t a, std::uint32_t b) const;
  // What a block holds, as the GUI draws and counts it: one value, hidden (0) or visible
  // (255) or another; or pair by pair (stored).
  enum class BlockKind { Hidden, Visible, OtherUniform, Stored };
  BlockKind blockKind(std::uint32_t a, std::uint32_t b) const;
  struct BlockCounts {
    std::size_t hidden = 0, visible = 0, otherUniform = 0, stored = 0;
    std::size_t total() const { return hidden + visible + otherUniform + stored; }
  };
  // The kinds of cluster a's blocks with every other cluster (its own block left out).
  BlockCounts blockCounts(std::uint32_t a) const;
  std::uint64_t storedBlocks() const;  // coded or dense
  std::uint64_t storedBytes() const;
  // A block of cells[row * kCluster + column], stored in the smallest of the three forms.
  void setBlock(std::uint32_t a, std::uint32_t b, const std::uint8_t* cells);
  void setUniform(std::uint32_t a, std::uint32_t b, std::uint8_t q);
  void shrinkToFit();  // gives back the stores' spare capacity

  // Bytes held (order, index and mixed blocks); the index's bytes for n spheres, a lower
  // bound on any table of n spheres.
  std::uint64_t bytes() const;
  static std::uint64_t bytesAtLeast(std::uint64_t n);
  // The most spheres whose table's index fits in `bytes`.
  static std::uint64_t maxSpheresWithin(std::uint64_t bytes);

  // The file form (roadmap_file.cpp): index entries (kUniform | q for a uniform block, else
  // the byte offset of the block in its cluster row's store, | kCoded for a coded one) and
  // each cluster row's store, its blocks back to back.
  static constexpr std::uint32_t kUniform = 0x8000'0000u;
  static constexpr std::uint32_t kCoded = 0x4000'0000u;
  using RowStore = std::vector<std::uint8_t>;
  const std::vector<std::uint32_t>& entries() const { return entries_; }
  std::span<const std::uint8_t> rowStore(std::uint32_t a) const { return view_[a]; }
  std::vector<RowStore> rowStores() const;  // copies of every row's store
  // Rebuilds a table from its file form; throws std::invalid_argument naming what is wrong.
  static VisibilityTable fromParts(std::vector<std::uint32_t> order,
                                   std::vector<std::uint32_t> entries,
                                   std::vector<RowStore> rowStores);
  // The same without copying the stores: each row's store stays where it is (in a mapped
  // roadmap file), kept alive by `backing`; a row is copied only when a block of it is set.
  static VisibilityTable fromViews(std::vector<std::uint32_t> order,
                                   std::vector<std::uint32_t> entries,
                                   std::vector<std::span<const std::uint8_t>> rowStores,
                                   std::shared_ptr<const void> backing);

  VisibilityTable(const VisibilityTable& o);
  VisibilityTable& operator=(const VisibilityTable& o);
  VisibilityTable(VisibilityTable&&) noexcept = default;
  VisibilityTable& operator=(VisibilityTable&&) noexcept = default;

  bool operator==(const VisibilityTable& o) const;

 private:
  const std::uint8_t* stored(std::uint32_t a, std::uint32_t e) const {
    return view_[a].data() + (e & ~kCoded);
  }
  RowStore& own(std::uint32_t a);  // row a's store, copied from its view first if need be
  void rebind(std::uint32_t a) { view_[a] = {rows_[a].data(), rows_[a].size()}; }
  void validate() const;
  // fromParts/fromViews: throws std::invalid_argument unless the file form's counts fit.
  void checkParts(std::size_t entryCount, std::size_t rowCount) const;
  static std::uint8_t codedCell(const std::uint8_t* block, std::uint32_t k);
  static std::uint32_t codedSize(const std::uint8_t* block);
  std::uint8_t cell(std::uint32_t a, std::uint32_t e, std::uint32_t k) const {
    if (e & kUniform) return static_cast<std::uint8_t>(e);
    if (e & kCoded) return codedCell(stored(a, e), k);
    return stored(a, e)[k];
  }
  std::uint32_t storedSize(std::uint32_t a, std::uint32_t e) const {
    if (e & kUniform) return 0;
    return (e & kCoded) ? codedSize(stored(a, e)) : kBlockCells;
  }
  void cellsOf(std::uint32_t a, std::uint32_t e, std::uint8_t* out) const;
  void release(std::uint32_t a, std::uint32_t e);  // drops a stored block from row a

  std::uint32_t n_ = 0;
  std::uint32_t clusters_ = 0;
  std::vector<std::uint32_t> order_, position_;
  std::vector<std::uint32_t> entries_;
  // Row a's coded and dense blocks: read through view_[a], which points into rows_[a] when
  // owned_[a], else into `backing_` (a mapped file).
  std::vector<RowStore> rows_;
  std::vector<std::span<const std::uint8_t>> view_;
  std::vector<std::uint8_t> owned_;
  std::shared_ptr<const void> backing_;
};

}  // namespace vtp
