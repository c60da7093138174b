#pragma once
// `vtp predicate`: evaluates predicate cases with every strategy (README.md, "Predicate case
// schema"), or writes seeded random cases in the same schema.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

namespace vtp::cli {

struct PredicateOptions {
  // Exactly one source: a cases file, the built-in demo cases, or random cases.
  std::string casesPath;
  bool demo = false;
  std::optional<int> randomCount;
  std::uint64_t seed = 1;   // random: case i is randomCase(seed * 1'000'003 + i, kind)
  std::string kind;         // random: a case kind name; empty for any connection kind
  bool printCases = false;  // print the cases (input schema) instead of evaluating them
  std::string outPath;      // empty: standard output
  bool check = false;       // check every case's claims ("expect"); exit 1 if one fails
  bool tally = false;       // a table of hits and disagreements instead of the verdicts
};

// Runs the subcommand; returns kExitOk, kExitDifferent when --check finds an unmet claim
// (each named on err), or kExitError after a message on err.
int runPredicate(const PredicateOptions& options, std::ostream& out, std::ostream& err);

}  // namespace vtp::cli
