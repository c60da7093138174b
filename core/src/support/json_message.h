#pragma once
// nlohmann::json's exception text in words (vtp/support/json_error_text.h), and a parse that
// refuses a key written twice (internal to core: scenarios, predicate cases, screenshot text
// sidecars, glTF files).

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "vtp/support/json_error_text.h"

namespace vtp::detail {

inline std::string jsonMessage(const nlohmann::json::exception& e) {
  return jsonErrorText(e.what());
}

// json::parse that refuses a key written twice in one object: nlohmann keeps the last one
// without a word, so a second "camera_radius" silently replaced the first (the campaign's
// dupkey.json planned with 0.05 where the file said 0.3 first). Returns the duplicate's
// description ("key \"camera_radius\" twice in the same object (inside \"obstacles\")")
// in `duplicate`, or leaves it empty; throws what json::parse throws, and a parse error for
// a NUL byte: nlohmann reads one as the end of the input, so an obstacle written after
// "}\0" was dropped in silence (the eighth hostile campaign).
// A SAX parser that builds the document as json::parse does and watches the keys: the
// callback parse it replaces rescans an array's elements after each object in it, quadratic
// (an array of a million empty objects, 3 MB, took 149 s).
class DuplicateKeyParser : public nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
 public:
  using Base = nlohmann::detail::json_sax_dom_parser<nlohmann::json>;
  DuplicateKeyParser(nlohmann::json& document, std::string& duplicate)
      : Base(document, true), duplicate_(duplicate) {}
  bool start_object(std::size_t n) {
    levels_.emplace_back();
    return Base::start_object(n);
  }
  bool end_object() {
    if (!levels_.empty()) levels_.pop_back();
    return Base::end_object();
  }
  // A NUL in a string or key (written \u0000) is refused too: a message that quotes it
  // was cut there ("unknown strategy \"hull").
  bool string(std::string& v) { return v.find('\0') == std::string::npos && Base::string(v); }
  bool key(std::string& k) {
    if (k.find('\0') != std::string::npos) return false;
    if (!levels_.empty()) {
      if (!levels_.back().keys.insert(k).second && duplicate_.empty()) {
        duplicate_ = "key \"" + k + "\" twice in the same object";
        if (levels_.size() > 1 && !levels_[levels_.size() - 2].lastKey.empty())
          duplicate_ += " (inside \"" + levels_[levels_.size() - 2].lastKey + "\")";
      }
      levels_.back().lastKey = k;
    }
    return Base::key(k);
  }

 private:
  struct Level {
    std::set<std::string> keys;
    std::string lastKey;
  };
  std::vector<Level> levels_;  // the objects open at this point of the text
  std::string& duplicate_;
};

// The parse error for a NUL at byte `at`: a raw one ends the text for nlohmann's reader
// (a NUL is never JSON text, not even in a string), and an escaped one in a string cut the
// messages that quote the string.
[[noreturn]] inline void refuseNul(const std::string& text, std::size_t at, const char* subject,
                                   const char* why) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  throw nlohmann::json::parse_error::create(101, at + 1,
                                            std::string(subject) + " at line " +
                                                std::to_string(line) + ", column " +
                                                std::to_string(column) + ": " + why,
                                            nullptr);
}

inline nlohmann::json parseJsonOnce(const std::string& text, std::string& duplicate) {
  duplicate.clear();
  if (const std::size_t at = text.find('\0'); at != std::string::npos)
    refuseNul(text, at, "a NUL byte",
              "not JSON text (a reader would stop there and drop the rest)");
  nlohmann::json root;
  DuplicateKeyParser sax(root, duplicate);
  if (!nlohmann::json::sax_parse(text, &sax)) {   // a string or key with a NUL (else it throws)
    const std::size_t at = text.find("\\u0000");  // the first (JSON's \u is lowercase)
    refuseNul(text, at == std::string::npos ? 0 : at, "a NUL (\\u0000) in a string", "not allowed");
  }
  return root;
}

}  // namespace vtp::detail
