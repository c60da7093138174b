#include "predicate_command.h"

#include <cstdio>
#include <filesystem>
#include <iterator>
#include <ostream>
#include <vector>

#include "demo_cases.h"
#include "error_text.h"
#include "exit_codes.h"
#include "vtp/geometry/predicate_case.h"
#include "vtp/geometry/random_cases.h"
#include "vtp/io/predicate_json.h"

namespace vtp::cli {
namespace {

std::vector<PredicateCase> randomCases(const PredicateOptions& o) {
  std::optional<CaseKind> kind;
  if (!o.kind.empty()) {
    kind = caseKindFromName(o.kind);
    if (!kind) throw InputError("unknown case kind \"" + o.kind + "\"");
  }
  const int count = o.randomCount.value_or(0);
  std::vector<PredicateCase> cases;
  cases.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    const std::uint64_t caseSeed = o.seed * 1'000'003ULL + static_cast<std::uint64_t>(i);
    PredicateCase c = randomCase(caseSeed, kind);
    // Ids name the replay: case i of seed S.
    if (c.id.empty()) {
      c.id.append("s").append(std::to_string(o.seed)).append("-").append(std::to_string(i));
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<PredicateCase> fileCases(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError("\"" + path + "\": no such file");
  return readPredicateCases(path);
}

std::vector<PredicateCase> loadCases(const PredicateOptions& o) {
  if (o.randomCount) return randomCases(o);
  if (o.demo) {
    try {
      return parsePredicateCases(std::string(demoCasesJson()));
    } catch (const InputError& e) {
      throw InputError(std::string("built-in demo cases: ") + e.what());
    }
  }
  return fileCases(o.casesPath);
}

void emit(const PredicateOptions& o, const std::string& text, std::ostream& out) {
  if (o.outPath.empty()) {
    out << text;
    if (!text.empty() && text.back() != '\n') out << '\n';
  } else {
    writeFileAtomically(o.outPath, text);
  }
}

// For a statistics exercise: per strategy, how many connection cases it calls a hit; per
// pair of strategies, how many cases both judge and judge differently.
std::string tallyText(const std::vector<PredicateResult>& results) {
  constexpr int n = static_cast<int>(std::size(kAllStrategies));
  std::size_t connections = 0, frusta = 0;
  std::size_t judged[n] = {}, hits[n] = {}, differ[n][n] = {};
  for (const PredicateResult& r : results) {
    if (r.kind == CaseKind::SegmentFrustum) {
      ++frusta;
      continue;
    }
    ++connections;
    for (int a = 0; a < n; ++a) {
      const auto va = verdictOf(r, kAllStrategies[a]);
      if (!va) continue;
      ++judged[a];
      hits[a] += *va ? 1 : 0;
      for (int b = a + 1; b < n; ++b)
        differ[a][b] += strategiesDisagree(r, kAllStrategies[a], kAllStrategies[b]) ? 1 : 0;
    }
  }
  char line[160];
  std::string t =
      std::to_string(connections) + (connections == 1 ? " connection case" : " connection cases");
  if (frusta > 0)
    t += " (and " + std::to_string(frusta) +
         (frusta == 1 ? " segment-frustum case" : " segment-frustum cases") + ", not tallied)";
  t += "\n\nstrategy    cases judged    hits\n";
  for (int a = 0; a < n; ++a) {
    std::snprintf(line, sizeof line, "%-10s  %12zu  %6zu\n",
                  std::string(name(kAllStrategies[a])).c_str(), judged[a], hits[a]);
    t += line;
  }
  t += "\ndisagreements (cases both strategies judge, with different verdicts)\n";
  std::snprintf(line, sizeof line, "%-10s", "");
  t += line;
  for (int b = 1; b < n; ++b) {
    std::snprintf(line, sizeof line, "  %9s", std::string(name(kAllStrategies[b])).c_str());
    t += line;
  }
  t += "\n";
  for (int a = 0; a + 1 < n; ++a) {
    std::snprintf(line, sizeof line, "%-10s", std::string(name(kAllStrategies[a])).c_str());
    t += line;
    for (int b = 1; b < n; ++b) {
      if (b <= a)
        std::snprintf(line, sizeof line, "  %9s", "");
      else
        std::snprintf(line, sizeof line, "  %9zu", differ[a][b]);
      t += line;
    }
    t += "\n";
  }
  return t;
}

}  // namespace

int runPredicate(const PredicateOptions& options, std::ostream& out, std::ostream& err) {
  try {
    if (!options.outPath.empty()) requireOutputPath(options.outPath, "--out", {options.casesPath});
    const std::vector<PredicateCase> cases = loadCases(options);
    // Random cases are written, never evaluated: `vtp predicate FILE` does that.
    if (options.randomCount || options.printCases) {
      emit(options, toJson(cases), out);
      return kExitOk;
    }
    std::vector<PredicateResult> results;
    results.reserve(cases.size());
    for (const PredicateCase& c : cases)
      results.push_back(evaluate(c));
    emit(options, options.tally ? tallyText(results) : toJson(results), out);
    if (!options.check) return kExitOk;
    int unmet = 0, claimed = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (cases[i].expect.empty()) continue;
      ++claimed;
      for (const std::string& u : unmetClaims(cases[i].expect, results[i])) {
        err << "vtp predicate: case \"" << cases[i].id << "\": " << u << '\n';
        ++unmet;
      }
    }
    if (claimed == 0) {
      err << "vtp predicate: --check: no case states claims (\"expect\")\n";
      return kExitError;
    }
    if (unmet > 0) return kExitDifferent;
    err << "vtp predicate: every claim of " << claimed << (claimed == 1 ? " case" : " cases")
        << " holds\n";
    return kExitOk;
  } catch (const std::exception& e) {
    err << "vtp predicate: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
