#include "vtp/io/roadmap_file.h"

#include "vtp/support/file_paths.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <type_traits>

#include "vtp/io/predicate_json.h"

namespace vtp {
namespace {

constexpr char kMagic[8] = {'V', 'T', 'P', 'R', 'O', 'A', 'D', 'M'};

enum Tag : std::uint32_t {
  kParams = 1,
  kSpheres = 2,
  kInsertions = 3,
  kPortals = 4,
  kEdges = 5,
  kComponents = 6,
  kVisibility = 7,
};

// --- little-endian writing ------------------------------------------------------------
class Writer {
 public:
  explicit Writer(std::string& out) : out_(out) {}
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
    out_.append(reinterpret_cast<const char*>(b), sizeof(T));
  }
  void putVec(const Vec3& v) {
    put(v.x);
    put(v.y);
    put(v.z);
  }
  void putBytes(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }

 private:
  std::string& out_;
};

// --- bounds-checked reading; a short read is a malformed (corrupted) file ----------------
class Reader {
 public:
  Reader(const char* p, std::size_t n, const std::string& source, const char* section)
      : p_(p), n_(n), source_(source), section_(section) {}
  template <class T>
  T get() {
    need(sizeof(T));
    unsigned char b[sizeof(T)];
    std::memcpy(b, p_ + at_, sizeof(T));
    if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
    at_ += sizeof(T);
    T v;
    std::memcpy(&v, b, sizeof(T));
    return v;
  }
  Vec3 getVec() {
    const double x = get<double>(), y = get<double>(), z = get<double>();
    return {x, y, z};
  }
  // A count of items of itemSize bytes each that must fit in what is left.
  std::uint32_t getCount(std::size_t itemSize) {
    const auto n = get<std::uint32_t>();
    if (itemSize > 0 && n > (n_ - at_) / itemSize) fail("count exceeds the section");
    return n;
  }
  const char* bytes(std::size_t n) {
    need(n);
    const char* p = p_ + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw RoadmapFileError(
        RoadmapFileError::Kind::Corrupted,
        "\"" + source_ + "\": corrupted roadmap file (section " + section_ + ": " + what + ")");
  }

 private:
  void need(std::size_t k) const {
    if (k > n_ - at_) fail("shorter than its contents");
  }
  const char* p_;
  std::size_t n_;
  std::size_t at_ = 0;
  std::string source_;
  const char* section_;
};

std::array<std::uint32_t, 256> makeCrcTable() {
  std::array<std::uint32_t, 256> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k)
      c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    t[i] = c;
  }
  return t;
}

std::uint32_t readU32(const std::string& s, std::size_t at) {
  Reader r(s.data() + at, 4, "", "header");
  return r.get<std::uint32_t>();
}
std::uint64_t readU64(const std::string& s, std::size_t at) {
  Reader r(s.data() + at, 8, "", "header");
  return r.get<std::uint64_t>();
}

void section(Writer& w, std::uint32_t tag, const std::string& body, std::uint32_t& count) {
  w.put(tag);
  w.put(std::uint32_t{0});
  w.put(static_cast<std::uint64_t>(body.size()));
  w.putBytes(body.data(), body.size());
  ++count;
}

std::string hex(std::uint64_t v) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

const char* roadmapFileErrorName(RoadmapFileError::Kind kind) {
  switch (kind) {
    case RoadmapFileError::Kind::Io:
      return "unreadable";
    case RoadmapFileError::Kind::Truncated:
      return "truncated";
    case RoadmapFileError::Kind::NotRoadmap:
      return "not a roadmap file";
    case RoadmapFileError::Kind::Corrupted:
      return "corrupted";
    case RoadmapFileError::Kind::NewerVersion:
      return "newer version";
    case RoadmapFileError::Kind::OlderVersion:
      return "older version";
    case RoadmapFileError::Kind::WrongScene:
      return "wrong scene";
  }
  return "unknown";
}

std::uint32_t crc32(const void* data, std::size_t size, std::uint32_t crc) {
  static const std::array<std::uint32_t, 256> table = makeCrcTable();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (std::size_t k = 0; k < size; ++k)
    crc = table[(crc ^ p[k]) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

std::string encodeRoadmap(const Roadmap& map) {
  std::string payload;
  Writer pw(payload);
  std::uint32_t sections = 0;
  std::string body;

  // PARM
  {
    body.clear();
    Writer w(body);
    const SamplerParams& p = map.params;
    w.put(p.rMin);
    w.put(p.rMax);
    w.put(p.coverage);
    w.put(p.seed);
    w.put(static_cast<std::int32_t>(p.rejectionBudget));
    w.put(p.centerEpsilon);
    w.put(p.clearanceEpsilon);
    w.put(static_cast<std::int32_t>(p.coverageSamples));
    w.put(static_cast<std::uint8_t>(p.domain ? 1 : 0));
    w.putVec(p.domain ? p.domain->lo : Vec3{});
    w.putVec(p.domain ? p.domain->hi : Vec3{});
    w.put(map.cameraRadius);
    w.put(static_cast<std::int32_t>(map.visibilityRays));
    w.put(static_cast<std::int32_t>(map.earlyStopRays));
    w.putVec(map.domain.lo);
    w.putVec(map.domain.hi);
    w.put(map.coverage);
    w.put(map.stoppingCoverage);
    section(pw, kParams, body, sections);
  }
  // SPHR
  {
    body.clear();
    Writer w(body);
    w.put(static_cast<std::uint32_t>(map.spheres.size()));
    for (const Ball& b : map.spheres) {
      w.putVec(b.center);
      w.put(b.radius);
    }
    section(pw, kSpheres, body, sections);
  }
  // INSR
  {
    body.clear();
    Writer w(body);
    w.put(static_cast<std::uint32_t>(map.insertions.size()));
    for (const SphereInsertion& s : map.insertions) {
      w.put(s.candidate);
      w.put(s.rejectedBefore);
      w.put(s.coverageEstimate);
    }
    w.put(map.counts.candidates);
    w.put(map.counts.insideSphere);
    w.put(map.counts.insideGeometry);
    w.put(map.counts.tooSmall);
    w.put(static_cast<std::uint8_t>(map.counts.stop));
    section(pw, kInsertions, body, sections);
  }
  // PORT
  {
    body.clear();
    Writer w(body);
    w.put(static_cast<std::uint32_t>(map.portals.size()));
    for (const Portal& p : map.portals) {
      w.putVec(p.disk.center);
      w.putVec(p.disk.normal);
      w.put(p.disk.radius);
      w.put(p.sphereA);
      w.put(p.sphereB);
    }
    section(pw, kPortals, body, sections);
  }
  // EDGE
  {
    body.clear();
    Writer w(body);
    w.put(static_cast<std::uint32_t>(map.edges.size()));
    for (const GraphEdge& e : map.edges) {
      w.put(e.portalA);
      w.put(e.portalB);
      w.put(e.sphere);
      w.put(e.length);
    }
    section(pw, kEdges, body, sections);
  }
  // COMP
  {
    body.clear();
    Writer w(body);
    w.put(map.componentCount);
    w.put(static_cast<std::uint32_t>(map.component.size()));
    for (const std::uint32_t c : map.component)
      w.put(c);
    section(pw, kComponents, body, sections);
  }
  // VISI: written in place, no copy of the (possibly GB-sized) table into `body`.
  {
    const std::vector<std::uint8_t>& q = map.visibility.data();
    pw.put(static_cast<std::uint32_t>(kVisibility));
    pw.put(std::uint32_t{0});
    pw.put(static_cast<std::uint64_t>(4 + q.size()));
    pw.put(map.visibility.size());
    pw.putBytes(q.data(), q.size());
    ++sections;
  }

  // Header.
  std::string out;
  out.reserve(kRoadmapHeaderSize + payload.size());
  Writer hw(out);
  hw.putBytes(kMagic, 8);
  hw.put(kRoadmapFileVersion);
  hw.put(static_cast<std::uint32_t>(kRoadmapHeaderSize));
  hw.put(map.sceneHash);
  hw.put(static_cast<std::uint64_t>(payload.size()));
  hw.put(sections);
  hw.put(crc32(payload.data(), payload.size()));
  out.append(20, '\0');
  hw.put(crc32(out.data(), out.size()));
  out += payload;
  return out;
}

Roadmap decodeRoadmap(const std::string& bytes, const std::string& source,
                      std::optional<std::uint64_t> expectedSceneHash) {
  using Kind = RoadmapFileError::Kind;
  const std::string name = "\"" + source + "\": ";
  const auto fail = [&](Kind kind, const std::string& what) {
    throw RoadmapFileError(kind, name + what);
  };

  // Header: the stable first 16 bytes, then the rest.
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), kMagic, 8) != 0) {
    fail(Kind::NotRoadmap, "not a roadmap file (no VTPROADM magic)");
  }
  if (bytes.size() < 8 && std::memcmp(bytes.data(), kMagic, bytes.size()) != 0) {
    fail(Kind::NotRoadmap, "not a roadmap file (no VTPROADM magic)");
  }
  if (bytes.size() < 16) {
    fail(Kind::Truncated, "truncated roadmap file (" + std::to_string(bytes.size()) +
                              " bytes, shorter than the " + std::to_string(kRoadmapHeaderSize) +
                              "-byte header)");
  }
  const std::uint32_t version = readU32(bytes, 8);
  const std::uint32_t headerSize = readU32(bytes, 12);
  if (headerSize < kRoadmapHeaderSize || headerSize > (1u << 20)) {
    fail(Kind::Corrupted,
         "corrupted roadmap file (header size " + std::to_string(headerSize) + ")");
  }
  if (bytes.size() < headerSize) {
    fail(Kind::Truncated, "truncated roadmap file (" + std::to_string(bytes.size()) +
                              " bytes, shorter than the " + std::to_string(headerSize) +
                              "-byte header)");
  }
  if (crc32(bytes.data(), headerSize - 4) != readU32(bytes, headerSize - 4)) {
    fail(Kind::Corrupted, "corrupted roadmap file (header checksum mismatch)");
  }
  if (version > kRoadmapFileVersion) {
    fail(Kind::NewerVersion, "roadmap file version " + std::to_string(version) +
                                 " is newer than this build reads (up to " +
                                 std::to_string(kRoadmapFileVersion) + "); update vtp");
  }
  if (version == 0) fail(Kind::Corrupted, "corrupted roadmap file (version 0)");
  if (version < kRoadmapFileVersion) {
    fail(Kind::OlderVersion,
         "roadmap file version " + std::to_string(version) +
             " was built before the camera's configuration space (its spheres are not usable "
             "balls, SPEC 2.0); rebuild it with `vtp build`");
  }
  const std::uint64_t sceneHash = readU64(bytes, 16);
  const std::uint64_t payloadSize = readU64(bytes, 24);
  const std::uint32_t sectionCount = readU32(bytes, 32);
  const std::uint32_t payloadCrc = readU32(bytes, 36);
  const std::uint64_t available = bytes.size() - headerSize;
  if (available < payloadSize) {
    fail(Kind::Truncated, "truncated roadmap file (" + std::to_string(bytes.size()) +
                              " bytes, the header announces " +
                              std::to_string(headerSize + payloadSize) + ")");
  }
  if (available > payloadSize) {
    fail(Kind::Corrupted, "corrupted roadmap file (" + std::to_string(available - payloadSize) +
                              " bytes after the payload)");
  }
  const char* payload = bytes.data() + headerSize;
  if (crc32(payload, payloadSize) != payloadCrc) {
    fail(Kind::Corrupted, "corrupted roadmap file (payload checksum mismatch)");
  }
  if (expectedSceneHash && *expectedSceneHash != sceneHash) {
    fail(Kind::WrongScene, "roadmap file was built for another scene (scene hash " +
                               hex(sceneHash) + ", this scene " + hex(*expectedSceneHash) + ")");
  }

  // Sections.
  Roadmap map;
  map.sceneHash = sceneHash;
  Reader all(payload, payloadSize, source, "list");
  bool haveSpheres = false;
  for (std::uint32_t s = 0; s < sectionCount; ++s) {
    const auto tag = all.get<std::uint32_t>();
    all.get<std::uint32_t>();
    const auto size = all.get<std::uint64_t>();
    if (size > payloadSize) all.fail("section size exceeds the payload");
    const char* data = all.bytes(size);
    switch (tag) {
      case kParams: {
        Reader r(data, size, source, "PARM");
        SamplerParams& p = map.params;
        p.rMin = r.get<double>();
        p.rMax = r.get<double>();
        p.coverage = r.get<double>();
        p.seed = r.get<std::uint64_t>();
        p.rejectionBudget = r.get<std::int32_t>();
        p.centerEpsilon = r.get<double>();
        p.clearanceEpsilon = r.get<double>();
        p.coverageSamples = r.get<std::int32_t>();
        const bool hasDomain = r.get<std::uint8_t>() != 0;
        Aabb d;
        d.lo = r.getVec();
        d.hi = r.getVec();
        if (hasDomain) p.domain = d;
        map.cameraRadius = r.get<double>();
        p.cameraRadius = map.cameraRadius;
        map.visibilityRays = r.get<std::int32_t>();
        map.earlyStopRays = r.get<std::int32_t>();
        map.domain.lo = r.getVec();
        map.domain.hi = r.getVec();
        map.coverage = r.get<double>();
        map.stoppingCoverage = r.get<double>();
        break;
      }
      case kSpheres: {
        Reader r(data, size, source, "SPHR");
        map.spheres.resize(r.getCount(32));
        for (Ball& b : map.spheres) {
          b.center = r.getVec();
          b.radius = r.get<double>();
        }
        haveSpheres = true;
        break;
      }
      case kInsertions: {
        Reader r(data, size, source, "INSR");
        map.insertions.resize(r.getCount(16));
        for (SphereInsertion& i : map.insertions) {
          i.candidate = r.get<std::uint64_t>();
          i.rejectedBefore = r.get<std::uint32_t>();
          i.coverageEstimate = r.get<float>();
        }
        map.counts.candidates = r.get<std::uint64_t>();
        map.counts.insideSphere = r.get<std::uint64_t>();
        map.counts.insideGeometry = r.get<std::uint64_t>();
        map.counts.tooSmall = r.get<std::uint64_t>();
        const auto stop = r.get<std::uint8_t>();
        if (stop > 2) r.fail("unknown stop reason");
        map.counts.stop = static_cast<SamplerCounts::StopReason>(stop);
        break;
      }
      case kPortals: {
        Reader r(data, size, source, "PORT");
        map.portals.resize(r.getCount(64));
        for (Portal& p : map.portals) {
          p.disk.center = r.getVec();
          p.disk.normal = r.getVec();
          p.disk.radius = r.get<double>();
          p.sphereA = r.get<std::uint32_t>();
          p.sphereB = r.get<std::uint32_t>();
        }
        break;
      }
      case kEdges: {
        Reader r(data, size, source, "EDGE");
        map.edges.resize(r.getCount(20));
        for (GraphEdge& e : map.edges) {
          e.portalA = r.get<std::uint32_t>();
          e.portalB = r.get<std::uint32_t>();
          e.sphere = r.get<std::uint32_t>();
          e.length = r.get<double>();
        }
        break;
      }
      case kComponents: {
        Reader r(data, size, source, "COMP");
        map.componentCount = r.get<std::uint32_t>();
        map.component.resize(r.getCount(4));
        for (std::uint32_t& c : map.component)
          c = r.get<std::uint32_t>();
        break;
      }
      case kVisibility: {
        Reader r(data, size, source, "VISI");
        const auto n = r.get<std::uint32_t>();
        if (n > VisibilityTable::kMaxSpheres) r.fail("more spheres than supported");
        if (VisibilityTable::bytesFor(n) != size - 4) r.fail("table size does not match n");
        VisibilityTable t(n);
        const char* table = r.bytes(size - 4);
        if (size > 4) std::memcpy(t.data().data(), table, size - 4);  // empty: no pointer
        map.visibility = std::move(t);
        break;
      }
      default:
        break;  // a section added later within this version
    }
  }

  // Cross-references.
  Reader check(nullptr, 0, source, "references");
  if (!haveSpheres) check.fail("no spheres section");
  const std::size_t n = map.spheres.size();
  if (!map.insertions.empty() && map.insertions.size() != n) check.fail("insertions != spheres");
  for (const Portal& p : map.portals)
    if (p.sphereA >= n || p.sphereB >= n) check.fail("portal names a missing sphere");
  for (const GraphEdge& e : map.edges)
    if (e.portalA >= map.portals.size() || e.portalB >= map.portals.size() || e.sphere >= n)
      check.fail("edge names a missing portal or sphere");
  auto inPortal = [&](std::uint32_t portal, std::uint32_t sphere) {
    return map.portals[portal].sphereA == sphere || map.portals[portal].sphereB == sphere;
  };
  for (const GraphEdge& e : map.edges)
    if (!inPortal(e.portalA, e.sphere) || !inPortal(e.portalB, e.sphere))
      check.fail("edge's parent sphere is not a sphere of both its portals");
  if (map.component.size() != map.portals.size()) check.fail("components != portals");
  if (map.componentCount > map.portals.size())
    check.fail("more components (" + std::to_string(map.componentCount) + ") than portals (" +
               std::to_string(map.portals.size()) + ")");
  std::vector<std::uint8_t> used(map.componentCount, 0);
  for (const std::uint32_t c : map.component) {
    if (c >= map.componentCount) check.fail("component id out of range");
    used[c] = 1;
  }
  if (std::find(used.begin(), used.end(), 0) != used.end())
    check.fail("a component id without a portal");
  if (map.visibility.size() != 0 && map.visibility.size() != n) check.fail("table size != spheres");
  return map;
}

void writeRoadmap(const std::string& path, const Roadmap& map) {
  try {
    writeFileAtomically(path, encodeRoadmap(map));
  } catch (const InputError& e) {
    throw RoadmapFileError(RoadmapFileError::Kind::Io, e.what());
  }
}

Roadmap readRoadmap(const std::string& path, std::optional<std::uint64_t> expectedSceneHash) {
  std::string bytes;
  try {
    bytes = readInputFile(path, "roadmap file");
  } catch (const InputError& e) {
    throw RoadmapFileError(RoadmapFileError::Kind::Io, e.what());
  }
  return decodeRoadmap(bytes, path, expectedSceneHash);
}

}  // namespace vtp
