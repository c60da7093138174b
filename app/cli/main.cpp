// `vtp`: the command-line face of VTP Studio. Thin: options in, one subcommand function
// out; everything it computes comes from vtp_core.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include "bench_rays_command.h"
#include "bench_table_command.h"
#include "build_command.h"
#include "compare_command.h"
#include "compare_dir_command.h"
#include "exit_codes.h"
#include "export_command.h"
#include "plan_command.h"
#include "predicate_command.h"

#ifndef VTP_VERSION
#define VTP_VERSION "unknown"
#endif

namespace {

// --threads beyond this is refused up front (TBB crashes when asked for 100,000 threads).
constexpr int kMaxThreads = 256;

// A number for a length, a fraction or a time: finite and not subnormal (below 2.2e-308,
// as the scenario reader refuses them; "write 0" where 0 is allowed), and not empty (CLI11
// took "" for "not given"). The ranges are checked by the commands, which name the option.
const CLI::Validator kNormalNumber(
    [](std::string& text) -> std::string {
      if (text.empty()) return "needs a number (an empty value is not one)";
      // strtod and CLI11 read "0x10" as 16 and "inf" or "nan" as numbers: decimal only.
      if (text.find_first_of("xXpP") != std::string::npos ||
          text.find_first_not_of("0123456789+-.eE") != std::string::npos)
        return "\"" + text.substr(0, 24) + "\" is not a decimal number";
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(text.c_str(), &end);
      if (end == text.c_str() || *end != 0) return {};  // CLI11's own message follows
      // "1e-400" underflows to 0 (ERANGE): it is no more 0 than 1e-300 is.
      if (v == 0.0 && errno == ERANGE)
        return "\"" + text.substr(0, 24) +
               "\" is below the smallest number (2.2e-308) and would be read as 0: write 0 or a "
               "larger number";
      if (std::isfinite(v) && (v == 0.0 || std::isnormal(v))) return {};
      return std::isfinite(v) ? "\"" + text.substr(0, 24) +
                                    "\" is subnormal (below 2.2e-308): write 0 or a larger number"
                              : "\"" + text.substr(0, 24) + "\" is not a finite number";
    },
    "NUMBER");

// Digits as written, no leading zero (CLI11 reads "010" as octal 8), optionally a sign.
bool wholeNumberText(const std::string& text, bool sign) {
  const std::size_t from = sign && text.size() > 1 && text[0] == '-' ? 1 : 0;
  bool ok = text.size() > from && (text.size() == from + 1 || text[from] != '0');
  for (std::size_t i = from; i < text.size(); ++i)
    ok = ok && text[i] >= '0' && text[i] <= '9';
  return ok;
}

// A whole number before a Range check: CLI11 said "1e3" was "not in range 0 to 65536".
const CLI::Validator kWholeNumber(
    [](std::string& text) -> std::string {
      if (wholeNumberText(text, true) && text.size() <= 12) return {};
      if (wholeNumberText(text, true))  // digits, but more than any limit allows
        return "the number " + text.substr(0, 24) + (text.size() > 24 ? "..." : "") +
               " is too large (at most 12 digits)";
      return "expected a whole number (digits, no leading zeros), not \"" + text.substr(0, 24) +
             (text.size() > 24 ? "...\"" : "\"");
    },
    "INTEGER");

// A seed is a whole number from 0 to 2^64 - 1, checked as written: CLI11 turns "-5" into
// 18446744073709551611, "010" into 8, and clamps a number too big for 64 bits.
const CLI::Validator kSeed(
    [](std::string& text) -> std::string {
      if (wholeNumberText(text, false) &&
          (text.size() < 20 || (text.size() == 20 && text <= "18446744073709551615")))
        return {};
      return "a seed is a whole number from 0 to 18446744073709551615 without leading zeros, "
             "not \"" +
             text.substr(0, 24) + (text.size() > 24 ? "...\"" : "\"");
    },
    "SEED");

// A file name given with the option: never empty.
const CLI::Validator kFileName(
    [](std::string& text) -> std::string {
      return text.empty() ? "needs a file name (an empty value is not one)" : std::string();
    },
    "FILE");

}  // namespace

namespace {

constexpr const char* kPredicateHelp =
    "Test connection volumes against obstacle balls with every strategy (thesis ch. 3).\n"
    "  vtp predicate CASES.json           print every strategy's verdict as JSON\n"
    "  vtp predicate --demo               the same on the built-in example cases\n"
    "  vtp predicate --random N --seed S  write N random cases in the input schema\n"
    "  vtp predicate CASES.json --check   also check each case's claims (\"expect\")\n"
    "  vtp predicate CASES.json --tally   a table of hits and disagreements per strategy\n"
    "Schema: docs/user-guide.md, \"Predicate case schema\" ({\"cases\": [...]} in, {\"results\": "
    "[...]} "
    "out).\n"
    "Exit code 0 on success, 1 when --check finds a claim that does not hold, 2 on a missing\n"
    "or malformed file (the message names the case and the field).";

constexpr const char* kCompareHelp =
    "Compare a screenshot A with its baseline B, as the screenshot tests do.\n"
    "Pixels: a pixel has changed when a channel differs by more than the tolerance (3 of\n"
    "255); the score is the largest share of changed pixels in any 32 x 32 window, in per\n"
    "cent, whatever the image size (a changed digit scores about 3 %, a 3 x 3 marker 0.9 %).\n"
    "It passes at or below the bound (0.5 %). The changed regions are listed; --diff writes\n"
    "a picture of them (the baseline dimmed, changes in heat colours, boxed in magenta).\n"
    "Text: when B has a text sidecar (B.text.json, written by every vtp-studio screenshot),\n"
    "A's must match it: every text exactly, numbers to a relative 1e-6.\n"
    "Exit code 0 when both match, 1 when they differ, 2 on an error (missing or malformed\n"
    "file, size mismatch).";

constexpr const char* kCompareDirHelp =
    "Compare a folder of screenshots (a suite rendered by `vtp-studio --shots MANIFEST --out\n"
    "DIR`) with a folder of baselines, shot by shot as `vtp compare` does (pixels and text\n"
    "sidecars). Prints one line per shot; --report writes an HTML page with the baseline, the\n"
    "output and the difference image side by side, the score and the text differences.\n"
    "Difference images go to DIR/NAME.diff.png. After reviewing the report, --update copies\n"
    "the differing and new outputs (PNG and sidecar) over the baselines.\n"
    "Exit code 0 when every shot matches, 1 when one differs, is missing, or has no baseline\n"
    "(unless --allow-new), 2 on an error.";

void addPredicate(CLI::App& app, vtp::cli::PredicateOptions& o) {
  CLI::App* cmd = app.add_subcommand("predicate", kPredicateHelp);
  auto* file = cmd->add_option("cases", o.casesPath, "Cases file (JSON) to evaluate")
                   ->type_name("CASES.json");
  auto* demo = cmd->add_flag("--demo", o.demo, "Evaluate the built-in example cases");
  auto* random = cmd->add_option("--random", o.randomCount,
                                 "Write N random cases instead of evaluating (case i is "
                                 "randomCase(S * 1000003 + i, K); at most 100000)")
                     ->type_name("N")
                     ->check(kWholeNumber)
                     ->check(CLI::Range(0, 100'000));
  cmd->add_option("--seed", o.seed, "Seed of the random cases")
      ->type_name("S")
      ->check(kSeed)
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
      ->type_name("FILE")
      ->check(kFileName);
  cmd->add_flag("--tally", o.tally,
                "Print a table instead of the verdicts: each strategy's hits, and for each "
                "pair of strategies the cases they judge differently")
      ->excludes(random);
  cmd->add_flag("--check", o.check,
                "Check the claims (\"expect\") of the cases against the results: exit 1 and "
                "name every claim that does not hold")
      ->excludes(random);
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
  cmd->add_option("--bound", o.bound,
                  "Largest score (per cent of a window) that passes (default 0.5)")
      ->type_name("PERCENT")
      ->check(CLI::Range(0.0, 100.0))
      ->check(kNormalNumber);
  cmd->add_option("--tolerance", o.tolerance,
                  "Largest channel difference (of 255) that leaves a pixel unchanged "
                  "(default 3; 0 to 254)")
      ->type_name("N")
      ->check(kWholeNumber)
      ->check(CLI::Range(0, 254));
  cmd->add_option("--window", o.window,
                  "Side of the scoring window in pixels (default 32; 4 to 4096)")
      ->type_name("PIXELS")
      ->check(kWholeNumber)
      ->check(CLI::Range(4, 4096));
  cmd->add_flag("--no-text", o.noText, "Do not compare the text sidecars");
  cmd->add_option("--threshold", o.oldThreshold, "Refused: the old metric's bound; see --bound")
      ->type_name("T");
  cmd->add_option("--diff", o.diffPath, "Write the difference image to D.png")
      ->type_name("D.png")
      ->check(kFileName);
}

void addCompareDir(CLI::App& app, vtp::cli::CompareDirOptions& o) {
  CLI::App* cmd = app.add_subcommand("compare-dir", kCompareDirHelp);
  cmd->add_option("baselines", o.baselines, "Folder of baselines")
      ->type_name("BASELINES")
      ->required();
  cmd->add_option("outputs", o.outputs, "Folder of rendered shots")->type_name("DIR")->required();
  cmd->add_option("--report", o.report, "Write an HTML report to FILE (atomically)")
      ->type_name("FILE.html")
      ->check(kFileName);
  cmd->add_option("--bound", o.bound, "Largest score (per cent of a window) that passes (0.5)")
      ->type_name("PERCENT")
      ->check(CLI::Range(0.0, 100.0))
      ->check(kNormalNumber);
  cmd->add_option("--tolerance", o.tolerance, "Channel tolerance (of 255; default 3)")
      ->type_name("N")
      ->check(kWholeNumber)
      ->check(CLI::Range(0, 254));
  cmd->add_option("--window", o.window, "Side of the scoring window in pixels (32)")
      ->type_name("PIXELS")
      ->check(kWholeNumber)
      ->check(CLI::Range(4, 4096));
  cmd->add_flag("--allow-new", o.allowNew, "Outputs without a baseline do not fail");
  cmd->add_flag("--update", o.update,
                "Copy the differing and new outputs over the baselines (after review)");
}

constexpr const char* kBuildHelp =
    "Build the roadmap of SPEC 2 (spheres, portals, graph, visibility table) and write it\n"
    "to a roadmap file. SCENE_OR_SCENARIO: a mesh file (OBJ, PLY, STL, OFF, glTF, DAE, ...),\n"
    "a procedural scene (city, maze, pillars, rooms; or gen:NAME[:SEED]) or a scenario file\n"
    "(.json; its scene, domain, build parameters and camera radius; options override them).\n"
    "The roadmap lives in the configuration space of a camera of radius rc_b (SPEC 2.0): its\n"
    "usable balls keep rc_b from the geometry and are clipped to the domain (their centres\n"
    "lie in it, a ball may reach out of it, and portals, paths and the camera keep inside\n"
    "it), and it serves queries with camera radius <= rc_b.\n"
    "Defaults follow the scene's size: u is the power of ten nearest to m / 1.2, where m is\n"
    "the median distance to the geometry of free domain points (u = 1 for scenes in metres);\n"
    "r_min 0.25 u, r_max 2 u, camera radius 0.1 u, coverage 0.9. The values used are printed.\n"
    "Where the free space is narrower than a default r_min, r_min is halved (up to 3 times)\n"
    "until the coverage target is met; a given r_min is kept.\n"
    "--json prints {\"spheres\",\"portals\",\"edges\",\"components\",\"coverage\",\n"
    "\"stopping_coverage\",\"time_s\":{\"sampling\",\"portals\",\"visibility\",\"total\"},\"rays\","
    "\"rays_per_s\"},\n"
    "and \"parameters\":{\"r_min\",\"r_max\",\"camera_radius\",\"coverage_target\",\"unit\",\n"
    "\"median_clearance\"}, "
    "\"table\":{\"bytes\",\"blocks\",\"blocks_settled\",\"quadrants_settled\",\n"
    "\"quarters_settled\",\"pairs_by_blocks\",\"pairs_stopped_early\",\"coded_blocks\",\"dense_"
    "blocks\"}\n"
    "(the visibility table's blocks, docs/visibility.md).\n"
    "Coverage: the sampler stops when its own estimate (\"stopping_coverage\") reaches the\n"
    "target; \"coverage\" is a second, independent sample of the finished roadmap, with its own\n"
    "noise (within about 0.01 of the target on the shared scenes; it runs a little lower, since\n"
    "the sampler stops when its estimate first crosses the target).\n"
    "Exit code 0 on success, 2 on bad input, an empty roadmap or a stopping coverage below the\n"
    "target (the message says what and names the parameter to change).";

constexpr const char* kExportHelp =
    "Write a roadmap file as JSON: {\"spheres\": [{\"center\", \"radius\"}], \"portals\":\n"
    "[{\"spheres\": [i, j], \"center\", \"normal\", \"radius\"}], \"edges\": [[portal_a,\n"
    "portal_b, sphere]], \"visibility\": {\"rays\": K, \"pairs\": [[i, j, v]]}} with i < j\n"
    "(V is symmetric and V[i][i] = 1). All pairs, or N distinct random pairs with --pairs.\n"
    "Exit code 2 on an unreadable, truncated, corrupted or newer-version roadmap file.";

constexpr const char* kBenchRaysHelp =
    "Raw Embree occlusion throughput of the visibility table's ray distribution (segments\n"
    "between uniform points of random pairs of roadmap spheres), and the table's own rate\n"
    "on the same spheres and threads in the same run; prints both and their ratio.\n"
    "Spheres from --map MAP, or from a quick coarse sampler run (r_min 0.2, coverage 0.6).";

constexpr const char* kBenchTableHelp =
    "The accuracy of a roadmap's visibility table: on N seeded random sphere pairs, the\n"
    "table's value and the pair rule's alone (every pair by its own K rays, the table before\n"
    "blocks, computed ray for ray for those pairs), each against a brute force of B exactly\n"
    "uniform rays; prints the mean absolute error, the 99th and 99.9th percentiles, the\n"
    "largest error and the counts above 0.1 and 0.25 of both (docs/visibility.md).";

void addBuild(CLI::App& app, vtp::cli::BuildOptions& o) {
  CLI::App* cmd = app.add_subcommand("build", kBuildHelp);
  cmd->add_option("scene", o.scene, "Mesh file, scenario file or procedural scene")
      ->type_name("SCENE_OR_SCENARIO")
      ->required();
  cmd->add_option("--out", o.outPath, "Roadmap file to write (atomically)")
      ->type_name("MAP")
      ->required()
      ->check(kFileName);
  cmd->add_option("--r-min", o.rMin, "Smallest usable-ball radius (default 0.25 u)")
      ->type_name("R")
      ->check(kNormalNumber);
  cmd->add_option("--r-max", o.rMax, "Largest usable-ball radius (default 2 u)")
      ->type_name("R")
      ->check(kNormalNumber);
  cmd->add_option("--coverage", o.coverage, "Target fraction of free volume covered (default 0.9)")
      ->type_name("C")
      ->check(kNormalNumber);
  cmd->add_option("--seed", o.seed, "Seed of the sampler and the visibility rays (default 1)")
      ->type_name("S")
      ->check(kSeed);
  cmd->add_option("--rejection-budget", o.rejectionBudget,
                  "Stop after this many consecutive rejected candidates (1 to 100000000)")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(1, 100'000'000));
  cmd->add_option("--max-spheres", o.maxSpheres,
                  "Stop the sampler at this many usable balls (a guard against runaway sampling; "
                  "the visibility table's own limit is 4 GiB)")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(1u, 0xfffffffeu));
  cmd->add_option("--visibility-rays", o.visibilityRays,
                  "K rays per sphere pair (default 32, at most 65536; 0: no table); the first "
                  "min(16, K / 2) decide the pairs that stop early, the rest refine the others")
      ->type_name("K")
      ->check(kWholeNumber)
      ->check(CLI::Range(0, 65536));
  cmd->add_option("--threads", o.threads, "Threads (0: all cores; at most 256)")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--camera-radius", o.cameraRadius,
                  "Camera radius rc_b of the configuration space; serves queries with rc <= "
                  "rc_b (default 0.1 u)")
      ->type_name("R")
      ->check(kNormalNumber);
  cmd->add_option("--scale", o.scale, "Multiply the scene's coordinates by S first")
      ->type_name("S")
      ->capture_default_str()
      ->check(kNormalNumber);
  cmd->add_flag("--json", o.json, "Print the summary as JSON");
}

void addExport(CLI::App& app, vtp::cli::ExportOptions& o) {
  CLI::App* cmd = app.add_subcommand("export", kExportHelp);
  cmd->add_option("map", o.mapPath, "Roadmap file")->type_name("MAP")->required();
  cmd->add_option("--json", o.jsonPath, "JSON file to write (atomically)")
      ->type_name("OUT")
      ->required()
      ->check(kFileName);
  cmd->add_option("--pairs", o.pairs, "Export N distinct random visibility pairs, not all")
      ->type_name("N")
      ->check(kWholeNumber)
      ->check(CLI::Range(std::uint64_t{1}, vtp::cli::kMaxExportPairs));
  cmd->add_option("--seed", o.seed, "Seed of the random pairs")
      ->capture_default_str()
      ->check(kSeed);
}

void addBenchRays(CLI::App& app, vtp::cli::BenchRaysOptions& o) {
  CLI::App* cmd = app.add_subcommand("bench-rays", kBenchRaysHelp);
  cmd->add_option("scene", o.scene, "Mesh file or procedural scene")
      ->type_name("SCENE")
      ->required();
  cmd->add_option("--map", o.mapPath, "Roadmap file of that scene (its spheres are used)")
      ->type_name("MAP");
  // (At most 1e9: two 24-byte points and a flag per ray, 49 GB at the limit.)
  cmd->add_option("--rays", o.rays, "Rays per measurement (1,000 to 1e9)")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(std::uint64_t{1000}, std::uint64_t{1'000'000'000}));
  cmd->add_option("--threads", o.threads, "Threads (0: all cores; at most 256)")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--seed", o.seed, "Seed of the pairs and rays")
      ->capture_default_str()
      ->check(kSeed);
  cmd->add_flag("--json", o.json, "Print the figures as JSON");
}

void addBenchTable(CLI::App& app, vtp::cli::BenchTableOptions& o) {
  CLI::App* cmd = app.add_subcommand("bench-table", kBenchTableHelp);
  cmd->add_option("scene", o.scene, "Mesh file or procedural scene")
      ->type_name("SCENE")
      ->required();
  cmd->add_option("--map", o.mapPath, "Roadmap file of that scene")->type_name("MAP")->required();
  cmd->add_option("--pairs", o.pairs, "Random sphere pairs")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(1u, 1'000'000u));
  cmd->add_option("--brute", o.brute, "Brute-force rays per pair")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(16u, 1'000'000u));
  cmd->add_option("--threads", o.threads, "Threads (0: all cores; at most 256)")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(0, kMaxThreads));
  cmd->add_option("--seed", o.seed, "Seed of the pairs and the brute-force rays")
      ->capture_default_str()
      ->check(kSeed);
  cmd->add_flag("--json", o.json, "Print the figures as JSON");
}

constexpr const char* kPlanHelp =
    "Plan a scenario's query (SPEC 3), smooth the path (SPEC 4), follow it with the camera\n"
    "(SPEC 5) and print the metrics of SPEC 6. The roadmap: the scenario's roadmap file when\n"
    "it exists and fits (same scene and domain, built for a camera radius at least the\n"
    "scenario's; else exit 2, the file is never rewritten), or --cache MAP (rebuilt when it\n"
    "does not fit or was built with other parameters than the scenario's), else built as `vtp "
    "build` builds (the scenario's parameters, the unset\n"
    "ones from the scene's size) and written to the file the scenario names.\n"
    "--json prints {\"status\": \"ok\" | \"no_path\" | \"obstacle_hit\" | \"internal_error\",\n"
    "\"reason\", \"reason_code\" (with no_path: start_inside_geometry, ...), \"coarse\":\n"
    "[[x,y,z],...], \"path\": [[x,y,z],...], \"cost\", \"metrics\": {\"length\",\n"
    "\"visibility\", \"clearance_static\", \"clearance_obstacles\", \"smoothness\",\n"
    "\"expanded\", \"edges_tested\", \"edges_blocked\", \"time_ms\": {\"search\",\n"
    "\"smoothing\", \"total\"}}, \"coarse_metrics\": {the same keys, of the coarse path},\n"
    "\"certificate\": {\"clearance_static\", \"clearance_obstacles\", \"clearance_cap\",\n"
    "\"camera_radius\", \"roadmap_camera_radius\"} (exact clearances of everything reported),\n"
    "\"roadmap\": {\"spheres\", \"portals\", \"edges\", \"components\", \"coverage\",\n"
    "\"camera_radius\"}}; clearance_obstacles is null without obstacles.\n"
    "--heuristic: visibility (default), euclidean or dijkstra.\n"
    "--time T plays the moving obstacles for T seconds: a carrot follows the path over the\n"
    "transition (--duration, default T, at most T), the planner replans at 5 Hz from the\n"
    "carrot's position (from the camera's, when an obstacle holds it back), the camera\n"
    "follows the carrot; \"path\" and \"metrics\" are then those of the whole flight\n"
    "(camera frames), \"coarse\" the first plan's, plus \"flight\": {\"time\", \"replans\",\n"
    "\"failed_replans\", \"replans_from_camera\", \"frames\", \"end_to_goal\",\n"
    "\"reached_goal\"} (the last frame within the camera radius of the goal).\n"
    "--check tests the scenario's claims (\"expect\": fields of this output, e.g.\n"
    "\"status\": \"ok\", \"metrics.edges_blocked\": {\"at_least\": 1}): exit 0 when all hold,\n"
    "1 naming each one that does not, 2 when the scenario states none; a plan that failed\n"
    "its certificate or met an obstacle keeps its exit code 4 or 5 unless a claim expects\n"
    "that status.\n"
    "Exit code 0 with a path, 2 on bad input, 3 when there is no path (status no_path, the\n"
    "reason names start, goal or focus when one is the problem), 4 when a path failed its\n"
    "certificate (a bug: status internal_error, with the numbers), 5 when the path meets an\n"
    "obstacle (status obstacle_hit: a cheaper strategy than hull, or an obstacle that moved\n"
    "between replans).";

void addPlan(CLI::App& app, vtp::cli::PlanOptions& o) {
  CLI::App* cmd = app.add_subcommand("plan", kPlanHelp);
  cmd->add_option("scenario", o.scenario, "Scenario file (datasets/README.md)")
      ->type_name("SCENARIO")
      ->required();
  cmd->add_option("--strategy", o.strategy,
                  "Obstacle test: thesis, regions13, hull, sphere, segment (default: the "
                  "scenario's)")
      ->type_name("S");
  cmd->add_option("--alpha", o.alpha, "Visibility weight >= 0 (default: the scenario's)")
      ->type_name("A")
      ->check(kNormalNumber);
  cmd->add_option("--heuristic", o.heuristic,
                  "A* heuristic: visibility (default), euclidean (SPEC 3) or dijkstra; all "
                  "three find paths of the same cost")
      ->type_name("H");
  cmd->add_flag("--json", o.json, "Print the result as JSON");
  cmd->add_option("--trajectory", o.trajectoryPath,
                  "Write the camera trajectory as CSV (t,x,y,z,look_x,look_y,look_z: the time, the "
                  "camera's position and the point it looks at, the focus)")
      ->type_name("OUT.csv")
      ->check(kFileName);
  cmd->add_option("--time", o.playTime,
                  "Play the moving obstacles for T seconds, replanning at 5 Hz")
      ->type_name("T")
      ->check(kNormalNumber);
  cmd->add_option("--duration", o.duration,
                  "Transition time of the camera in s (default 5; with --time: T, and at most T)")
      ->type_name("D")
      ->check(kNormalNumber);
  cmd->add_option("--cache", o.cachePath,
                  "Roadmap file: loaded when it matches, else built and written there")
      ->type_name("MAP")
      ->check(kFileName);
  cmd->add_flag("--check", o.check,
                "Check the scenario's claims (\"expect\") against the result: exit 0 when all "
                "hold, 1 naming each one that does not");
  cmd->add_option("--threads", o.threads, "Roadmap build threads (0: all cores; at most 256)")
      ->capture_default_str()
      ->check(kWholeNumber)
      ->check(CLI::Range(0, kMaxThreads));
}

}  // namespace

// The help's option lines name their value as the option gives it (N, R, FILE, ...), not
// with CLI11's type and every check appended ("--threads INT:INTEGER:INT in [0 - 256]=0", a
// new user's trial); the help texts state the ranges, a set of allowed words stays listed,
// and a value out of a range is still refused with the check's message.
void plainTypeNames(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    for (int i = 0;; ++i) {
      try {
        // (A set of allowed words, "{point-point,...}", is kept: the help's only list of them.)
        CLI::Validator* v = opt->get_validator(i);
        if (v->get_description().rfind('{', 0) != 0) v->description("");
      } catch (const CLI::OptionNotFound&) {
        break;
      }
    }
    const std::string type = opt->get_type_name();
    if (type == "INT" || type == "UINT") opt->type_name("N");
    if (type == "FLOAT") opt->type_name("X");
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    plainTypeNames(*sub);
}

int main(int argc, char** argv) {
  CLI::App app{"vtp: the command-line tool of VTP Studio (visibility transition planning)."};
  app.set_version_flag("--version", std::string("vtp ") + VTP_VERSION);
  app.require_subcommand(1);

  vtp::cli::PredicateOptions predicate;
  vtp::cli::CompareOptions compare;
  addPredicate(app, predicate);
  addCompare(app, compare);
  vtp::cli::CompareDirOptions compareDir;
  addCompareDir(app, compareDir);
  vtp::cli::BuildOptions build;
  vtp::cli::ExportOptions exportOptions;
  vtp::cli::BenchRaysOptions benchRays;
  addBuild(app, build);
  addExport(app, exportOptions);
  addBenchRays(app, benchRays);
  vtp::cli::BenchTableOptions benchTable;
  addBenchTable(app, benchTable);
  vtp::cli::PlanOptions plan;
  addPlan(app, plan);
  // After the subcommands: CLI11 copies a parent's footer into subcommands added later.
  app.footer("Run `vtp SUBCOMMAND --help` for the options of one subcommand.");
  plainTypeNames(app);

  auto run = [&]() -> int {
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int code = app.exit(e);
      // Help and version exit 0; every usage error is exit code 2.
      return code == 0 ? vtp::cli::kExitOk : vtp::cli::kExitError;
    }
    if (app.got_subcommand("predicate"))
      return vtp::cli::runPredicate(predicate, std::cout, std::cerr);
    if (app.got_subcommand("plan")) return vtp::cli::runPlan(plan, std::cout, std::cerr);
    if (app.got_subcommand("build")) return vtp::cli::runBuild(build, std::cout, std::cerr);
    if (app.got_subcommand("export"))
      return vtp::cli::runExport(exportOptions, std::cout, std::cerr);
    if (app.got_subcommand("bench-table"))
      return vtp::cli::runBenchTable(benchTable, std::cout, std::cerr);
    if (app.got_subcommand("bench-rays"))
      return vtp::cli::runBenchRays(benchRays, std::cout, std::cerr);
    if (app.got_subcommand("compare-dir"))
      return vtp::cli::runCompareDir(compareDir, std::cout, std::cerr);
    return vtp::cli::runCompare(compare, std::cout, std::cerr);
  };
  const int code = run();
  // What went to standard output must have arrived: a full disk or /dev/full behind `>`
  // fails only when the buffer is flushed, and exit 0 would pass a truncated JSON on.
  std::cout.flush();
  errno = 0;
  const bool flushed = std::fflush(stdout) == 0 && std::ferror(stdout) == 0;
  if (!std::cout || !flushed) {
    const int why = errno;
    std::cerr << "vtp: cannot write the standard output"
              << (why != 0 ? std::string(": ") + std::strerror(why) : std::string())
              << " (the output is incomplete)\n";
    return code == vtp::cli::kExitOk ? vtp::cli::kExitError : code;
  }
  return code;
}
