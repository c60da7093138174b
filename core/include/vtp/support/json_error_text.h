#pragma once
// nlohmann::json's exception text without its "[json.exception.parse_error.101] " prefix,
// for messages that name the file and say what is wrong in words. Takes e.what(), so the
// callers (core's readers, the studio's shot manifest) need not share nlohmann's types.

#include <string>

namespace vtp {

inline std::string jsonErrorText(std::string what) {
  if (what.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = what.find("] ");
    if (end != std::string::npos) what.erase(0, end + 2);
  }
  return what;
}

}  // namespace vtp
