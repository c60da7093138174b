// Roadmap files (SPEC 2.5): round trips and every refusal (truncated, corrupted, wrong
// scene, newer version, not a roadmap, missing).

#include <gtest/gtest.h>

#include <limits>

#include <functional>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <tuple>
#include <utility>

#include "vtp/io/roadmap_file.h"
#include "vtp/roadmap/build_roadmap.h"
#include "vtp/scene/procedural.h"
#include "vtp/scene/ray_scene.h"

namespace vtp {
namespace {

using Kind = RoadmapFileError::Kind;

const Roadmap& sampleMap() {
  static const Roadmap map = [] {
    const TriangleMesh mesh = makeProceduralScene("rooms", 1);
    const RayScene scene(mesh);
    SamplerParams p;
    p.rMin = 0.3;
    p.coverage = 0.5;
    Aabb d = mesh.bounds();
    d.hi.y = 2.0;
    p.domain = d;
    return buildRoadmap(scene, mesh, p, 0.1, 8, 2);
  }();
  return map;
}

Kind decodeKind(const std::string& bytes, std::optional<std::uint64_t> hash = std::nullopt,
                std::string* message = nullptr) {
  try {
    decodeRoadmap(bytes, "test.vtpmap", hash);
  } catch (const RoadmapFileError& e) {
    if (message) *message = e.what();
    return e.kind();
  }
  ADD_FAILURE() << "accepted";
  return Kind::Io;
}

void putU32(std::string& s, std::size_t at, std::uint32_t v) {
  std::memcpy(s.data() + at, &v, 4);  // the test host is little-endian, like the format
}

void resealHeader(std::string& s) {
  putU32(s, kRoadmapHeaderSize - 4, crc32(s.data(), kRoadmapHeaderSize - 4));
}

void expectEqual(const Roadmap& a, const Roadmap& b) {
  EXPECT_EQ(a.sceneHash, b.sceneHash);
  EXPECT_EQ(a.params.rMin, b.params.rMin);
  EXPECT_EQ(a.params.rMax, b.params.rMax);
  EXPECT_EQ(a.params.coverage, b.params.coverage);
  EXPECT_EQ(a.params.seed, b.params.seed);
  EXPECT_EQ(a.params.rejectionBudget, b.params.rejectionBudget);
  EXPECT_EQ(a.params.domain.has_value(), b.params.domain.has_value());
  EXPECT_EQ(a.params.domain->hi, b.params.domain->hi);
  EXPECT_EQ(a.cameraRadius, b.cameraRadius);
  EXPECT_EQ(a.domain.lo, b.domain.lo);
  EXPECT_EQ(a.domain.hi, b.domain.hi);
  EXPECT_EQ(a.coverage, b.coverage);
  EXPECT_EQ(a.stoppingCoverage, b.stoppingCoverage);
  EXPECT_EQ(a.visibilityRays, b.visibilityRays);
  EXPECT_EQ(a.earlyStopRays, b.earlyStopRays);
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  for (std::size_t k = 0; k < a.spheres.size(); ++k) {
    EXPECT_EQ(a.spheres[k].center, b.spheres[k].center);
    EXPECT_EQ(a.spheres[k].radius, b.spheres[k].radius);
    EXPECT_EQ(a.insertions[k].candidate, b.insertions[k].candidate);
    EXPECT_EQ(a.insertions[k].rejectedBefore, b.insertions[k].rejectedBefore);
    EXPECT_EQ(a.insertions[k].coverageEstimate, b.insertions[k].coverageEstimate);
  }
  EXPECT_EQ(a.counts.candidates, b.counts.candidates);
  EXPECT_EQ(a.counts.tooSmall, b.counts.tooSmall);
  EXPECT_EQ(a.counts.stop, b.counts.stop);
  ASSERT_EQ(a.portals.size(), b.portals.size());
  for (std::size_t k = 0; k < a.portals.size(); ++k) {
    EXPECT_EQ(a.portals[k].disk.center, b.portals[k].disk.center);
    EXPECT_EQ(a.portals[k].disk.normal, b.portals[k].disk.normal);
    EXPECT_EQ(a.portals[k].disk.radius, b.portals[k].disk.radius);
    EXPECT_EQ(a.portals[k].sphereA, b.portals[k].sphereA);
    EXPECT_EQ(a.portals[k].sphereB, b.portals[k].sphereB);
  }
  ASSERT_EQ(a.edges.size(), b.edges.size());
  for (std::size_t k = 0; k < a.edges.size(); ++k) {
    EXPECT_EQ(a.edges[k].portalA, b.edges[k].portalA);
    EXPECT_EQ(a.edges[k].portalB, b.edges[k].portalB);
    EXPECT_EQ(a.edges[k].sphere, b.edges[k].sphere);
    EXPECT_EQ(a.edges[k].length, b.edges[k].length);
  }
  EXPECT_EQ(a.component, b.component);
  EXPECT_EQ(a.componentCount, b.componentCount);
  EXPECT_EQ(a.visibility.size(), b.visibility.size());
  EXPECT_TRUE(a.visibility == b.visibility);
}

TEST(RoadmapFile, Crc32MatchesZlib) {
  EXPECT_EQ(crc32("123456789", 9), 0xcbf43926u);
  EXPECT_EQ(crc32("", 0), 0u);
  // The 8-bytes-a-step CRC against the bit-by-bit definition, every length and offset from
  // 0 to 40, and chained in pieces as the roadmap writer does.
  const auto bitwise = [](const unsigned char* p, std::size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t k = 0; k < n; ++k) {
      c ^= p[k];
      for (int b = 0; b < 8; ++b)
        c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    }
    return ~c;
  };
  std::vector<unsigned char> bytes(64);
  std::uint64_t x = 7;
  for (unsigned char& b : bytes)
    b = static_cast<unsigned char>((x = x * 6364136223846793005ull + 1442695040888963407ull) >> 56);
  for (std::size_t at = 0; at < 8; ++at)
    for (std::size_t n = 0; at + n <= 48; ++n) {
      ASSERT_EQ(crc32(bytes.data() + at, n), bitwise(bytes.data() + at, n)) << at << " " << n;
      const std::size_t half = n / 3;
      ASSERT_EQ(crc32(bytes.data() + at + half, n - half, crc32(bytes.data() + at, half)),
                bitwise(bytes.data() + at, n));
    }
}

TEST(RoadmapFile, RoundTripInMemoryAndOnDisk) {
  const Roadmap& map = sampleMap();
  ASSERT_GT(map.spheres.size(), 10u);
  ASSERT_GT(map.visibility.size(), 0u);
  const std::string bytes = encodeRoadmap(map);
  EXPECT_EQ(bytes.substr(0, 8), "VTPROADM");
  expectEqual(map, decodeRoadmap(bytes, "mem", map.sceneHash));
  EXPECT_EQ(encodeRoadmap(decodeRoadmap(bytes, "mem")), bytes);

  const auto dir = std::filesystem::temp_directory_path() / "vtp_roadmap_file_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "rooms.vtpmap").string();
  writeRoadmap(path, map);
  writeRoadmap(path, map);  // overwrite
  expectEqual(map, readRoadmap(path, map.sceneHash));
  {
    // The table read from the mapped file: equal, usable after the file is replaced (the
    // mapping keeps the old inode), and a copy that sets a pair copies its row first, leaving
    // the original and the file's bytes alone.
    const Roadmap mapped = readRoadmap(path, map.sceneHash);
    writeRoadmap(path, map);
    EXPECT_TRUE(mapped.visibility == map.visibility);
    VisibilityTable copy = mapped.visibility;
    const std::uint32_t n = copy.size();
    ASSERT_GT(n, 40u);
    for (std::uint32_t i = 0; i < n; i += 7)
      copy.setRaw(i, (i * 13 + 5) % n, static_cast<std::uint8_t>(i % 200 + 1));
    for (std::uint32_t i = 0; i < n; i += 7) {
      if (i != (i * 13 + 5) % n) {
        EXPECT_EQ(copy.raw(i, (i * 13 + 5) % n), static_cast<std::uint8_t>(i % 200 + 1));
      }
    }
    EXPECT_TRUE(mapped.visibility == map.visibility);
    EXPECT_FALSE(copy == map.visibility);
    EXPECT_EQ(encodeRoadmap(mapped), encodeRoadmap(map));
  }
  // Atomic: no temporary left next to it.
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir))
    ++files;
  EXPECT_EQ(files, 1);
  std::filesystem::remove_all(dir);
}

TEST(RoadmapFile, EmptyRoadmapRoundTrips) {
  Roadmap map;
  map.sceneHash = 42;
  const std::string bytes = encodeRoadmap(map);
  const Roadmap back = decodeRoadmap(bytes, "mem", 42);
  EXPECT_TRUE(back.spheres.empty());
  EXPECT_EQ(back.visibility.size(), 0u);
}

TEST(RoadmapFile, TruncatedAtEveryKindOfOffset) {
  const std::string bytes = encodeRoadmap(sampleMap());
  for (const std::size_t size :
       {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{15}, std::size_t{16},
        std::size_t{40}, std::size_t{63}, std::size_t{64}, std::size_t{65}, std::size_t{100},
        bytes.size() / 3, bytes.size() / 2, bytes.size() - 100, bytes.size() - 1}) {
    std::string message;
    EXPECT_EQ(decodeKind(bytes.substr(0, size), std::nullopt, &message), Kind::Truncated)
        << "size " << size << ": " << message;
    EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  }
}

TEST(RoadmapFile, FlippedBytesAreCorrupted) {
  const std::string bytes = encodeRoadmap(sampleMap());
  // Payload bytes (sections, sphere data, the table's last byte) and header bytes.
  for (const std::size_t at : {std::size_t{64}, std::size_t{70}, std::size_t{200}, bytes.size() / 2,
                               bytes.size() - 1, std::size_t{16}, std::size_t{24}, std::size_t{33},
                               std::size_t{36}, std::size_t{45}, std::size_t{60}}) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    std::string message;
    const Kind kind = decodeKind(bad, std::nullopt, &message);
    // A flipped payload-size byte can make the file look short: that is a truncation.
    if (at >= 24 && at < 32) {
      EXPECT_TRUE(kind == Kind::Corrupted || kind == Kind::Truncated) << at << ": " << message;
    } else {
      EXPECT_EQ(kind, Kind::Corrupted) << "byte " << at << ": " << message;
      EXPECT_NE(message.find("checksum"), std::string::npos) << message;
    }
  }
  std::string longer = bytes + "x";
  EXPECT_EQ(decodeKind(longer), Kind::Corrupted);
}

// Sections that pass their checksums but contradict each other (a writer's bug, or a file
// edited and resealed): refused with the reference named, before a planner could index them.
TEST(RoadmapFile, InconsistentReferencesAreRefused) {
  const Roadmap& good = sampleMap();
  ASSERT_FALSE(good.edges.empty());
  auto refusal = [](const Roadmap& bad) {
    std::string message;
    const Kind kind = decodeKind(encodeRoadmap(bad), std::nullopt, &message);
    return std::make_pair(kind, message);
  };
  Roadmap bad = good;
  const GraphEdge& e = bad.edges.front();
  const Portal &a = bad.portals[e.portalA], &b = bad.portals[e.portalB];
  // A sphere of neither portal (one exists: the sample has more than four spheres).
  std::uint32_t other = 0;
  while (other == a.sphereA || other == a.sphereB || other == b.sphereA || other == b.sphereB)
    ++other;
  ASSERT_LT(other, bad.spheres.size());
  bad.edges.front().sphere = other;
  auto [kind, message] = refusal(bad);
  EXPECT_EQ(kind, Kind::Corrupted) << message;
  EXPECT_NE(message.find("parent sphere is not a sphere of both its portals"), std::string::npos)
      << message;

  bad = good;
  bad.edges.front().sphere = static_cast<std::uint32_t>(bad.spheres.size());
  std::tie(kind, message) = refusal(bad);
  EXPECT_EQ(kind, Kind::Corrupted) << message;
  EXPECT_NE(message.find("edge names a missing portal or sphere"), std::string::npos) << message;
}

// What the builder derives is what a file must say, checksums valid or not (the fifth
// hostile campaign: portal centres moved far away made `vtp plan` search for 7 minutes and
// then report a bug; edges of length 0 planned a path at a tenth of its cost; one component
// per portal said "different components" for a connected pair; a sphere at x = 1e8 was
// planned through).
TEST(RoadmapFile, GeometryTheFileCannotHaveIsRefused) {
  const Roadmap& good = sampleMap();
  ASSERT_GT(good.edges.size(), 2u);
  ASSERT_GT(good.componentCount, 0u);
  const auto refused = [](const Roadmap& bad, const std::string& words) {
    std::string message;
    const Kind kind = decodeKind(encodeRoadmap(bad), std::nullopt, &message);
    EXPECT_EQ(kind, Kind::Corrupted) << message;
    EXPECT_NE(message.find(words), std::string::npos) << message;
  };
  EXPECT_NO_THROW(decodeRoadmap(encodeRoadmap(good), "good.vtpmap"));
  Roadmap bad = good;
  bad.portals[3].disk.center = bad.portals[3].disk.center * 10.0;
  refused(bad, "portal 3 is not where its spheres");
  bad = good;
  bad.portals[5].disk.radius *= 1.01;
  refused(bad, "portal 5 is not where its spheres");
  bad = good;
  bad.edges[1].length = 0.0;
  refused(bad, "edge 1 has length 0, but its portals");
  bad = good;
  bad.edges[2].portalB = bad.edges[2].portalA;
  refused(bad, "edge 2 joins portal");
  bad = good;
  for (std::size_t p = 0; p < bad.component.size(); ++p)
    bad.component[p] = static_cast<std::uint32_t>(p);
  bad.componentCount = static_cast<std::uint32_t>(bad.component.size());
  refused(bad, "of different components");
  bad = good;
  bad.spheres[0].center.x = 1e8;
  refused(bad, "sphere 0's centre");
  bad = good;
  bad.params.rMin = bad.params.rMax = 0.0;
  refused(bad, "is above r_max 0");
}

// A roadmap built with K > 0 rays whose visibility table was cut out (checksums valid): every
// sphere read as fully visible and `vtp plan` planned another query (cost 15.7 against 26.0)
// with exit 0. Refused as corrupted; K = 0 without a table stays valid.
TEST(RoadmapFile, ARoadmapBuiltWithRaysNeedsItsVisibilityTable) {
  Roadmap bad = sampleMap();
  ASSERT_GT(bad.visibilityRays, 0);
  ASSERT_EQ(bad.visibility.size(), bad.spheres.size());
  bad.visibility = VisibilityTable{};
  std::string message;
  EXPECT_EQ(decodeKind(encodeRoadmap(bad), std::nullopt, &message), Kind::Corrupted);
  EXPECT_NE(message.find("holds no visibility table"), std::string::npos) << message;
  bad.visibilityRays = 0;
  bad.earlyStopRays = 0;
  EXPECT_NO_THROW(decodeRoadmap(encodeRoadmap(bad), "k0.vtpmap", std::nullopt));
}

// Values a file with valid checksums may hold (issue 12's campaign): a sphere at 1e20 made
// Embree assert in `vtp bench-table`, an edge of length -1 made the search run forever, NaN
// radii came out of `vtp export` as null. Each is refused as corrupted, naming the item.
TEST(RoadmapFile, NumbersOutsideTheirRangeAreCorruption) {
  const Roadmap& good = sampleMap();
  ASSERT_FALSE(good.edges.empty());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Mutation {
    const char* what;
    std::function<void(Roadmap&)> apply;
    const char* named;
  };
  const std::vector<Mutation> mutations = {
      {"sphere at 1e20", [](Roadmap& m) { m.spheres[1].center.x = 1e20; }, "sphere 1"},
      {"sphere radius NaN", [&](Roadmap& m) { m.spheres[2].radius = nan; }, "sphere 2"},
      {"sphere radius negative", [](Roadmap& m) { m.spheres[0].radius = -1.0; }, "sphere 0"},
      {"portal radius inf", [&](Roadmap& m) { m.portals[3].disk.radius = inf; }, "portal 3"},
      {"portal normal zero", [](Roadmap& m) { m.portals[0].disk.normal = {}; }, "portal 0"},
      {"edge length -1", [](Roadmap& m) { m.edges[4].length = -1.0; }, "edge 4"},
      {"edge length NaN", [&](Roadmap& m) { m.edges[0].length = nan; }, "edge 0"},
      {"camera radius NaN", [&](Roadmap& m) { m.cameraRadius = nan; }, "camera radius"},
      {"K = -1", [](Roadmap& m) { m.visibilityRays = -1; }, "ray counts"},
      {"domain at infinity", [&](Roadmap& m) { m.domain.hi.y = inf; }, "domain"},
      // The second campaign (all accepted before): coverages that are no fractions, r_min
      // above r_max, a sampler domain at infinity, a negative count.
      {"coverage NaN", [&](Roadmap& m) { m.coverage = nan; }, "coverage"},
      {"coverage inf", [&](Roadmap& m) { m.coverage = inf; }, "coverage"},
      {"stopping coverage 1.5", [](Roadmap& m) { m.stoppingCoverage = 1.5; }, "coverage"},
      {"coverage target -0.1", [](Roadmap& m) { m.params.coverage = -0.1; }, "coverage"},
      {"r_min above r_max", [](Roadmap& m) { m.params.rMin = m.params.rMax + 1.0; }, "r_min"},
      {"sampler domain NaN", [&](Roadmap& m) { m.params.domain->lo.x = nan; }, "sampler's domain"},
      {"coverage samples -5", [](Roadmap& m) { m.params.coverageSamples = -5; }, "negative count"},
  };
  for (const Mutation& mu : mutations) {
    Roadmap bad = good;
    mu.apply(bad);
    std::string message;
    EXPECT_EQ(decodeKind(encodeRoadmap(bad), std::nullopt, &message), Kind::Corrupted) << mu.what;
    EXPECT_NE(message.find(mu.named), std::string::npos) << mu.what << ": " << message;
    EXPECT_NE(message.find("section values"), std::string::npos) << mu.what << ": " << message;
  }
  // The sixth campaign: a NaN coverage estimate in the sampling record (INSR), which the
  // spheres stage printed as "coverage estimate ... is now nan".
  for (const float v : {std::numeric_limits<float>::quiet_NaN(), -0.5f, 1.5f}) {
    Roadmap bad = good;
    ASSERT_GT(bad.insertions.size(), 1u);
    bad.insertions[1].coverageEstimate = v;
    std::string message;
    EXPECT_EQ(decodeKind(encodeRoadmap(bad), std::nullopt, &message), Kind::Corrupted) << v;
    EXPECT_NE(message.find("insertion 1 has the coverage estimate"), std::string::npos)
        << v << ": " << message;
  }
  // A header announcing one section fewer than the payload holds (checksums valid): the
  // table was silently ignored.
  std::string bytes = encodeRoadmap(good);
  std::uint32_t sections = 0;
  std::memcpy(&sections, bytes.data() + 32, 4);
  ASSERT_GT(sections, 1u);
  putU32(bytes, 32, sections - 1);
  resealHeader(bytes);
  std::string message;
  EXPECT_EQ(decodeKind(bytes, std::nullopt, &message), Kind::Corrupted);
  EXPECT_NE(message.find("after the last section"), std::string::npos) << message;
}

TEST(RoadmapFile, WrongSceneNewerVersionAndNotARoadmap) {
  const Roadmap& map = sampleMap();
  const std::string bytes = encodeRoadmap(map);
  std::string message;
  EXPECT_EQ(decodeKind(bytes, map.sceneHash + 1, &message), Kind::WrongScene);
  EXPECT_NE(message.find("another scene"), std::string::npos) << message;

  std::string newer = bytes;
  putU32(newer, 8, kRoadmapFileVersion + 1);
  resealHeader(newer);
  EXPECT_EQ(decodeKind(newer, map.sceneHash, &message), Kind::NewerVersion);
  EXPECT_NE(message.find("version " + std::to_string(kRoadmapFileVersion + 1) + " is newer"),
            std::string::npos)
      << message;
  // A version-1 file (full spheres, before usable balls) is refused as older, with the fix.
  std::string older = bytes;
  putU32(older, 8, 1);
  resealHeader(older);
  EXPECT_EQ(decodeKind(older, map.sceneHash, &message), Kind::OlderVersion);
  EXPECT_NE(message.find("rebuild it with `vtp build`"), std::string::npos) << message;
  // A newer version may have a longer header; still recognised as newer.
  std::string longerHeader =
      bytes.substr(0, 60) + std::string(64, '\0') + "crc!" + bytes.substr(kRoadmapHeaderSize);
  putU32(longerHeader, 8, kRoadmapFileVersion + 1);
  putU32(longerHeader, 12, 128);
  putU32(longerHeader, 124, crc32(longerHeader.data(), 124));
  EXPECT_EQ(decodeKind(longerHeader), Kind::NewerVersion);
  // The version field flipped without a valid header checksum is corruption.
  std::string flipped = bytes;
  putU32(flipped, 8, kRoadmapFileVersion + 1);
  EXPECT_EQ(decodeKind(flipped), Kind::Corrupted);

  std::string other = bytes;
  other[0] = 'X';
  EXPECT_EQ(decodeKind(other, std::nullopt, &message), Kind::NotRoadmap);
  EXPECT_EQ(decodeKind("PK\x03\x04 a zip file"), Kind::NotRoadmap);
  EXPECT_EQ(decodeKind("VTP"), Kind::Truncated);
  EXPECT_EQ(decodeKind("xy"), Kind::NotRoadmap);
}

// A component count no portal set can have (0xffffffff, with valid checksums: issue 12's
// reproducer segfaulted `vtp plan --cache` in PlannerIndex::buildLandmarks) or a component
// id without a portal is corruption.
TEST(RoadmapFile, ImpossibleComponentCountsAreCorruption) {
  Roadmap map = sampleMap();
  ASSERT_FALSE(map.portals.empty());
  for (const std::uint32_t count :
       {0xffffffffu, static_cast<std::uint32_t>(map.portals.size() + 1), map.componentCount + 1}) {
    Roadmap bad = map;
    bad.componentCount = count;
    try {
      decodeRoadmap(encodeRoadmap(bad), "bad.vtpmap");
      FAIL() << "component count " << count << " accepted";
    } catch (const RoadmapFileError& e) {
      EXPECT_EQ(e.kind(), Kind::Corrupted) << e.what();
    }
  }
}

// The sections of an encoded file: tag -> (offset of the body, body size).
std::map<std::uint32_t, std::pair<std::size_t, std::size_t>> sectionsOf(const std::string& b) {
  std::map<std::uint32_t, std::pair<std::size_t, std::size_t>> out;
  std::size_t at = kRoadmapHeaderSize;
  while (at + 16 <= b.size()) {
    std::uint32_t tag;
    std::uint64_t size;
    std::memcpy(&tag, b.data() + at, 4);
    std::memcpy(&size, b.data() + at + 8, 8);
    out[tag] = {at + 16, static_cast<std::size_t>(size)};
    at += 16 + size;
  }
  return out;
}

// Payload and header CRCs recomputed, so that a change inside a section reaches its reader.
void resealAll(std::string& s) {
  std::uint64_t payload = s.size() - kRoadmapHeaderSize;
  std::memcpy(s.data() + 24, &payload, 8);
  putU32(s, 36, crc32(s.data() + kRoadmapHeaderSize, payload));
  resealHeader(s);
}

// The table in blocks (section VISB, tag 8): an entry naming a block beyond its row's store,
// a uniform entry with stray bits, a cluster order that is not a permutation, a wrong
// cluster size and a store size that does not fill the section are each refused as
// corrupted, naming VISB and what is wrong, with valid checksums.
TEST(RoadmapFile, MalformedVisibilityBlocksAreRefused) {
  const Roadmap& map = sampleMap();
  ASSERT_GT(map.visibility.storedBlocks(), 0u);
  const std::string bytes = encodeRoadmap(map);
  const auto sections = sectionsOf(bytes);
  ASSERT_TRUE(sections.count(8));
  const auto [at, size] = sections.at(8);
  const std::uint32_t n = map.visibility.size();
  const std::size_t order = at + 8, entries = order + 4ull * n + 8;
  std::uint32_t stored = 0;  // the index of an entry that names a stored block
  while ((map.visibility.entries()[stored] & VisibilityTable::kUniform) != 0)
    ++stored;
  std::uint32_t uniform = 0;
  while ((map.visibility.entries()[uniform] & VisibilityTable::kUniform) == 0)
    ++uniform;
  const auto refused = [&](std::string b, const char* what) {
    resealAll(b);
    std::string message;
    EXPECT_EQ(decodeKind(b, map.sceneHash, &message), Kind::Corrupted) << what;
    EXPECT_NE(message.find("section VISB"), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  };
  std::string b = bytes;
  putU32(b, entries + 4ull * stored, 0x3fff'fff0u);
  refused(b, "stored blocks overlap or leave gaps");
  b = bytes;
  putU32(b, entries + 4ull * uniform, VisibilityTable::kUniform | 0x1234u);
  refused(b, "stray bits");
  b = bytes;
  putU32(b, order + 4, map.visibility.order()[0]);
  refused(b, "not a permutation");
  b = bytes;
  putU32(b, at + 4, 8);
  refused(b, "unknown cluster size");
  b = bytes;
  putU32(b, at, n + 16);
  refused(b, "");
  (void)size;
}

// A version-2 file (the dense table, section VISI) is read and gives the same values.
TEST(RoadmapFile, VersionTwoDenseTablesAreStillRead) {
  const Roadmap& map = sampleMap();
  const std::string bytes = encodeRoadmap(map);
  const auto sections = sectionsOf(bytes);
  const auto [at, size] = sections.at(8);
  const std::uint32_t n = map.visibility.size();
  std::string dense(4, '\0');
  std::memcpy(dense.data(), &n, 4);
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      dense.push_back(static_cast<char>(map.visibility.raw(i, j)));
  std::string v2 = bytes.substr(0, at - 16);
  std::uint32_t tag = 7, zero = 0;
  std::uint64_t denseSize = dense.size();
  v2.append(reinterpret_cast<const char*>(&tag), 4);
  v2.append(reinterpret_cast<const char*>(&zero), 4);
  v2.append(reinterpret_cast<const char*>(&denseSize), 8);
  v2 += dense;
  v2 += bytes.substr(at + size);
  putU32(v2, 8, 2);
  resealAll(v2);
  const Roadmap back = decodeRoadmap(v2, "v2.vtpmap", map.sceneHash);
  ASSERT_EQ(back.visibility.size(), n);
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < n; ++j)
      ASSERT_EQ(back.visibility.raw(i, j), map.visibility.raw(i, j)) << i << " " << j;
  // A dense section of the wrong size is corrupted.
  std::string shortTable = v2;
  putU32(shortTable, at, n + 1);
  resealAll(shortTable);
  EXPECT_EQ(decodeKind(shortTable, map.sceneHash), Kind::Corrupted);
}

TEST(RoadmapFile, MissingFileAndUnwritablePath) {
  try {
    readRoadmap("/nonexistent/dir/map.vtpmap");
    FAIL();
  } catch (const RoadmapFileError& e) {
    EXPECT_EQ(e.kind(), Kind::Io);
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
  try {
    writeRoadmap("/nonexistent/dir/map.vtpmap", sampleMap());
    FAIL();
  } catch (const RoadmapFileError& e) {
    EXPECT_EQ(e.kind(), Kind::Io);
  }
}

}  // namespace
}  // namespace vtp
