#include "vtp/support/json_checks.h"

#include "json_message.h"

namespace vtp {

std::optional<std::string> jsonReadsOtherwise(const std::string& text) {
  std::string duplicate;
  try {
    (void)detail::parseJsonOnce(text, duplicate);
  } catch (const nlohmann::json::parse_error& e) {
    const std::string what = detail::jsonMessage(e);
    if (what.find("a NUL") != std::string::npos) return what;
    return std::nullopt;  // not JSON: the caller's parse says why
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
  if (!duplicate.empty()) return duplicate;
  return std::nullopt;
}

}  // namespace vtp
