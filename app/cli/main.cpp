// `vtp`: the command-line face of VTP Studio. Thin: options in, one subcommand function
// out; everything it computes comes from vtp_core (and vtp_widgets for `compare`).

#include <CLI/CLI.hpp>
#include <iostream>

#include "compare_command.h"
#include "exit_codes.h"
#include "predicate_command.h"

#ifndef VTP_VERSION
#define VTP_VERSION "unknown"
#endif

namespace {

constexpr const char* kPredicateHelp =
    "Test connection volumes against obstacle balls with every strategy (thesis ch. 3).\n"
    "  vtp predicate CASES.json           print every strategy's verdict as JSON\n"
    "  vtp predicate --demo               the same on the built-in example cases\n"
    "  vtp predicate --random N --seed S  write N random cases in the input schema\n"
    "Schema: issue 2, section 3 ({\"cases\": [...]} in, {\"results\": [...]} out).\n"
    "Exit code 0 on success, 2 on a missing or malformed file (the message names the case "
    "and the field).";

constexpr const char* kCompareHelp =
    "Compare two screenshots with the screenshot tests' metric (vtkImageDifference,\n"
    "threshold 0, ThresholdedError). Prints the score. Exit code 0 within the threshold,\n"
    "1 beyond it, 2 on an error (missing file, size mismatch).";

void addPredicate(CLI::App& app, vtp::cli::PredicateOptions& o) {
  CLI::App* cmd = app.add_subcommand("predicate", kPredicateHelp);
  auto* file = cmd->add_option("cases", o.casesPath, "Cases file (JSON) to evaluate")
                   ->type_name("CASES.json");
  auto* demo = cmd->add_flag("--demo", o.demo, "Evaluate the built-in example cases");
  auto* random = cmd->add_option("--random", o.randomCount,
                                 "Write N random cases instead of evaluating (case i is "
                                 "randomCase(S * 1000003 + i, K))")
                     ->type_name("N")
                     ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", o.seed, "Seed of the random cases")
      ->type_name("S")
      ->capture_default_str()
      ->needs(random);
  cmd->add_option("--kind", o.kind, "Kind of the random cases (default: any connection kind)")
      ->type_name("K")
      ->check(CLI::IsMember({"point-point", "point-circle", "circle-circle", "segment-frustum"}))
      ->needs(random);
  cmd->add_flag("--print-cases", o.printCases,
                "Print the cases (input schema) instead of evaluating them, e.g. "
                "`vtp predicate --demo --print-cases > my_cases.json`")
      ->excludes(random);
  cmd->add_option("--out", o.outPath, "Write to FILE (atomically) instead of standard output")
      ->type_name("FILE");
  file->excludes(demo)->excludes(random);
  demo->excludes(random);
  cmd->callback([file, demo, random] {
    if (file->count() + demo->count() + random->count() == 0) {
      throw CLI::RequiredError("one of CASES.json, --demo or --random");
    }
  });
}

void addCompare(CLI::App& app, vtp::cli::CompareOptions& o) {
  CLI::App* cmd = app.add_subcommand("compare", kCompareHelp);
  cmd->add_option("a", o.imageA, "First image")->type_name("A.png")->required();
  cmd->add_option("b", o.imageB, "Second image")->type_name("B.png")->required();
  cmd->add_option("--threshold", o.threshold,
                  "Largest ThresholdedError that passes (default: the screenshot tests' "
                  "default)")
      ->type_name("T")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--diff", o.diffPath, "Write the difference image to D.png")->type_name("D.png");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vtp: the command-line tool of VTP Studio (visibility transition planning)."};
  app.set_version_flag("--version", std::string("vtp ") + VTP_VERSION);
  app.require_subcommand(1);
  app.footer("Run `vtp SUBCOMMAND --help` for the options of one subcommand.");

  vtp::cli::PredicateOptions predicate;
  vtp::cli::CompareOptions compare;
  addPredicate(app, predicate);
  addCompare(app, compare);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // Help and version exit 0; every usage error is exit code 2.
    return code == 0 ? vtp::cli::kExitOk : vtp::cli::kExitError;
  }

  if (app.got_subcommand("predicate")) {
    return vtp::cli::runPredicate(predicate, std::cout, std::cerr);
  }
  return vtp::cli::runCompare(compare, std::cout, std::cerr);
}
