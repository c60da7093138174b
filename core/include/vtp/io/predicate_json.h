#pragma once
// The predicate case schema (README.md, "Predicate case schema") as JSON text. Errors name the case
// and the field: `case "a": field "ball.radius": expected a non-negative number`.

#include <stdexcept>
#include <string>
#include <vector>

#include "vtp/geometry/predicate_case.h"

namespace vtp {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError on malformed JSON, missing or ill-typed fields, NaN or infinite
// numbers, zero normals, negative radii.
std::vector<PredicateCase> parsePredicateCases(const std::string& jsonText);
std::vector<PredicateCase> readPredicateCases(const std::string& path);

std::string toJson(const std::vector<PredicateCase>& cases);
std::string toJson(const std::vector<PredicateResult>& results);

// Writes text to path atomically (temporary file in the same folder, then rename).
// Throws InputError naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace vtp
