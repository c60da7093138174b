#pragma once
// Checks of a JSON text that nlohmann::json's parse lets through, for readers outside core
// that parse with nlohmann themselves (the studio's shot manifest): no nlohmann type here.

#include <optional>
#include <string>

namespace vtp {

// What json::parse would read otherwise than written: a key twice in one object (the last
// one wins in silence), a NUL byte (the parse stops there and drops the rest) or a NUL in a
// string (a message quoting it is cut there). Returns the problem in words, or nothing
// (also for a text that is not JSON: the caller's parse says why).
std::optional<std::string> jsonReadsOtherwise(const std::string& text);

}  // namespace vtp
