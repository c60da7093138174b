#pragma once
// nlohmann::json's exception text without its "[json.exception.parse_error.101] " prefix,
// for messages that name the file and say what is wrong in words. Takes e.what(), so the
// callers (core's readers, the studio's shot manifest) need not share nlohmann's types.

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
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

namespace detail {

// Calls f(i, line, column) for each character of the JSON text outside its strings (a
// backslash's next character skipped), until f returns a message; f may move i past what
// it read. The text need not be valid JSON.
template <typename F>
std::optional<std::string> scanOutsideStrings(const std::string& text, F&& f) {
  bool inString = false;
  std::size_t line = 1, lineStart = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      lineStart = i + 1;
    }
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (std::optional<std::string> m = f(i, line, i - lineStart + 1)) {
      return m;
    }
  }
  return std::nullopt;
}

}  // namespace detail

// A number of the JSON text outside double range: one that underflows (1e-400), which the
// JSON parser reads as 0 without a word (alpha 1e-400 became 0), or overflows (1e400),
// which it refuses without saying where. Returns "the number 1e-400 at line L, column C
// ..." or nothing. Strings are skipped; the text need not be valid JSON.
inline std::optional<std::string> jsonNumberOutOfRange(const std::string& text) {
  return detail::scanOutsideStrings(
      text,
      [&](std::size_t& i, std::size_t line, std::size_t column) -> std::optional<std::string> {
        const char c = text[i];
        if (!(c == '-' || (c >= '0' && c <= '9'))) return std::nullopt;
        std::size_t end = i + 1;
        bool nonzero = c >= '1' && c <= '9', exponent = false;
        while (end < text.size()) {
          const char d = text[end];
          if (d == 'e' || d == 'E') exponent = true;
          if (!exponent && d >= '1' && d <= '9') nonzero = true;
          if (!((d >= '0' && d <= '9') || d == '.' || d == 'e' || d == 'E' || d == '+' || d == '-'))
            break;
          ++end;
        }
        if (nonzero && end - i < 400) {
          const std::string token = text.substr(i, end - i);
          errno = 0;
          const double v = std::strtod(token.c_str(), nullptr);
          const std::string where = "the number " + token.substr(0, 32) + " at line " +
                                    std::to_string(line) + ", column " + std::to_string(column);
          if (exponent && v == 0.0 && errno == ERANGE)
            return where +
                   " is below double range (it would be read as 0); write 0 or a larger number";
          if (errno == ERANGE && (v == HUGE_VAL || v == -HUGE_VAL))
            return where + " is beyond double range (about 1.8e308)";
        }
        i = end - 1;
        return std::nullopt;
      });
}

// How deep arrays and objects may nest in the files the tools read: theirs nest 4 deep.
inline constexpr int kMaxJsonDepth = 256;

// The first bracket that opens level kMaxJsonDepth + 1: "nested deeper than 256 levels (at
// line L, column C)", or nothing. The JSON parser builds a value per level, about 76 bytes
// per byte of "[[[[...": a 50 MB file took 3.7 GB and 17 s before it failed (the fourth
// hostile campaign); this scan takes no memory. Strings are skipped; the text need not be
// valid JSON.
inline std::optional<std::string> jsonNestedTooDeep(const std::string& text) {
  int depth = 0;
  return detail::scanOutsideStrings(
      text,
      [&](std::size_t& i, std::size_t line, std::size_t column) -> std::optional<std::string> {
        const char c = text[i];
        if (c == ']' || c == '}') --depth;
        if ((c == '[' || c == '{') && ++depth > kMaxJsonDepth)
          return "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels (at line " +
                 std::to_string(line) + ", column " + std::to_string(column) + ")";
        return std::nullopt;
      });
}

}  // namespace vtp
