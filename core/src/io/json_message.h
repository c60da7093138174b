#pragma once
// nlohmann::json's exception text in words (vtp/support/json_error_text.h).

#include <nlohmann/json.hpp>
#include <string>

#include "vtp/support/json_error_text.h"

namespace vtp::detail {

inline std::string jsonMessage(const nlohmann::json::exception& e) {
  return jsonErrorText(e.what());
}

}  // namespace vtp::detail
