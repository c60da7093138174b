#pragma once
// The example cases built into the `vtp` binary (`vtp predicate --demo`), one of each kind,
// so the tool can be tried on a fresh machine without any file.

#include <string_view>

namespace vtp::cli {

// The cases as JSON text in the schema of `vtp predicate` (README.md, "Predicate case schema").
std::string_view demoCasesJson();

}  // namespace vtp::cli
