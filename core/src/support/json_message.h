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
// in `duplicate`, or leaves it empty; throws what json::parse throws.
inline nlohmann::json parseJsonOnce(const std::string& text, std::string& duplicate) {
  struct Level {
    std::set<std::string> keys;
    std::string lastKey;
  };
  std::vector<Level> levels;  // the objects open at this point of the text
  duplicate.clear();
  const nlohmann::json::parser_callback_t check = [&](int, nlohmann::json::parse_event_t event,
                                                      nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) {
      levels.emplace_back();
    } else if (event == Event::object_end) {
      if (!levels.empty()) levels.pop_back();
    } else if (event == Event::key && !levels.empty()) {
      const std::string key = parsed.get<std::string>();
      if (!levels.back().keys.insert(key).second && duplicate.empty()) {
        duplicate = "key \"" + key + "\" twice in the same object";
        if (levels.size() > 1 && !levels[levels.size() - 2].lastKey.empty())
          duplicate += " (inside \"" + levels[levels.size() - 2].lastKey + "\")";
      }
      levels.back().lastKey = key;
    }
    return true;
  };
  return nlohmann::json::parse(text, check);
}

}  // namespace vtp::detail
