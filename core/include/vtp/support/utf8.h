#pragma once
// Characters (Unicode code points) of a UTF-8 string, for limits stated in characters: a
// bookmark name of 30 CJK characters is 90 bytes. Counts the bytes that do not continue a
// sequence (10xxxxxx); the JSON parser has already refused invalid UTF-8.

#include <cstddef>
#include <string_view>

namespace vtp {

inline std::size_t utf8Characters(std::string_view text) {
  std::size_t n = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++n;
  return n;
}

}  // namespace vtp
