#include "vtp/support/json_checks.h"

#include "json_message.h"

namespace vtp {

std::optional<std::string> jsonReadsOtherwise(const std::string& text) {
  std::string duplicate, nul;
  try {
    (void)detail::parseJsonChecked(text, duplicate, nul);
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;  // not JSON: the caller's parse says why
  }
  if (!nul.empty()) return nul;
  if (!duplicate.empty()) return duplicate;
  return std::nullopt;
}

}  // namespace vtp
