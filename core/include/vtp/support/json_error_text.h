#pragma once
// nlohmann::json's exception text without its "[json.exception.parse_error.101] " prefix,
// for messages that name the file and say what is wrong in words. Takes e.what(), so the
// callers (core's readers, the studio's shot manifest) need not share nlohmann's types.

#include <string>

namespace vtp {

// A quoted token longer than 40 characters (a 401-digit number) is cut to its first 32
// and its length.
inline std::string jsonErrorText(std::string what) {
  if (what.rfind("[json.exception.", 0) == 0) {
    const std::size_t end = what.find("] ");
    if (end != std::string::npos) what.erase(0, end + 2);
  }
  for (std::size_t open = what.find('\''); open != std::string::npos;) {
    const std::size_t close = what.find('\'', open + 1);
    if (close == std::string::npos) break;
    const std::size_t length = close - open - 1;
    if (length > 40) {
      const std::string cut =
          what.substr(open + 1, 32) + "...' (" + std::to_string(length) + " characters)";
      what.replace(open + 1, length + 1, cut);
      open = what.find('\'', open + 1 + cut.size());
    } else {
      open = what.find('\'', close + 1);
    }
  }
  return what;
}

}  // namespace vtp
