// The roadmap file (roadmap_file.h): the writer and the validating reader of every section.
// Over 600 lines: one file format, its writer and reader kept together so that a field's
// layout and its checks change in one place.

#include "vtp/io/roadmap_file.h"

#include "vtp/support/file_paths.h"
#include "vtp/support/input_limits.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <string_view>
#include <thread>
#include <type_traits>

#include "vtp/io/predicate_json.h"
#include "vtp/roadmap/portal_graph.h"
#include "vtp/visibility/visibility_builder.h"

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
  kVisibility = 7,        // version 2: the dense table
  kVisibilityBlocks = 8,  // version 3: the table in blocks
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
  std::size_t left() const { return n_ - at_; }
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

// Slicing-by-8 tables: t[0] the classic byte table, t[k][i] the CRC of byte i followed by k
// zero bytes (Intel's method; 8 bytes per step, about 5 times the byte loop).
std::array<std::array<std::uint32_t, 256>, 8> makeCrcTables() {
  std::array<std::array<std::uint32_t, 256>, 8> t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int k = 0; k < 8; ++k)
      c = (c & 1u) ? 0xedb88320u ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  for (std::uint32_t i = 0; i < 256; ++i)
    for (int k = 1; k < 8; ++k)
      t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xffu];
  return t;
}

std::uint32_t readU32(std::string_view s, std::size_t at) {
  Reader r(s.data() + at, 4, "", "header");
  return r.get<std::uint32_t>();
}
std::uint64_t readU64(std::string_view s, std::size_t at) {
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

// A number for a message: short, whatever its size (no 309-digit expansions).
std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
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
  static const std::array<std::array<std::uint32_t, 256>, 8> t = makeCrcTables();
  const auto* p = static_cast<const unsigned char*>(data);
  crc = ~crc;
  for (; size >= 8; size -= 8, p += 8) {
    const std::uint32_t lo =
        (static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24) ^
        crc;
    crc = t[7][lo & 0xffu] ^ t[6][(lo >> 8) & 0xffu] ^ t[5][(lo >> 16) & 0xffu] ^ t[4][lo >> 24] ^
          t[3][p[4]] ^ t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
  }
  for (; size > 0; --size, ++p)
    crc = t[0][(crc ^ *p) & 0xffu] ^ (crc >> 8);
  return ~crc;
}

namespace {

// Where an encoded roadmap goes: a string, or a file written in pieces.
class Sink {
 public:
  virtual ~Sink() = default;
  virtual void write(const char* p, std::size_t n) = 0;
  virtual void writeAt(std::uint64_t offset, const char* p, std::size_t n) = 0;
};

class StringSink : public Sink {
 public:
  std::string bytes;
  void write(const char* p, std::size_t n) override { bytes.append(p, n); }
  void writeAt(std::uint64_t offset, const char* p, std::size_t n) override {
    bytes.replace(static_cast<std::size_t>(offset), n, p, n);
  }
};

class FileSink : public Sink {
 public:
  explicit FileSink(AtomicFile& f) : file_(f) {}
  void write(const char* p, std::size_t n) override { file_.write(p, n); }
  void writeAt(std::uint64_t offset, const char* p, std::size_t n) override {
    file_.writeAt(offset, p, n);
  }

 private:
  AtomicFile& file_;
};

// The payload passes through `buffer` on its way to the sink (a MB at a time), which keeps
// its size and CRC, so a roadmap file is never held twice in memory.
struct PayloadStream {
  explicit PayloadStream(Sink& s) : sink(s) {}
  void flush(std::size_t atLeast = 0) {
    if (buffer.size() < atLeast || buffer.empty()) return;
    crc = crc32(buffer.data(), buffer.size(), crc);
    size += buffer.size();
    sink.write(buffer.data(), buffer.size());
    buffer.clear();
  }
  Sink& sink;
  std::string buffer;
  std::uint64_t size = 0;
  std::uint32_t crc = 0;
};

void encodeRoadmapTo(const Roadmap& map, Sink& sink) {
  sink.write(std::string(kRoadmapHeaderSize, '\0').data(), kRoadmapHeaderSize);
  PayloadStream stream(sink);
  constexpr std::size_t kFlushBytes = 1u << 20;
  Writer pw(stream.buffer);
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
    stream.flush();
  }
  // The large sections go straight to the stream (their sizes known up front), a MB at a
  // time.
  std::uint64_t sectionEnd = 0;
  const auto begin = [&](std::uint32_t tag, std::uint64_t size) {
    pw.put(tag);
    pw.put(std::uint32_t{0});
    pw.put(size);
    sectionEnd = stream.size + stream.buffer.size() + size;
  };
  const auto end = [&] {
    if (stream.size + stream.buffer.size() != sectionEnd)
      throw std::logic_error("roadmap encoding: a section's size is wrong");
    ++sections;
    stream.flush();
  };
  // SPHR
  begin(kSpheres, 4 + 32ull * map.spheres.size());
  pw.put(static_cast<std::uint32_t>(map.spheres.size()));
  for (const Ball& b : map.spheres) {
    pw.putVec(b.center);
    pw.put(b.radius);
    stream.flush(kFlushBytes);
  }
  end();
  // INSR
  begin(kInsertions, 4 + 16ull * map.insertions.size() + 33);
  pw.put(static_cast<std::uint32_t>(map.insertions.size()));
  for (const SphereInsertion& s : map.insertions) {
    pw.put(s.candidate);
    pw.put(s.rejectedBefore);
    pw.put(s.coverageEstimate);
    stream.flush(kFlushBytes);
  }
  pw.put(map.counts.candidates);
  pw.put(map.counts.insideSphere);
  pw.put(map.counts.insideGeometry);
  pw.put(map.counts.tooSmall);
  pw.put(static_cast<std::uint8_t>(map.counts.stop));
  end();
  // PORT
  begin(kPortals, 4 + 64ull * map.portals.size());
  pw.put(static_cast<std::uint32_t>(map.portals.size()));
  for (const Portal& p : map.portals) {
    pw.putVec(p.disk.center);
    pw.putVec(p.disk.normal);
    pw.put(p.disk.radius);
    pw.put(p.sphereA);
    pw.put(p.sphereB);
    stream.flush(kFlushBytes);
  }
  end();
  // EDGE
  begin(kEdges, 4 + 20ull * map.edges.size());
  pw.put(static_cast<std::uint32_t>(map.edges.size()));
  for (const GraphEdge& e : map.edges) {
    pw.put(e.portalA);
    pw.put(e.portalB);
    pw.put(e.sphere);
    pw.put(e.length);
    stream.flush(kFlushBytes);
  }
  end();
  // COMP
  begin(kComponents, 8 + 4ull * map.component.size());
  pw.put(map.componentCount);
  pw.put(static_cast<std::uint32_t>(map.component.size()));
  for (const std::uint32_t c : map.component) {
    pw.put(c);
    stream.flush(kFlushBytes);
  }
  end();
  // VISB: written in place, no copy of the (possibly GB-sized) blocks into `body`.
  {
    const VisibilityTable& t = map.visibility;
    const std::uint64_t size = 4 + 4 + 4ull * t.size() + 8 + 4ull * t.entries().size() +
                               8ull * t.clusterCount() + t.storedBytes();
    pw.put(static_cast<std::uint32_t>(kVisibilityBlocks));
    pw.put(std::uint32_t{0});
    pw.put(size);
    pw.put(t.size());
    pw.put(VisibilityTable::kCluster);
    for (const std::uint32_t s : t.order())
      pw.put(s);
    pw.put(static_cast<std::uint64_t>(t.entries().size()));
    for (const std::uint32_t e : t.entries()) {
      pw.put(e);
      stream.flush(kFlushBytes);
    }
    for (std::uint32_t a = 0; a < t.clusterCount(); ++a)
      pw.put(static_cast<std::uint64_t>(t.rowStore(a).size()));
    for (std::uint32_t a = 0; a < t.clusterCount(); ++a) {
      stream.flush(kFlushBytes);
      pw.putBytes(t.rowStore(a).data(), t.rowStore(a).size());
    }
    ++sections;
    stream.flush();
  }

  // Header.
  std::string out;
  Writer hw(out);
  hw.putBytes(kMagic, 8);
  hw.put(kRoadmapFileVersion);
  hw.put(static_cast<std::uint32_t>(kRoadmapHeaderSize));
  hw.put(map.sceneHash);
  hw.put(stream.size);
  hw.put(sections);
  hw.put(stream.crc);
  out.append(20, '\0');
  hw.put(crc32(out.data(), out.size()));
  sink.writeAt(0, out.data(), out.size());
}

}  // namespace

std::string encodeRoadmap(const Roadmap& map) {
  StringSink sink;
  encodeRoadmapTo(map, sink);
  return std::move(sink.bytes);
}

namespace {

// `backing`, when set, keeps `bytes` alive (a mapped file): the visibility table's stores
// then stay in it instead of being copied.
Roadmap decodeSections(const char* payload, std::uint64_t payloadSize, std::uint32_t sectionCount,
                       std::uint64_t sceneHash, const std::string& source, const std::string& name,
                       std::optional<std::uint64_t> expectedSceneHash,
                       const std::shared_ptr<const MappedFile>& backing);

// Geometry (a file with valid checksums may still hold any values): what the builder
// derives is what the file says. Every portal is where its two spheres meet, every edge as
// long as its portals lie apart, the components are the edges' own, the spheres within
// r_max and with centres in the domain. A file whose portal centres were moved far away made
// the planner's heuristic inconsistent (7 minutes in the search, then "a bug"); edges of
// length 0 planned a path of a tenth of its cost; one component per portal said "different
// components" for a connected pair (the fifth hostile campaign).
void checkGeometry(const Roadmap& map, const std::string& source) {
  Reader geo(nullptr, 0, source, "geometry");
  const auto near = [](double a, double b, double scale) {
    return std::abs(a - b) <= 1e-9 * (1.0 + scale);
  };
  const double rMax = map.params.rMax;
  const Aabb& d = map.domain;
  const double slack =
      1e-9 * (1.0 + std::max({std::abs(d.lo.x), std::abs(d.lo.y), std::abs(d.lo.z),
                              std::abs(d.hi.x), std::abs(d.hi.y), std::abs(d.hi.z)}));
  for (std::size_t i = 0; i < map.spheres.size(); ++i) {
    const Ball& b = map.spheres[i];
    if (b.radius > rMax * (1.0 + 1e-9))
      geo.fail("sphere " + std::to_string(i) + "'s radius " + fmt(b.radius) + " is above r_max " +
               fmt(rMax));
    const Vec3& c = b.center;
    if (c.x < d.lo.x - slack || c.y < d.lo.y - slack || c.z < d.lo.z - slack ||
        c.x > d.hi.x + slack || c.y > d.hi.y + slack || c.z > d.hi.z + slack)
      geo.fail("sphere " + std::to_string(i) + "'s centre (" + fmt(c.x) + ", " + fmt(c.y) + ", " +
               fmt(c.z) + ") lies outside the domain");
  }
  for (std::size_t i = 0; i < map.portals.size(); ++i) {
    const Portal& p = map.portals[i];
    const Ball& a = map.spheres[p.sphereA];
    const Ball& b = map.spheres[p.sphereB];
    const std::optional<Disk> meet =
        p.sphereA == p.sphereB ? std::nullopt : intersectionCircle(a, b);
    const double scale = std::max({a.radius, b.radius, length(a.center), length(b.center)});
    if (!meet || !(distance(meet->center, p.disk.center) <= 1e-9 * (1.0 + scale)) ||
        !near(meet->radius, p.disk.radius, scale) ||
        !(distance(meet->normal, p.disk.normal) <= 1e-9))
      geo.fail("portal " + std::to_string(i) + " is not where its spheres " +
               std::to_string(p.sphereA) + " and " + std::to_string(p.sphereB) + " meet" +
               (meet ? " (its centre is " + fmt(distance(meet->center, p.disk.center)) +
                           " from their circle's, radius " + fmt(p.disk.radius) + " against " +
                           fmt(meet->radius) + ")"
                     : " (they do not meet)"));
  }
  for (std::size_t i = 0; i < map.edges.size(); ++i) {
    const GraphEdge& e = map.edges[i];
    if (e.portalA == e.portalB)
      geo.fail("edge " + std::to_string(i) + " joins portal " + std::to_string(e.portalA) +
               " to itself");
    const Vec3& pa = map.portals[e.portalA].disk.center;
    const Vec3& pb = map.portals[e.portalB].disk.center;
    const double apart = distance(pa, pb);
    if (!near(e.length, apart, std::max(length(pa), length(pb))))
      geo.fail("edge " + std::to_string(i) + " has length " + fmt(e.length) + ", but its portals " +
               std::to_string(e.portalA) + " and " + std::to_string(e.portalB) + " lie " +
               fmt(apart) + " apart");
    if (map.component[e.portalA] != map.component[e.portalB])
      geo.fail("edge " + std::to_string(i) + " joins portals " + std::to_string(e.portalA) +
               " and " + std::to_string(e.portalB) + " of different components (" +
               std::to_string(map.component[e.portalA]) + " and " +
               std::to_string(map.component[e.portalB]) + ")");
  }
  // No edge crosses a component, so each stored component is a union of the edges' own:
  // equal counts make them the same.
  std::vector<std::uint32_t> own;
  const std::uint32_t count = connectedComponents(map.portals.size(), map.edges, own);
  if (count != map.componentCount)
    geo.fail(std::to_string(map.componentCount) + " components, but the edges make " +
             std::to_string(count));
}

Roadmap decodeFrom(std::string_view bytes, const std::string& source,
                   std::optional<std::uint64_t> expectedSceneHash,
                   const std::shared_ptr<const MappedFile>& backing) {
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
  if (version < 2) {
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
  // The payload's checksum on a second thread while the sections are read (half of a large
  // file's load time each). A mismatch wins over anything the sections said: every error
  // below is rethrown only after the checksum agreed.
  std::uint32_t computedCrc = 0;
  std::thread checksum([&] { computedCrc = crc32(payload, payloadSize); });
  struct Join {
    std::thread& t;
    ~Join() {
      if (t.joinable()) t.join();
    }
  } join{checksum};
  const auto checksumAgrees = [&] {
    checksum.join();
    if (computedCrc != payloadCrc)
      fail(Kind::Corrupted, "corrupted roadmap file (payload checksum mismatch)");
  };
  try {
    Roadmap map = decodeSections(payload, payloadSize, sectionCount, sceneHash, source, name,
                                 expectedSceneHash, backing);
    checksumAgrees();
    return map;
  } catch (...) {
    if (checksum.joinable()) checksumAgrees();
    throw;
  }
}

Roadmap decodeSections(const char* payload, std::uint64_t payloadSize, std::uint32_t sectionCount,
                       std::uint64_t sceneHash, const std::string& source, const std::string& name,
                       std::optional<std::uint64_t> expectedSceneHash,
                       const std::shared_ptr<const MappedFile>& backing) {
  using Kind = RoadmapFileError::Kind;
  const auto fail = [&](Kind kind, const std::string& what) {
    throw RoadmapFileError(kind, name + what);
  };
  if (expectedSceneHash && *expectedSceneHash != sceneHash) {
    fail(Kind::WrongScene, "roadmap file was built for another scene (scene hash " +
                               hex(sceneHash) + ", this scene " + hex(*expectedSceneHash) + ")");
  }

  // Sections.
  Roadmap map;
  map.sceneHash = sceneHash;
  Reader all(payload, payloadSize, source, "list");
  bool haveSpheres = false, haveParams = false;
  std::array<bool, 16> seen{};
  for (std::uint32_t s = 0; s < sectionCount; ++s) {
    const auto tag = all.get<std::uint32_t>();
    all.get<std::uint32_t>();
    const auto size = all.get<std::uint64_t>();
    if (size > payloadSize) all.fail("section size exceeds the payload");
    // A known section twice: the second one silently won (the fifth hostile campaign).
    if (tag < seen.size()) {
      if (seen[tag]) all.fail("section " + std::to_string(tag) + " appears twice");
      seen[tag] = true;
    }
    haveParams = haveParams || tag == kParams;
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
          // A fraction (the spheres stage printed "coverage estimate ... is now nan").
          if (!(i.coverageEstimate >= 0.0f && i.coverageEstimate <= 1.0f))
            r.fail("insertion " + std::to_string(&i - map.insertions.data()) +
                   " has the coverage estimate " + fmt(static_cast<double>(i.coverageEstimate)) +
                   ", not a fraction in [0, 1]");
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
      case kVisibility: {  // version 2's dense table: n (n - 1) / 2 bytes, row i contiguous
        Reader r(data, size, source, "VISI");
        const auto n = r.get<std::uint32_t>();
        if (static_cast<std::uint64_t>(n) * (n - 1) / 2 != size - 4 && n > 1)
          r.fail("table size does not match n");
        if (n <= 1 && size != 4) r.fail("table size does not match n");
        if (VisibilityTable::bytesAtLeast(n) > kDefaultTableBytes)
          r.fail("more spheres than the table's memory limit");
        const auto* q = reinterpret_cast<const std::uint8_t*>(r.bytes(size - 4));
        VisibilityTable t(n);
        std::uint8_t cells[VisibilityTable::kBlockCells];
        const std::uint32_t kS = VisibilityTable::kCluster;
        const auto at = [n](std::uint64_t i, std::uint64_t j) {  // i < j
          return i * (2 * static_cast<std::uint64_t>(n) - i - 1) / 2 + (j - i - 1);
        };
        for (std::uint32_t a = 0; a < t.clusterCount(); ++a)
          for (std::uint32_t b = a; b < t.clusterCount(); ++b) {
            for (std::uint32_t ra = 0; ra < kS; ++ra)
              for (std::uint32_t cb = 0; cb < kS; ++cb) {
                const std::uint32_t i = a * kS + ra, j = b * kS + cb;
                cells[ra * kS + cb] = (i < n && j < n && i < j) ? q[at(i, j)] : 0;
              }
            t.setBlock(a, b, cells);
          }
        map.visibility = std::move(t);
        break;
      }
      case kVisibilityBlocks: {
        Reader r(data, size, source, "VISB");
        const auto n = r.get<std::uint32_t>();
        if (r.get<std::uint32_t>() != VisibilityTable::kCluster) r.fail("unknown cluster size");
        if (n > (size - 8) / 4) r.fail("count exceeds the section");
        std::vector<std::uint32_t> order(n);
        for (std::uint32_t& o : order)
          o = r.get<std::uint32_t>();
        const auto entryCount = r.get<std::uint64_t>();
        const std::uint64_t clusters = (static_cast<std::uint64_t>(n) + 15) / 16;
        if (entryCount != clusters * (clusters + 1) / 2)
          r.fail("block index size does not match n");
        if (entryCount > (size - 16 - 4ull * n) / 4 || clusters > (size - 16 - 4ull * n) / 12)
          r.fail("count exceeds the section");
        std::vector<std::uint32_t> entries(entryCount);
        for (std::uint32_t& e : entries)
          e = r.get<std::uint32_t>();
        std::vector<std::uint64_t> rowBytes(clusters);
        std::uint64_t storedBytes = 0;
        for (std::uint64_t& b : rowBytes) {
          b = r.get<std::uint64_t>();
          if (b > size) r.fail("a cluster row larger than the section");
          storedBytes += b;
        }
        const std::uint64_t rest = size - (16 + 4ull * n + 4ull * entryCount + 8ull * clusters);
        if (storedBytes != rest) r.fail("stored blocks do not fill the section");
        try {
          if (backing) {
            std::vector<std::span<const std::uint8_t>> views(clusters);
            for (std::uint64_t a = 0; a < clusters; ++a)
              views[a] = {reinterpret_cast<const std::uint8_t*>(r.bytes(rowBytes[a])),
                          static_cast<std::size_t>(rowBytes[a])};
            map.visibility = VisibilityTable::fromViews(std::move(order), std::move(entries),
                                                        std::move(views), backing);
          } else {
            std::vector<VisibilityTable::RowStore> rows(clusters);
            for (std::uint64_t a = 0; a < clusters; ++a) {
              const auto* p = reinterpret_cast<const std::uint8_t*>(r.bytes(rowBytes[a]));
              rows[a].assign(p, p + rowBytes[a]);
            }
            map.visibility =
                VisibilityTable::fromParts(std::move(order), std::move(entries), std::move(rows));
          }
        } catch (const std::invalid_argument& e) {
          r.fail(e.what());
        }
        break;
      }
      default:
        break;  // a section added later within this version
    }
  }

  // Nothing after the sections the header announces (a count one short hid the table).
  if (all.left() != 0) all.fail(std::to_string(all.left()) + " bytes after the last section");

  // Values (a file with valid checksums may still hold any bits): every number finite and
  // within the documented limits, so that no NaN, infinity or 1e20 reaches Embree (which
  // asserts), the search (a negative edge length never ends) or an output.
  {
    Reader values(nullptr, 0, source, "values");
    const auto finiteVec = [](const Vec3& v) {
      return std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate &&
             std::abs(v.z) <= kMaxCoordinate;
    };
    const SamplerParams& p = map.params;
    if (!(map.cameraRadius >= 0.0 && map.cameraRadius <= kMaxCoordinate))
      values.fail("camera radius " + fmt(map.cameraRadius) + " is not a length");
    if (map.visibilityRays < 0 || map.visibilityRays > 65536 || map.earlyStopRays < 0 ||
        map.earlyStopRays > 65536)
      values.fail("ray counts K = " + std::to_string(map.visibilityRays) +
                  ", k0 = " + std::to_string(map.earlyStopRays) + " outside 0 to 65536");
    if (!(p.rMin >= 0.0 && p.rMin <= kMaxCoordinate && p.rMax >= 0.0 && p.rMax <= kMaxCoordinate))
      values.fail("r_min or r_max is not a length");
    if (!(p.rMin <= p.rMax))
      values.fail("r_min " + fmt(p.rMin) + " is larger than r_max " + fmt(p.rMax));
    const auto fraction = [](double v) { return v >= 0.0 && v <= 1.0; };
    if (!fraction(p.coverage) || !fraction(map.coverage) || !fraction(map.stoppingCoverage))
      values.fail("a coverage is not a fraction in [0, 1] (target " + fmt(p.coverage) +
                  ", measured " + fmt(map.coverage) + ", stopping estimate " +
                  fmt(map.stoppingCoverage) + ")");
    if (p.coverageSamples < 0 || p.rejectionBudget < 0)
      values.fail("a negative count (coverage samples " + std::to_string(p.coverageSamples) +
                  ", rejection budget " + std::to_string(p.rejectionBudget) + ")");
    if (p.domain && (!finiteVec(p.domain->lo) || !finiteVec(p.domain->hi)))
      values.fail("the sampler's domain is not within +-" + fmt(kMaxCoordinate));
    const Aabb none;  // an empty roadmap's domain: the empty box
    const bool emptyBox = map.domain.lo == none.lo && map.domain.hi == none.hi;
    if (!emptyBox && (!finiteVec(map.domain.lo) || !finiteVec(map.domain.hi)))
      values.fail("the domain is not within +-" + fmt(kMaxCoordinate));
    for (std::size_t i = 0; i < map.spheres.size(); ++i) {
      const Ball& b = map.spheres[i];
      if (!finiteVec(b.center) || !(b.radius > 0.0 && b.radius <= kMaxCoordinate))
        values.fail("sphere " + std::to_string(i) + " is not a ball within +-" +
                    fmt(kMaxCoordinate) + " (radius " + fmt(b.radius) + ")");
    }
    for (std::size_t i = 0; i < map.portals.size(); ++i) {
      const Disk& d = map.portals[i].disk;
      if (!finiteVec(d.center) || !(d.radius >= 0.0 && d.radius <= kMaxCoordinate) ||
          !(std::abs(length(d.normal) - 1.0) <= 1e-6))
        values.fail("portal " + std::to_string(i) + " is not a disk (radius " + fmt(d.radius) +
                    ", normal of length " + fmt(length(d.normal)) + ")");
    }
    for (std::size_t i = 0; i < map.edges.size(); ++i)
      if (!(map.edges[i].length >= 0.0 && map.edges[i].length <= kMaxCoordinate))
        values.fail("edge " + std::to_string(i) + " has length " + fmt(map.edges[i].length));
  }

  // Cross-references.
  Reader check(nullptr, 0, source, "references");
  if (!haveSpheres) check.fail("no spheres section");
  if (!haveParams) check.fail("no parameters section (PARM)");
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
  // A roadmap built with K > 0 rays has its table: without it every sphere would read as
  // fully visible, and the planner would plan another query (the campaign cut VISB out).
  if (map.visibilityRays > 0 && n > 0 && map.visibility.size() != n)
    check.fail("built with K = " + std::to_string(map.visibilityRays) +
               " visibility rays, but it holds no visibility table");
  checkGeometry(map, source);
  return map;
}

}  // namespace

Roadmap decodeRoadmap(std::string_view bytes, const std::string& source,
                      std::optional<std::uint64_t> expectedSceneHash) {
  return decodeFrom(bytes, source, expectedSceneHash, nullptr);
}

bool writeRoadmap(const std::string& path, const Roadmap& map, bool replace) {
  try {
    AtomicFile file(path);
    FileSink sink(file);
    encodeRoadmapTo(map, sink);
    return file.commit(replace ? AtomicFile::WhenExists::Replace : AtomicFile::WhenExists::Keep);
  } catch (const InputError& e) {
    throw RoadmapFileError(RoadmapFileError::Kind::Io, e.what());
  }
}

Roadmap readRoadmap(const std::string& path, std::optional<std::uint64_t> expectedSceneHash) {
  std::shared_ptr<const MappedFile> file;
  try {
    file = MappedFile::open(path, "roadmap file");
  } catch (const InputError& e) {
    throw RoadmapFileError(RoadmapFileError::Kind::Io, e.what());
  }
  Roadmap map = decodeFrom(file->bytes(), path, expectedSceneHash, file);
  // The checksum touched every page; the planner reads one row of the table per query, so
  // only the pages it reads need to stay (they come back from the page cache on use).
  file->release();
  return map;
}

}  // namespace vtp
