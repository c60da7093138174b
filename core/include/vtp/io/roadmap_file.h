#pragma once
// Roadmap files (SPEC 2.5): a versioned, checksummed little-endian binary format, written
// atomically (a temporary file in the same folder, then rename) and read with every check
// below; a failed check throws RoadmapFileError naming its kind. The byte layout of each
// version and the order of the checks are in docs/roadmap.md ("The roadmap file").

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

// Throws RoadmapFileError(Io) when the file cannot be written. With replace false, a file
// of that name made while this one was written is kept and false returned
// (AtomicFile::commit(Keep)).
bool writeRoadmap(const std::string& path, const Roadmap& map, bool replace = true);
// The file is mapped into memory, not copied: the table's blocks are read from it in place
// (VisibilityTable::fromViews) and the mapping lives as long as the table.
Roadmap readRoadmap(const std::string& path,
                    std::optional<std::uint64_t> expectedSceneHash = std::nullopt);

// CRC-32 (IEEE, reflected, as zlib's crc32), exposed for tests.
std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc = 0);

}  // namespace vtp
