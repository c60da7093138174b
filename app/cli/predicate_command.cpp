#include "predicate_command.h"

#include <filesystem>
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
    emit(options, toJson(results), out);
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
