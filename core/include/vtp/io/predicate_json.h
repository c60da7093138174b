#pragma once
// The predicate case schema (README.md, "Predicate case schema") as JSON text. Errors name the case
// and the field: `case "a": field "ball.radius": expected a non-negative number`.

#include <stdexcept>
#include <string>
#include <vector>

#include "vtp/geometry/predicate_case.h"
#include "vtp/support/file_paths.h"
#include "vtp/support/input_error.h"

namespace vtp {

// Throws InputError on malformed JSON, missing or ill-typed fields, NaN or infinite
// numbers, zero normals, negative radii.
std::vector<PredicateCase> parsePredicateCases(const std::string& jsonText);
std::vector<PredicateCase> readPredicateCases(const std::string& path);

std::string toJson(const std::vector<PredicateCase>& cases);
std::string toJson(const std::vector<PredicateResult>& results);

}  // namespace vtp
