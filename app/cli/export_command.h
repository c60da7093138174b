#pragma once
// `vtp export MAP --json OUT`: a roadmap file as JSON (issue 3, section 5).

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace vtp::cli {

struct ExportOptions {
  std::string mapPath;
  std::string jsonPath;
  std::optional<std::uint64_t> pairs;  // that many distinct random pairs; all without
  std::uint64_t seed = 1;
};

int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
