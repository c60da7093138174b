#include "export_command.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <ostream>
#include <unordered_set>

#include "error_text.h"
#include "exit_codes.h"
#include "vtp/io/predicate_json.h"
#include "vtp/io/roadmap_file.h"
#include "vtp/visibility/segment_sampler.h"

namespace vtp::cli {
namespace {

nlohmann::json vec(const Vec3& v) {
  return nlohmann::json::array({v.x, v.y, v.z});
}

// The pairs (i < j) to export: all, or `count` distinct ones drawn with the seed, sorted.
std::vector<std::pair<std::uint32_t, std::uint32_t>> choosePairs(std::uint32_t n,
                                                                 std::optional<std::uint64_t> count,
                                                                 std::uint64_t seed) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  const std::uint64_t total = n < 2 ? 0 : std::uint64_t{n} * (n - 1) / 2;
  if (!count || *count >= total) {
    pairs.reserve(total);
    for (std::uint32_t i = 0; i < n; ++i)
      for (std::uint32_t j = i + 1; j < n; ++j)
        pairs.emplace_back(i, j);
    return pairs;
  }
  SegmentSampler rng(seed);
  std::unordered_set<std::uint64_t> seen;
  while (pairs.size() < *count) {
    auto i = static_cast<std::uint32_t>(rng.uniform() * n);
    auto j = static_cast<std::uint32_t>(rng.uniform() * n);
    if (i == j) continue;
    if (i > j) std::swap(i, j);
    if (seen.insert((std::uint64_t{i} << 32) | j).second) pairs.emplace_back(i, j);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

}  // namespace

int runExport(const ExportOptions& o, std::ostream& out, std::ostream& err) {
  try {
    requireOutputPath(o.jsonPath, "--json", {o.mapPath});
    const Roadmap map = readRoadmap(o.mapPath);
    nlohmann::ordered_json j;
    nlohmann::json spheres = nlohmann::json::array();
    for (const Ball& b : map.spheres)
      spheres.push_back({{"center", vec(b.center)}, {"radius", b.radius}});
    nlohmann::json portals = nlohmann::json::array();
    for (const Portal& p : map.portals)
      portals.push_back({{"spheres", {p.sphereA, p.sphereB}},
                         {"center", vec(p.disk.center)},
                         {"normal", vec(p.disk.normal)},
                         {"radius", p.disk.radius}});
    nlohmann::json edges = nlohmann::json::array();
    for (const GraphEdge& e : map.edges)
      edges.push_back({e.portalA, e.portalB, e.sphere});
    j["spheres"] = std::move(spheres);
    j["portals"] = std::move(portals);
    j["edges"] = std::move(edges);

    nlohmann::json pairs = nlohmann::json::array();
    // Every pair of a large roadmap does not fit in memory as JSON (a box at coverage 0.99,
    // 50k spheres: 1.2e9 pairs, and the command was killed): all of them only up to the
    // limit, else a sample (--pairs).
    const std::uint64_t n = map.visibility.size();
    const std::uint64_t total = n < 2 ? 0 : n * (n - 1) / 2;
    if (!o.pairs && total > kMaxExportPairs)
      throw InputError("the roadmap has " + std::to_string(total) +
                       " sphere pairs, more than the " + std::to_string(kMaxExportPairs) +
                       " an export holds; give --pairs N (up to " +
                       std::to_string(kMaxExportPairs) + ") for N random pairs");
    if (map.visibility.size() == map.spheres.size()) {
      for (const auto& [a, b] : choosePairs(map.visibility.size(), o.pairs, o.seed))
        pairs.push_back({a, b, map.visibility.get(a, b)});
    }
    j["visibility"] = {{"rays", map.visibilityRays}, {"pairs", std::move(pairs)}};
    const std::size_t written = j["visibility"]["pairs"].size();
    writeFileAtomically(o.jsonPath, j.dump() + "\n");
    out << "wrote " << o.jsonPath;
    // --pairs beyond the roadmap's pairs gives them all: said, not in silence.
    if (o.pairs && *o.pairs > total && written == total)
      out << " (--pairs " << *o.pairs << ": the roadmap has " << written << " sphere pairs, all "
          << "written)";
    out << '\n';
    return kExitOk;
  } catch (const RoadmapFileError& e) {
    err << "vtp export: " << e.what() << " [" << roadmapFileErrorName(e.kind()) << "]\n";
    return kExitError;
  } catch (const std::exception& e) {
    err << "vtp export: " << errorText(e) << '\n';
    return kExitError;
  }
}

}  // namespace vtp::cli
