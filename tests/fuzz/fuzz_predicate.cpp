// libFuzzer harness: the predicate case parser (io/predicate_json.h) on arbitrary text,
// then every strategy's verdict on each case it accepts (geometry/predicate_case.h): the
// predicates must answer any case within the documented limits.
#include <cstddef>
#include <cstdint>
#include <string>

#include "vtp/io/predicate_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const std::vector<vtp::PredicateCase> cases = vtp::parsePredicateCases(text);
    std::vector<vtp::PredicateResult> results;
    for (std::size_t i = 0; i < cases.size() && i < 16; ++i)
      results.push_back(vtp::evaluate(cases[i]));
    (void)vtp::toJson(results);
  } catch (const vtp::InputError&) {
  }
  return 0;
}
