#pragma once
// Roadmap files (SPEC 2.5): a versioned, checksummed little-endian binary format.
//
// Layout (version 3):
//   header, 64 bytes
//     0  char[8]  magic "VTPROADM"
//     8  u32      format version                  } offsets 0..15 are the same in every
//     12 u32      header size (64)                } version, so any reader can tell them
//     16 u64      scene hash (TriangleMesh::hash())
//     24 u64      payload size in bytes
//     32 u32      section count
//     36 u32      CRC-32 of the payload (IEEE 802.3, as zlib's crc32)
//     40 u8[20]   reserved, zero
//     60 u32      CRC-32 of header bytes 0..59
//   payload: sections, each { u32 tag, u32 0, u64 size, size bytes }; tags:
//     1 PARM  sampler parameters, camera radius, K, k0, domain, both coverage figures
//     2 SPHR  u32 n, n x {f64 x, y, z, r}
//     3 INSR  u32 n, n x {u64 candidate, u32 rejectedBefore, f32 coverage} + sampler counts
//     4 PORT  u32 n, n x {f64 center[3], normal[3], radius, u32 sphereA, sphereB}
//     5 EDGE  u32 n, n x {u32 portalA, portalB, sphere, f64 length}
//     6 COMP  u32 count, u32 n, n x u32 component
//     7 VISI  (version 2) u32 n spheres, then n (n - 1) / 2 bytes, row i contiguous
//     8 VISB  (version 3) the table in blocks (VisibilityTable): u32 n, u32 cluster size 16,
//             n x u32 cluster order, u64 C (C + 1) / 2 block entries for C = ceil(n / 16)
//             clusters, the entries (u32), C x u32 mixed blocks per cluster row, then the
//             mixed blocks row by row, 256 bytes each
//   Unknown tags are skipped, so a version-1 reader reads files with added sections.
//
// Reading checks, in this order, and throws RoadmapFileError with the kind that failed:
// Io (cannot open), Truncated (shorter than the header or header + payload), NotRoadmap
// (magic), Corrupted (header CRC, payload CRC, trailing bytes, malformed section),
// NewerVersion (version > kVersion), OlderVersion (version 1: before usable balls), WrongScene
// (hash differs from the expected one). Writing is atomic: a temporary file in the same folder,
// then rename.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vtp/roadmap/roadmap.h"

namespace vtp {

class RoadmapFileError : public std::runtime_error {
 public:
  enum class Kind { Io, Truncated, NotRoadmap, Corrupted, NewerVersion, OlderVersion, WrongScene };
  RoadmapFileError(Kind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

const char* roadmapFileErrorName(RoadmapFileError::Kind kind);  // "truncated", ...

// Version 2: the spheres are usable balls of the camera radius stored in PARM (SPEC 2.0).
// Version 3: the visibility table in blocks (VISB instead of VISI); version 2 files are still
// read (their dense table is converted). Version 1 files (full spheres, narrow portals
// dropped) are refused as OlderVersion.
inline constexpr std::uint32_t kRoadmapFileVersion = 3;
inline constexpr std::size_t kRoadmapHeaderSize = 64;

// The file's bytes, and back. `source` names the file in messages.
std::string encodeRoadmap(const Roadmap& map);
Roadmap decodeRoadmap(std::string_view bytes, const std::string& source,
                      std::optional<std::uint64_t> expectedSceneHash = std::nullopt);

// Throws RoadmapFileError(Io) when the file cannot be written.
void writeRoadmap(const std::string& path, const Roadmap& map);
// The file is mapped into memory, not copied: the table's blocks are read from it in place
// (VisibilityTable::fromViews) and the mapping lives as long as the table.
Roadmap readRoadmap(const std::string& path,
                    std::optional<std::uint64_t> expectedSceneHash = std::nullopt);

// CRC-32 (IEEE, reflected, as zlib's crc32), exposed for tests.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace vtp
