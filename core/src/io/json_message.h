#pragma once
// nlohmann::json's exception text without its "[json.exception.parse_error.101] " prefix,
// for messages that name the file and say what is wrong in words.

#include <nlohmann/json.hpp>
#include <string>

namespace vtp::detail {

inline std::string jsonMessage(const nlohmann::json::exception& e) {
  std::string m = e.what();
  if (m.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = m.find("] ");
    if (end != std::string::npos) m = m.substr(end + 2);
  }
  return m;
}

}  // namespace vtp::detail
