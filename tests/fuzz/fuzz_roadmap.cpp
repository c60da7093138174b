// libFuzzer harness: the roadmap file reader (io/roadmap_file.h) on arbitrary bytes. Every
// input either decodes into a roadmap whose cross-references hold, or is refused with a
// RoadmapFileError; anything else (a crash, a sanitizer report, another exception) is a bug.
// Inputs whose first byte is odd are read as they are; the others get valid checksums first
// (payload size, payload CRC and header CRC rewritten), so that mutations inside a section
// reach its reader instead of stopping at the checksum.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "vtp/io/roadmap_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes(reinterpret_cast<const char*>(data), size);
  if (size > vtp::kRoadmapHeaderSize && (data[0] & 1u) == 0) {
    bytes[0] = 'V';  // the magic's first byte, even
    const std::uint64_t payload = size - vtp::kRoadmapHeaderSize;
    std::memcpy(bytes.data() + 12, "\x40\0\0\0", 4);  // header size 64
    std::memcpy(bytes.data() + 24, &payload, 8);
    const std::uint32_t crc = vtp::crc32(bytes.data() + vtp::kRoadmapHeaderSize, payload);
    std::memcpy(bytes.data() + 36, &crc, 4);
    const std::uint32_t header = vtp::crc32(bytes.data(), vtp::kRoadmapHeaderSize - 4);
    std::memcpy(bytes.data() + vtp::kRoadmapHeaderSize - 4, &header, 4);
  }
  try {
    const vtp::Roadmap map = vtp::decodeRoadmap(bytes, "fuzz.vtpmap");
    // What the planner relies on after a successful read.
    for (const vtp::Portal& p : map.portals)
      if (p.sphereA >= map.spheres.size() || p.sphereB >= map.spheres.size()) std::abort();
    for (const std::uint32_t c : map.component)
      if (c >= map.componentCount) std::abort();
    // The table answers every lookup and row of a file it accepted.
    const std::uint32_t n = map.visibility.size();
    if (n > 0) {
      std::vector<std::uint8_t> row(n);
      for (std::uint32_t i = 0; i < n; i += 1 + n / 8) {
        map.visibility.rawRow(i, row.data());
        for (std::uint32_t j = 0; j < n; ++j)
          if (row[j] != map.visibility.raw(i, j) || row[j] != map.visibility.raw(j, i))
            std::abort();
      }
    }
  } catch (const vtp::RoadmapFileError&) {
  }
  return 0;
}
