#pragma once
// The scenario's roadmap for `vtp plan` (README "vtp plan"): loaded when it fits, refused
// when a file the user named does not (never rewritten), a --cache file rebuilt when it does
// not; and the check of a roadmap file's own claim when a certificate fails.

#include <iosfwd>
#include <string>

#include "plan_command.h"
#include "vtp/io/scenario.h"
#include "vtp/roadmap/roadmap.h"
#include "vtp/scene/ray_scene.h"
#include "vtp/scene/triangle_mesh.h"

namespace vtp::cli {

// A number as the CLI's messages print it: `digits` significant digits.
std::string fmtNumber(double v, int digits = 9);
// For a reader: `digits` significant digits, and a number with more digits before the point
// whole, never in exponent form ("12346 ms", not "1.235e+04").
std::string fmtReadable(double v, int digits);

// The roadmap for the scenario (loadedFrom: the file it was read from; empty when built
// now). Throws InputError (exit 2) for a named file that does not fit, naming the command
// that builds one.
Roadmap obtainRoadmap(const Scenario& s, const TriangleMesh& mesh, const RayScene& scene,
                      const PlanOptions& o, std::ostream& err, std::string& loadedFrom);

// Throws InputError when `path` holds a file that is not a roadmap file (or one of a newer
// vtp): somebody else's, which `option` (e.g. "--out") must not overwrite. Reads at most the
// file's first MiB (a roadmap that small is decoded whole); an absent or empty file passes.
// `vtp build` checks before and after the build (a file made during it is kept).
void refuseForeignFile(const std::string& path, const std::string& option);

// The first sphere whose usable ball would let a camera of the roadmap's radius closer to
// the geometry than that radius, or nothing (every sphere, exactly).
std::string brokenClaim(const Roadmap& map, const RayScene& scene);

}  // namespace vtp::cli
