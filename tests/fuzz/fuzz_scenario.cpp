// libFuzzer harness: the scenario parser (io/scenario.h) on arbitrary text. Every input is
// a scenario within the documented limits or an InputError naming the field.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "vtp/io/scenario.h"
#include "vtp/support/input_limits.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const vtp::Scenario s = vtp::parseScenario(text, "", "fuzz.json");
    for (const vtp::Vec3& p : {s.focus, s.start, s.goal})
      if (!(std::abs(p.x) <= vtp::kMaxCoordinate && std::abs(p.y) <= vtp::kMaxCoordinate &&
            std::abs(p.z) <= vtp::kMaxCoordinate))
        std::abort();
    if (!(s.alpha >= 0.0 && s.alpha <= vtp::kMaxAlpha)) std::abort();
    (void)vtp::toJson(s);  // what the GUI writes back
  } catch (const vtp::InputError&) {
  }
  return 0;
}
