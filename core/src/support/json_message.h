#pragma once
// nlohmann::json's exception text in words (vtp/support/json_error_text.h), and a parse that
// refuses a key written twice (internal to core: scenarios, predicate cases, screenshot text
// sidecars, glTF files).

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "vtp/support/json_error_text.h"

namespace vtp::detail {

inline std::string jsonMessage(const nlohmann::json::exception& e) {
  return jsonErrorText(e.what());
}

// For the readers' refusal of fields they do not know (scenarios, case files): whether
// `key` is one of `known`, and the message that lists them.
inline bool isKnownKey(const std::string& key, std::initializer_list<const char*> known) {
  for (const char* k : known)
    if (key == k) return true;
  return false;
}
inline std::string unknownFieldMessage(std::initializer_list<const char*> known) {
  std::string list;
  for (const char* k : known)
    list += std::string(list.empty() ? "" : ", ") + k;
  return "unknown field (known: " + list + ")";
}

// json::parse that refuses a key written twice in one object: nlohmann keeps the last one
// without a word, so a second "camera_radius" silently replaced the first (the campaign's
// dupkey.json planned with 0.05 where the file said 0.3 first). Returns the duplicate's
// description ("key \"camera_radius\" twice in the same object (inside \"obstacles\")")
// in `duplicate`, or leaves it empty; throws what json::parse throws, and a parse error for
// a NUL byte (nlohmann reads one as the end of the input, so an obstacle written after
// "}\0" was dropped in silence: the eighth hostile campaign) or a NUL in a string or key
// (written \u0000: a message that quoted it was cut there).
// A SAX handler on nlohmann's public SAX interface that builds the document as json::parse
// does (the last of two keys wins there too) and watches the keys: the callback parse it
// replaces rescanned an array's elements after each object in it, quadratic (an array of a
// million empty objects, 3 MB, took 149 s).
class DocumentBuilder {
 public:
  using json = nlohmann::json;
  DocumentBuilder(json& document, std::string& duplicate)
      : document_(document), duplicate_(duplicate) {}
  bool null() { return put(nullptr); }
  bool boolean(bool v) { return put(v); }
  bool number_integer(json::number_integer_t v) { return put(v); }
  bool number_unsigned(json::number_unsigned_t v) { return put(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return put(v); }
  bool string(json::string_t& v) {
    if (v.find('\0') != std::string::npos) return nulInString_ = true, false;
    return put(std::move(v));
  }
  bool binary(json::binary_t& v) { return put(json::binary(std::move(v))); }
  bool start_object(std::size_t) {
    open_.push_back(put(json::object()));
    levels_.emplace_back();
    return true;
  }
  bool key(json::string_t& k) {
    if (k.find('\0') != std::string::npos) return nulInString_ = true, false;
    Level& level = levels_.back();
    if (!level.keys.insert(k).second && duplicate_.empty()) {
      duplicate_ = "key \"" + k + "\" twice in the same object";
      if (levels_.size() > 1 && !levels_[levels_.size() - 2].lastKey.empty())
        duplicate_ += " (inside \"" + levels_[levels_.size() - 2].lastKey + "\")";
    }
    level.lastKey = k;
    member_ = &(*open_.back())[k];
    return true;
  }
  bool end_object() {
    open_.pop_back();
    levels_.pop_back();
    return true;
  }
  bool start_array(std::size_t) {
    open_.push_back(put(json::array()));
    return true;
  }
  bool end_array() {
    open_.pop_back();
    return true;
  }
  template <class Exception>
  bool parse_error(std::size_t, const std::string&, const Exception& e) {
    throw e;  // as json::parse throws it (parse_error, or out_of_range for 1e400)
  }
  bool nulInString() const { return nulInString_; }

 private:
  // The value in its place: the document, the open array's next element, or the open
  // object's member named by the last key. Returns where it went.
  json* put(json v) {
    if (open_.empty()) {
      document_ = std::move(v);
      return &document_;
    }
    if (open_.back()->is_array()) {
      open_.back()->push_back(std::move(v));
      return &open_.back()->back();
    }
    *member_ = std::move(v);
    return member_;
  }
  struct Level {
    std::set<std::string> keys;
    std::string lastKey;
  };
  json& document_;
  std::string& duplicate_;
  std::vector<json*> open_;    // the arrays and objects open at this point of the text
  std::vector<Level> levels_;  // the open objects' keys
  json* member_ = nullptr;     // where the open object's next value goes
  bool nulInString_ = false;
};

// Where a NUL byte is, as "line L, column C".
inline std::string lineAndColumn(const std::string& text, std::size_t at) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// A NUL byte in the text, in words, or empty.
inline std::string nulByteProblem(const std::string& text) {
  const std::size_t at = text.find('\0');
  if (at == std::string::npos) return {};
  return "a NUL byte at " + lineAndColumn(text, at) +
         ": not JSON text (a reader would stop there and drop the rest)";
}

// The parse with its checks; `nul` gets a NUL's description (then the result is null).
inline nlohmann::json parseJsonChecked(const std::string& text, std::string& duplicate,
                                       std::string& nul) {
  duplicate.clear();
  nul = nulByteProblem(text);
  if (!nul.empty()) return nullptr;
  nlohmann::json document;
  DocumentBuilder sax(document, duplicate);
  if (!nlohmann::json::sax_parse(text, &sax) && sax.nulInString()) {
    // The first \u0000 that is an escape (its backslash not itself escaped).
    std::size_t at = text.find("\\u0000");
    while (at != std::string::npos) {
      std::size_t backslashes = 0;
      while (at > backslashes && text[at - backslashes - 1] == '\\')
        ++backslashes;
      if (backslashes % 2 == 0) break;
      at = text.find("\\u0000", at + 1);
    }
    nul = "a NUL (\\u0000) in a string or key at " + lineAndColumn(text, at) + ": not allowed";
    return nullptr;
  }
  return document;
}

inline nlohmann::json parseJsonOnce(const std::string& text, std::string& duplicate) {
  std::string nul;
  nlohmann::json document = parseJsonChecked(text, duplicate, nul);
  if (!nul.empty()) throw nlohmann::json::parse_error::create(101, 0, nul, nullptr);
  return document;
}

}  // namespace vtp::detail
