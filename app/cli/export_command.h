#pragma once
// `vtp export MAP --json OUT`: a roadmap file as JSON (issue 3, section 5).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace vtp::cli {

// At most this many visibility pairs in one export (about 0.5 GB of JSON in memory): all
// pairs of a roadmap up to about 3,160 spheres, a --pairs sample beyond.
inline constexpr std::uint64_t kMaxExportPairs = 5'000'000;

struct ExportOptions {
  std::string mapPath;
  std::string jsonPath;
  std::optional<std::uint64_t> pairs;  // that many distinct random pairs; all without
  std::uint64_t seed = 1;
};

int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
