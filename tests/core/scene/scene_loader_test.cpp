// Loading scenes with assimp: real datasets, every common format, user transforms, errors.
#include "vtp/scene/scene_loader.h"
#include "vtp/support/sanitizers.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace vtp {
namespace {

namespace fs = std::filesystem;

// A box (0,0,0)-(1,2,3): 8 corners, 12 outward triangles (right-hand rule).
const Vec3 kCorners[8] = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0},
                          {0, 0, 3}, {1, 0, 3}, {1, 2, 3}, {0, 2, 3}};
const int kFaces[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                           {3, 7, 6}, {3, 6, 2}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};

class TempDir {
 public:
  TempDir() {
    path_ = fs::temp_directory_path() /
            ("vtp_scene_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string file(const std::string& name, const std::string& text) const {
    const fs::path p = path_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

std::string cubeObj() {
  std::ostringstream s;
  s << "# box\n";
  for (const Vec3& v : kCorners)
    s << "v " << v.x << " " << v.y << " " << v.z << "\n";
  for (const auto& f : kFaces)
    s << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  return s.str();
}

std::string cubePly() {
  std::ostringstream s;
  s << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
       "property float z\nelement face 12\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : kCorners)
    s << v.x << " " << v.y << " " << v.z << "\n";
  for (const auto& f : kFaces)
    s << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return s.str();
}

std::string cubeOff() {
  std::ostringstream s;
  s << "OFF\n8 12 0\n";
  for (const Vec3& v : kCorners)
    s << v.x << " " << v.y << " " << v.z << "\n";
  for (const auto& f : kFaces)
    s << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  return s.str();
}

std::string cubeStl() {
  std::ostringstream s;
  s << "solid box\n";
  for (const auto& f : kFaces) {
    const Vec3 n =
        normalized(cross(kCorners[f[1]] - kCorners[f[0]], kCorners[f[2]] - kCorners[f[0]]));
    s << " facet normal " << n.x << " " << n.y << " " << n.z << "\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Vec3& v = kCorners[f[k]];
      s << "   vertex " << v.x << " " << v.y << " " << v.z << "\n";
    }
    s << "  endloop\n endfacet\n";
  }
  s << "endsolid box\n";
  return s.str();
}

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += {t[(v >> 18) & 63], t[(v >> 12) & 63], t[(v >> 6) & 63], t[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    out += {t[(v >> 18) & 63], t[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += {t[(v >> 18) & 63], t[(v >> 12) & 63], t[(v >> 6) & 63], '='};
  }
  return out;
}

// The box's glTF buffer: 8 float3 positions (each followed by a spare float -7 when
// `padded`, a 16-byte stride), then 36 uint16 indices.
std::string cubeBuffer(bool padded = false) {
  std::string bin;
  for (const Vec3& v : kCorners) {
    const float f[4] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z),
                        -7.0f};
    bin.append(reinterpret_cast<const char*>(f), padded ? 16 : 12);
  }
  for (const auto& f : kFaces) {
    for (int k = 0; k < 3; ++k) {
      const auto i = static_cast<std::uint16_t>(f[k]);
      bin.append(reinterpret_cast<const char*>(&i), 2);
    }
  }
  return bin;
}

// glTF 2.0 with the buffer as a data URI: 8 float3 positions then 36 uint16 indices.
std::string cubeGltf() {
  const std::string bin = cubeBuffer();
  std::ostringstream s;
  s << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1,"mode":4}]}],)"
    << R"("buffers":[{"byteLength":)" << bin.size()
    << R"(,"uri":"data:application/octet-stream;base64,)" << base64(bin) << R"("}],)"
    << R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},)"
    << R"({"buffer":0,"byteOffset":96,"byteLength":72}],)"
    << R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3",)"
    << R"("min":[0,0,0],"max":[1,2,3]},)"
    << R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
  return s.str();
}

// COLLADA with a unit and an up axis, and the box instanced by two nodes.
std::string cubeDae(const std::string& up, double meter) {
  std::ostringstream pos, idx;
  for (const Vec3& v : kCorners)
    pos << v.x << " " << v.y << " " << v.z << " ";
  for (const auto& f : kFaces)
    idx << f[0] << " " << f[1] << " " << f[2] << " ";
  std::ostringstream s;
  s << R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="u" meter=")"
    << meter << R"("/><up_axis>)" << up << R"(</up_axis></asset>
  <library_geometries><geometry id="box"><mesh>
    <source id="box-pos"><float_array id="box-pos-a" count="24">)"
    << pos.str() << R"(</float_array>
      <technique_common><accessor source="#box-pos-a" count="8" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="box-v"><input semantic="POSITION" source="#box-pos"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#box-v" offset="0"/><p>)"
    << idx.str() << R"(</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s">
    <node id="a"><instance_geometry url="#box"/></node>
    <node id="b"><translate>10 0 0</translate><instance_geometry url="#box"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)";
  return s.str();
}

void expectBox(const Aabb& b, const Vec3& lo, const Vec3& hi, double tol = 1e-6) {
  EXPECT_NEAR(b.lo.x, lo.x, tol);
  EXPECT_NEAR(b.lo.y, lo.y, tol);
  EXPECT_NEAR(b.lo.z, lo.z, tol);
  EXPECT_NEAR(b.hi.x, hi.x, tol);
  EXPECT_NEAR(b.hi.y, hi.y, tol);
  EXPECT_NEAR(b.hi.z, hi.z, tol);
}

// Signed volume (divergence theorem): positive for a closed outward-oriented mesh.
double signedVolume(const TriangleMesh& m) {
  double v = 0.0;
  for (const auto& t : m.triangles)
    v += dot(m.vertices[t[0]], cross(m.vertices[t[1]], m.vertices[t[2]])) / 6.0;
  return v;
}

TEST(SceneLoader, EveryFormatLoadsTheSameBox) {
  const TempDir dir;
  const std::map<std::string, std::string> files = {{"box.obj", cubeObj()},
                                                    {"box.ply", cubePly()},
                                                    {"box.off", cubeOff()},
                                                    {"box.stl", cubeStl()},
                                                    {"box.gltf", cubeGltf()}};
  for (const auto& [name, text] : files) {
    SCOPED_TRACE(name);
    LoadReport report;
    const TriangleMesh m = loadScene(dir.file(name, text), {}, &report);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(report.triangles, 12u);
    EXPECT_EQ(report.degenerateDropped, 0u);
    expectBox(report.bounds, {0, 0, 0}, {1, 2, 3});
    expectBox(m.bounds(), {0, 0, 0}, {1, 2, 3});
    EXPECT_NEAR(signedVolume(m), 6.0, 1e-9) << "winding must survive the import";
  }
}

TEST(SceneLoader, ColladaUnitUpAxisAndInstancing) {
  const TempDir dir;
  // Y-up, metres: the box and its instance 10 m along x.
  {
    const TriangleMesh m = loadScene(dir.file("y.dae", cubeDae("Y_UP", 1.0)));
    EXPECT_EQ(m.triangles.size(), 24u) << "both node instances";
    expectBox(m.bounds(), {0, 0, 0}, {11, 2, 3});
    EXPECT_NEAR(signedVolume(m), 12.0, 1e-9);
  }
  // Z-up, centimetres: assimp applies both (file z becomes +y, file y becomes -z).
  {
    const TriangleMesh m = loadScene(dir.file("z.dae", cubeDae("Z_UP", 0.01)));
    EXPECT_EQ(m.triangles.size(), 24u);
    expectBox(m.bounds(), {0, 0, -0.02}, {0.11, 0.03, 0});
    EXPECT_NEAR(signedVolume(m), 12.0e-6, 1e-9 * 12.0e-6 + 1e-11);  // float vertices
  }
}

TEST(SceneLoader, UserScaleAndUpAxis) {
  const TempDir dir;
  const std::string obj = dir.file("box.obj", cubeObj());
  LoadOptions o;
  o.scale = 2.0;
  expectBox(loadScene(obj, o).bounds(), {0, 0, 0}, {2, 4, 6});
  o.scale = 1.0;
  o.up = UpAxis::Z;  // file z becomes +y, file y becomes -z
  TriangleMesh m = loadScene(obj, o);
  expectBox(m.bounds(), {0, 0, -2}, {1, 3, 0});
  EXPECT_NEAR(signedVolume(m), 6.0, 1e-9) << "a rotation keeps the orientation";
  o.up = UpAxis::X;  // file x becomes +y, file y becomes -x
  m = loadScene(obj, o);
  expectBox(m.bounds(), {-2, 0, 0}, {0, 1, 3});
  EXPECT_NEAR(signedVolume(m), 6.0, 1e-9);
  // A negated 0 is +0: a domain's corner printed as "(-0, 1, 3)" (the hostile campaign).
  for (const UpAxis up : {UpAxis::X, UpAxis::Z}) {
    o.up = up;
    for (const Vec3& v : loadScene(obj, o).vertices)
      for (const double c : {v.x, v.y, v.z})
        EXPECT_FALSE(c == 0.0 && std::signbit(c)) << v.x << ", " << v.y << ", " << v.z;
  }
  o.up = UpAxis::Y;
  expectBox(loadScene(obj, o).bounds(), {0, 0, 0}, {1, 2, 3});
  o.scale = 0.0;
  EXPECT_THROW(loadScene(obj, o), SceneError);
  // Smaller than a millionth across (3e-7 here) is refused by name: a box scaled by 1e-14
  // got spheres inside its solid (the fourth hostile campaign).
  o.scale = 1e-7;
  try {
    loadScene(obj, o);
    ADD_FAILURE() << "a scene 3e-7 across accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("the scene is 3e-07 units across, below the smallest "
                                         "of 1e-06"),
              std::string::npos)
        << e.what();
  }
  o.scale = 1e-6;
  expectBox(loadScene(obj, o).bounds(), {0, 0, 0}, {1e-6, 2e-6, 3e-6});
}

TEST(SceneLoader, DegenerateTrianglesAreDroppedAndCounted) {
  const TempDir dir;
  std::string obj = cubeObj();
  obj += "v 5 5 5\nv 6 6 6\nv 7 7 7\nf 9 10 11\n";  // collinear: zero area
  obj += "f 1 1 2\n";                               // repeated corner
  LoadReport report;
  const TriangleMesh m = loadScene(dir.file("degenerate.obj", obj), {}, &report);
  EXPECT_EQ(m.triangles.size(), 12u);
  EXPECT_GE(report.degenerateDropped, 1u);
  expectBox(m.bounds(), {0, 0, 0}, {1, 2, 3});  // vertices of dropped triangles do not count
}

// Coincident copies of a triangle (the same corners, in any rotation, in the same turn) are
// dropped and counted: 100,000 instanced copies at one spot made every ray of the sampler
// test them all, and a 4.5 MB file never finished building. The opposite turn is another
// face (a wall seen from its other side) and stays.
TEST(SceneLoader, DuplicateTrianglesAreDroppedAndCounted) {
  const TempDir dir;
  std::string obj = cubeObj();
  // The box's faces twice more: once on the same vertices, rotated, once on copies of them.
  for (const auto& f : kFaces)
    obj += "f " + std::to_string(f[1] + 1) + " " + std::to_string(f[2] + 1) + " " +
           std::to_string(f[0] + 1) + "\n";
  for (const Vec3& v : kCorners) {
    std::ostringstream line;
    line << "v " << v.x << " " << v.y << " " << v.z << "\n";
    obj += line.str();
  }
  for (const auto& f : kFaces)
    obj += "f " + std::to_string(f[0] + 9) + " " + std::to_string(f[1] + 9) + " " +
           std::to_string(f[2] + 9) + "\n";
  // One face in the opposite turn: kept.
  obj += "f " + std::to_string(kFaces[0][0] + 1) + " " + std::to_string(kFaces[0][2] + 1) + " " +
         std::to_string(kFaces[0][1] + 1) + "\n";
  LoadReport report;
  const TriangleMesh m = loadScene(dir.file("copies.obj", obj), {}, &report);
  EXPECT_EQ(report.duplicateDropped, 2 * std::size(kFaces));
  EXPECT_EQ(m.triangles.size(), std::size(kFaces) + 1);
  EXPECT_EQ(report.triangles, std::size(kFaces) + 1);
  // What is left is the box, each face once, and the one reversed face.
  std::set<std::array<double, 9>> seen;
  for (const auto& t : m.triangles) {
    std::array<Vec3, 3> v = {m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]};
    const auto least = std::min_element(v.begin(), v.end(), [](const Vec3& a, const Vec3& b) {
      return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
    });
    std::rotate(v.begin(), least, v.end());
    EXPECT_TRUE(
        seen.insert({v[0].x, v[0].y, v[0].z, v[1].x, v[1].y, v[1].z, v[2].x, v[2].y, v[2].z})
            .second)
        << "a triangle kept twice";
  }
  expectBox(m.bounds(), {0, 0, 0}, {1, 2, 3});
}

void expectSceneError(const std::string& path, const std::string& needle) {
  try {
    loadScene(path);
    ADD_FAILURE() << "no SceneError for " << path;
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
  }
}

TEST(SceneLoader, ClearErrors) {
  const TempDir dir;
  expectSceneError(dir.path("missing.obj"), "not found");
  expectSceneError(dir.file("empty.obj", ""), "empty");
  expectSceneError(dir.file("comments.obj", "# nothing here\n"), "");
  expectSceneError(dir.file("broken.dae", "<COLLADA><library_geometries><geom"), "cannot read");
  // A PLY header without end_header made assimp 5.2 loop forever.
  expectSceneError(dir.file("garbage.ply", "ply\nformat ascii 1.0\nelement vertex 3\nbogus\n"),
                   "end_header");
  expectSceneError(dir.file("truncated.ply", "ply\nformat ascii 1.0\n"), "end_header");
  expectSceneError(dir.file("short.ply",
                            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                            "property float y\nproperty float z\nelement face 1\n"
                            "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0\n"),
                   "broken PLY file: PLY vertex 1 has 2 values, fewer than its properties need");
  expectSceneError(dir.file("truncated.off", "OFF\n8 12 0\n0 0 0\n1 0"),
                   "broken OFF file: vertex 1 has fewer than 3 coordinates");
  // assimp's OFF reader clamps a face index beyond the vertices to the last one.
  expectSceneError(dir.file("index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
                   "face 0 refers to vertex 3, but the file has 3 vertices");
  expectSceneError(dir.file("count.ply",
                            "ply\nformat binary_little_endian 1.0\nelement vertex 100\n"
                            "property float x\nproperty float y\nproperty float z\nend_header\n" +
                                std::string(12, '\0')),
                   "at least 1200 bytes, but the file has 12 bytes after its header");
  // A NaN corner is a corrupt file, not a degenerate triangle.
  expectSceneError(dir.file("nan.obj", cubeObj() + "v nan 0 0\nf 1 2 9\n"),
                   "broken OBJ file: line 22, vertex 9: \"nan\" is not a finite number");
  expectSceneError(dir.file("index.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), "cannot read");
  // The seventh hostile campaign: vertex lines short of coordinates, and a byte order mark,
  // were reported as "vertex index out of range" at the faces.
  const std::string box = cubeObj();
  const std::string second = box.substr(box.find("v 1 0 0"), 8);  // "v 1 0 0\n"
  ASSERT_EQ(second, "v 1 0 0\n");
  for (const auto& [name, line, count] :
       std::vector<std::tuple<std::string, std::string, std::string>>{
           {"two.obj", "v 1 0\n", "2 numbers"},
           {"five.obj", "v 1 0 0 1 1\n", "5 numbers"},
           {"none.obj", "v\n", "0 numbers"}}) {
    std::string text = box;
    text.replace(text.find(second), second.size(), line);
    expectSceneError(dir.file(name, text), "broken OBJ file: line 3, vertex 2: " + count +
                                               "; a vertex is x y z (3 numbers)");
  }
  expectSceneError(dir.file("bom.obj", "\xEF\xBB\xBF" + box),
                   "starts with a UTF-8 byte order mark");
  expectSceneError(dir.file("segment.obj", box + "f 1 2\n"),
                   "broken OBJ file: line 22: a face of 2 vertices; a face needs at least 3");
  // Files that are something else by their first bytes (the seventh campaign: "broken
  // file: it is truncated, or its counts or indices are wrong").
  expectSceneError(dir.file("picture.obj", std::string("\x89PNG\r\n\x1a\n", 8) + "rest"),
                   "the file is a PNG image, not a mesh");
  expectSceneError(dir.file("archive.ply", std::string("PK\x03\x04", 4) + "rest"),
                   "the file is a zip archive (unpack it first), not a mesh");
  expectSceneError(dir.file("binary.gltf", "glTF" + std::string(30, '\0')),
                   "the file is a binary glTF (GLB) named .gltf; name it .glb");
  {  // A binary STL whose free header happens to begin like a zip is still an STL.
    std::string stl = "PK\x03\x04" + std::string(76, ' ') + std::string(4, '\0');
    EXPECT_THROW(
        {
          try {
            loadScene(dir.file("freetext.stl", stl));
          } catch (const SceneError& e) {
            EXPECT_EQ(std::string(e.what()).find("zip"), std::string::npos) << e.what();
            throw;
          }
        },
        SceneError);  // no triangles, but not called a zip
  }
  {  // Vertex colours (x y z r g b) and a w are vertices as well.
    std::string text = box;
    text.replace(text.find(second), second.size(), "v 1 0 0 0.5 0.5 0.5\n");
    text.replace(text.find("v 0 0 0"), 7, "v 0 0 0 1");
    EXPECT_EQ(loadScene(dir.file("colours.obj", text)).triangles.size(), 12u);
  }
  expectSceneError(dir.file("truncated.gltf", R"({"asset":{"version":"2.0"},"meshes":[)"), "");
  expectSceneError(dir.file("unknown.xyz123", "hello"), "");
  expectSceneError(dir.path(""), "");  // the folder itself
  // Only lines and points: no triangles.
  expectSceneError(dir.file("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nl 2 3\n"),
                   "no triangles");
  // The fourth hostile campaign: a binary STL whose header claims 4e9 triangles in 584 bytes
  // (assimp: "Failed to determine STL storage representation"), and a process's file.
  std::string stl(80, '\0');
  stl += std::string("\x00\x28\x6b\xee", 4);  // 4,000,000,000 little-endian
  stl += std::string(500, '\0');
  expectSceneError(dir.file("claims.stl", stl),
                   "broken binary STL file: its header declares 4000000000 triangles "
                   "(200000000084 bytes), but the file has 584 bytes");
  expectSceneError("/proc/self/maps", "is a process's or the system's file");
}

// The isolated importer runs under an address-space limit: a file whose import needs more
// is stopped with the limit named (a letter in a COLLADA <p> list grew without end).
// The cube's glTF with `from` replaced by `to` (once; the text must hold it).
std::string cubeGltfWith(const std::string& from, const std::string& to) {
  std::string s = cubeGltf();
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// The cube as a GLB: the JSON chunk (its buffer without a uri, padded with spaces), then the
// BIN chunk; `declared` replaces the header's total length when given. `pad` pads the JSON
// chunk (spaces, as the specification says; a NUL pads it by at least one byte).
std::string cubeGlb(std::optional<std::uint32_t> declared = std::nullopt, char pad = ' ') {
  std::string bin = cubeBuffer();
  std::string text = cubeGltf();
  const std::size_t uri = text.find(R"(,"uri":")");
  text.erase(uri, text.find('"', uri + 8) + 1 - uri);
  if (pad == '\0') text += pad;
  while (text.size() % 4 != 0)
    text += pad;
  while (bin.size() % 4 != 0)
    bin += '\0';
  auto u32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff),
                       static_cast<char>((v >> 16) & 0xff), static_cast<char>(v >> 24)};
  };
  const auto total = static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + bin.size());
  return "glTF" + u32(2) + u32(declared.value_or(total)) +
         u32(static_cast<std::uint32_t>(text.size())) + "JSON" + text +
         u32(static_cast<std::uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
}

// The sixth hostile campaign: assimp read float positions through a bufferView byteStride
// of 4 (overlapping 12-byte elements) and the build exited 0 on a roadmap of garbage. Each
// layout rule of the glTF specification that assimp does not check is refused by name;
// layouts the rules allow (an explicit stride of 12 or 16, a GLB) load the same box.
TEST(SceneLoader, GltfFilesTheSpecificationForbidsAreRefused) {
  const TempDir dir;
  const std::string view0 = R"({"buffer":0,"byteOffset":0,"byteLength":96})";
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"stride12.gltf",
            cubeGltfWith(view0, R"({"buffer":0,"byteOffset":0,"byteLength":96,"byteStride":12})")},
           {"box.glb", cubeGlb()},
           // Padded with NUL bytes, as some exporters do and assimp reads (the NUL check of
           // the JSON parse must not refuse it).
           {"box_nul_padded.glb", cubeGlb(std::nullopt, '\0')}}) {
    SCOPED_TRACE(name);
    LoadReport report;
    const TriangleMesh m = loadScene(dir.file(name, text), {}, &report);
    EXPECT_EQ(m.triangles.size(), 12u);
    EXPECT_EQ(report.degenerateDropped, 0u);
    expectBox(m.bounds(), {0, 0, 0}, {1, 2, 3});
  }
  {  // 16-byte stride: 8 positions, each followed by 4 spare bytes, in a 128-byte view.
    const std::string bin = cubeBuffer(true);
    std::string text = cubeGltf();
    const std::size_t b64 = text.find("base64,") + 7;
    text.replace(b64, text.find('"', b64) - b64, base64(bin));
    text.replace(text.find(R"("byteLength":168)"), 16, R"("byteLength":200)");
    text.replace(text.find(view0), view0.size(),
                 R"({"buffer":0,"byteOffset":0,"byteLength":128,"byteStride":16})");
    text.replace(text.find(R"("byteOffset":96,"byteLength":72)"), 31,
                 R"("byteOffset":128,"byteLength":72)");
    const TriangleMesh m = loadScene(dir.file("stride16.gltf", text));
    EXPECT_EQ(m.triangles.size(), 12u);
    expectBox(m.bounds(), {0, 0, 0}, {1, 2, 3});
  }
  expectSceneError(
      dir.file(
          "stride4.gltf",
          cubeGltfWith(view0, R"({"buffer":0,"byteOffset":0,"byteLength":96,"byteStride":4})")),
      "broken glTF file: accessor 0 (POSITION of mesh 0, primitive 0) reads bufferView 0 with "
      "byteStride 4, less than its 12-byte elements (VEC3 of floats)");
  expectSceneError(
      dir.file(
          "stride13.gltf",
          cubeGltfWith(view0, R"({"buffer":0,"byteOffset":0,"byteLength":96,"byteStride":13})")),
      "bufferView 0's byteStride 13 is not a multiple of 4 from 4 to 252");
  expectSceneError(dir.file("indexstride.gltf",
                            cubeGltfWith(R"("byteOffset":96,"byteLength":72})",
                                         R"("byteOffset":96,"byteLength":72,"byteStride":4})")),
                   "accessor 1 (indices of mesh 0, primitive 0) reads bufferView 1, which has a "
                   "byteStride");
  expectSceneError(dir.file("count.gltf", cubeGltfWith(R"("count":8,)", R"("count":9,)")),
                   "accessor 0 (POSITION of mesh 0, primitive 0) needs 108 bytes of bufferView "
                   "0, which has 96");
  expectSceneError(dir.file("view.gltf", cubeGltfWith(R"("byteOffset":96,"byteLength":72)",
                                                      R"("byteOffset":97,"byteLength":72)")),
                   "bufferView 1 spans bytes 97 to 169 of buffer 0, which has 168");
  expectSceneError(
      dir.file("short.gltf", cubeGltfWith(R"("byteLength":168)", R"("byteLength":171)")),
      "buffer 0 declares 171 bytes, but its data hold 168 (truncated?)");
  expectSceneError(dir.file("vec2.gltf", cubeGltfWith(R"("type":"VEC3")", R"("type":"VEC2")")),
                   "accessor 0 (POSITION of mesh 0, primitive 0) is VEC2 of floats; positions are "
                   "VEC3 of floats");
  expectSceneError(dir.file("floatindex.gltf",
                            cubeGltfWith(R"("componentType":5123)", R"("componentType":5126)")),
                   "accessor 1 (indices of mesh 0, primitive 0) is SCALAR of floats; indices are "
                   "SCALAR unsigned");
  expectSceneError(
      dir.file("type.gltf", cubeGltfWith(R"("componentType":5123)", R"("componentType":5124)")),
      "has componentType 5124, which is none of");
  expectSceneError(dir.file("missing.gltf", cubeGltfWith(R"("indices":1)", R"("indices":7)")),
                   "indices of mesh 0, primitive 0 names accessor 7, but the file has 2 accessors");
  expectSceneError(dir.file("negative.gltf", cubeGltfWith(R"("indices":1)", R"("indices":-1)")),
                   "names accessor -1, which is not an index");
  expectSceneError(
      dir.file("offset.gltf", cubeGltfWith(R"("count":36,)", R"("count":36,"byteOffset":1,)")),
      "accessor 1 (indices of mesh 0, primitive 0)'s byteOffset 1 is not a multiple "
      "of its 2-byte components");
  expectSceneError(
      dir.file(
          "sparse.gltf",
          cubeGltfWith(
              R"("count":8,)",
              R"("count":8,"sparse":{"count":4,"indices":{"bufferView":1,"byteOffset":70,"componentType":5123},"values":{"bufferView":0}},)")),
      "accessor 0 (POSITION of mesh 0, primitive 0)'s sparse indices needs 78 bytes "
      "of bufferView 1, which has 72");
  // Keys are unique in glTF JSON: this check reads the last of two, assimp the first.
  expectSceneError(
      dir.file(
          "twice.gltf",
          cubeGltfWith(
              view0,
              R"({"buffer":0,"byteOffset":0,"byteLength":96,"byteStride":12,"byteStride":4})")),
      R"(broken glTF file: its JSON has key "byteStride" twice in the same object (inside "bufferViews"))");
  // The seventh hostile campaign: what assimp read in silence (index data, transforms,
  // numbers) or built as if it were plain (required extensions, instancing).
  expectSceneError(dir.file("index.gltf", cubeGltfWith(R"("count":8,)", R"("count":7,)")),
                   "broken glTF file: index 11 of accessor 1 (indices of mesh 0, primitive 0) is "
                   "7, but POSITION (accessor 0) has 7 vertices");
  expectSceneError(dir.file("thirds.gltf", cubeGltfWith(R"("count":36,)", R"("count":35,)")),
                   "accessor 1 (indices of mesh 0, primitive 0) has 35 indices: not a whole "
                   "number of triangles");
  const std::string node = R"("nodes":[{"mesh":0}])";
  expectSceneError(
      dir.file(
          "matrix15.gltf",
          cubeGltfWith(node, R"("nodes":[{"mesh":0,"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0]}])")),
      "node 0's matrix is not 16 finite numbers");
  expectSceneError(
      dir.file("projective.gltf",
               cubeGltfWith(
                   node, R"("nodes":[{"mesh":0,"matrix":[1,0,0,0.5,0,1,0,0,0,0,1,0,0,0,0,1]}])")),
      "node 0's matrix has the last row (0.5, 0.0, 0.0, 1.0), not (0, 0, 0, 1)");
  expectSceneError(dir.file("quaternion.gltf",
                            cubeGltfWith(node, R"("nodes":[{"mesh":0,"rotation":[0,0,0,0]}])")),
                   "node 0's rotation quaternion has length 0.0; a rotation is a unit quaternion");
  expectSceneError(
      dir.file("underflow.gltf",
               cubeGltfWith(node, R"("nodes":[{"mesh":0,"translation":[1e-400,0,0]}])")),
      "the number 1e-400 at line 1, column");
  expectSceneError(
      dir.file("required.gltf",
               cubeGltfWith(R"({"asset":{"version":"2.0"},)",
                            R"({"asset":{"version":"2.0"},"extensionsRequired":["EXT_bogus"],)")),
      "a glTF file vtp cannot read as written: it requires extension \"EXT_bogus\"");
  expectSceneError(
      dir.file(
          "instances.gltf",
          cubeGltfWith(
              node,
              R"("nodes":[{"mesh":0,"extensions":{"EXT_mesh_gpu_instancing":{"attributes":{}}}}])")),
      "node 0 uses EXT_mesh_gpu_instancing, whose instances vtp's glTF reader would drop");
  expectSceneError(
      dir.file("version3.gltf", cubeGltfWith(R"("version":"2.0")", R"("version":"3.0")")),
      "its asset.version is \"3.0\"; vtp reads glTF 2.0 and 1.0");
  // glTF 1.0 goes to assimp's own 1.0 reader unchecked (the regression hunt: 17 valid 1.0
  // files from collada2gltf and gltf-pipeline were refused); this 2.0 layout under a 1.0
  // version is that reader's to refuse, in its words.
  {
    const std::string v1 =
        dir.file("version1.gltf", cubeGltfWith(R"("version":"2.0")", R"("version":"1.0")"));
    try {
      loadScene(v1);
      ADD_FAILURE() << "a 2.0 layout read as 1.0";
    } catch (const SceneError& e) {
      EXPECT_EQ(std::string(e.what()).find("vtp reads glTF"), std::string::npos) << e.what();
    }
  }
  // Whole numbers written as floats are whole numbers to this check (JSON Schema's
  // "integer"); assimp's reader still refuses them, in its words, not as a broken file.
  expectSceneError(dir.file("floats.gltf", cubeGltfWith(R"("indices":1)", R"("indices":1.0)")),
                   "cannot read: Member \"indices\" was not of type \"uint\"");
  // A GLB longer than its header says is told so, not "truncated".
  {
    const std::string glb = cubeGlb();
    expectSceneError(dir.file("longer.glb", glb + std::string(4, '\0')),
                     "its header says " + std::to_string(glb.size()) + " bytes, but the file has " +
                         std::to_string(glb.size() + 4) +
                         " (4 bytes after what its header declares)");
  }
  {  // A unit quaternion (90 degrees about z) is read and applied.
    const TriangleMesh m = loadScene(dir.file(
        "rotated.gltf",
        cubeGltfWith(node, R"("nodes":[{"mesh":0,"rotation":[0,0,0.70710678,0.70710678]}])")));
    EXPECT_EQ(m.triangles.size(), 12u);
    expectBox(m.bounds(), {-2, 0, 0}, {0, 1, 3}, 1e-6);
  }
  const std::string glb = cubeGlb();
  expectSceneError(dir.file("length.glb", cubeGlb(static_cast<std::uint32_t>(glb.size() + 4))),
                   "broken GLB file: its header says " + std::to_string(glb.size() + 4) +
                       " bytes, but the file has " + std::to_string(glb.size()));
  expectSceneError(
      dir.file("truncated.glb",
               cubeGlb(static_cast<std::uint32_t>(glb.size() - 8)).substr(0, glb.size() - 8)),
      "broken GLB file: its BIN chunk of");
}

// The box as a binary STL: an 80-byte header (`header`, padded with NULs), the count
// `declared`, the 12 triangles and `extra` bytes after them.
std::string cubeBinaryStl(const std::string& header, std::uint32_t declared,
                          std::size_t extra = 0) {
  std::string out =
      header.substr(0, 80) + std::string(80 - std::min<std::size_t>(80, header.size()), '\0');
  for (int k = 0; k < 4; ++k)
    out += static_cast<char>((declared >> (8 * k)) & 0xff);
  for (const auto& f : kFaces) {
    float v[12] = {};
    for (int c = 0; c < 3; ++c) {
      v[3 + 3 * c] = static_cast<float>(kCorners[f[c]].x);
      v[4 + 3 * c] = static_cast<float>(kCorners[f[c]].y);
      v[5 + 3 * c] = static_cast<float>(kCorners[f[c]].z);
    }
    out.append(reinterpret_cast<const char*>(v), sizeof v);
    out += std::string(2, '\0');
  }
  return out + std::string(extra, '\0');
}

// The seventh hostile campaign: a binary STL whose count and size disagree was "Failed to
// determine STL storage representation", and one whose header begins "solid" (as some
// exporters write) was blamed for a missing "endsolid".
TEST(SceneLoader, BinaryStlCountsAndSizesMustAgree) {
  const TempDir dir;
  for (const std::string& header : {std::string("binary box"), std::string("solid box, binary")}) {
    SCOPED_TRACE(header);
    EXPECT_EQ(loadScene(dir.file("ok.stl", cubeBinaryStl(header, 12))).triangles.size(), 12u);
    expectSceneError(dir.file("more.stl", cubeBinaryStl(header, 11)),
                     "broken binary STL file: its header declares 11 triangles (634 bytes), but "
                     "the file has 684 bytes: 50 bytes more than its triangles (the data hold 12 "
                     "triangles)");
    expectSceneError(dir.file("half.stl", cubeBinaryStl(header, 12, 25)),
                     "25 bytes more than its triangles (not a whole number of 50-byte triangles)");
    expectSceneError(dir.file("fewer.stl", cubeBinaryStl(header, 13)),
                     "its header declares 13 triangles (734 bytes), but the file has 684 bytes "
                     "(truncated?)");
  }
  expectSceneError(dir.file("short.stl", std::string(83, '\0')),
                   "broken binary STL file: 83 bytes, shorter than its 84-byte header");
}

// The box as a binary little-endian PLY (float x y z, uchar-counted int indices); `face`
// replaces the last face's list (count and indices), `faces` the declared face count,
// `extra` bytes follow the data.
std::string cubeBinaryPly(const std::vector<int>& face = {}, int faces = 12,
                          std::size_t extra = 0) {
  std::string out =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
      "property float y\nproperty float z\nelement face " +
      std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : kCorners) {
    const float f[3] = {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
    out.append(reinterpret_cast<const char*>(f), sizeof f);
  }
  for (int k = 0; k < 12; ++k) {
    std::vector<int> list(kFaces[k], kFaces[k] + 3);
    if (k == 11 && !face.empty()) list = face;
    out += static_cast<char>(list.size());
    for (const int i : list)
      out.append(reinterpret_cast<const char*>(&i), 4);
  }
  return out + std::string(extra, '\0');
}

// The seventh hostile campaign: assimp dropped a 2-vertex face of a binary PLY and ignored
// a face behind a header declaring one fewer (exit 0); now its data are read element by
// element.
TEST(SceneLoader, BinaryPlyDataAreReadAsTheHeaderDeclares) {
  const TempDir dir;
  EXPECT_EQ(loadScene(dir.file("ok.ply", cubeBinaryPly())).triangles.size(), 12u);
  expectSceneError(dir.file("two.ply", cubeBinaryPly({1, 6})),
                   "broken PLY file: face 11 has 2 vertices; a face needs at least 3");
  expectSceneError(dir.file("index.ply", cubeBinaryPly({1, 6, 8})),
                   "face 11 refers to vertex 8, but the file has 8 vertices");
  expectSceneError(dir.file("negative.ply", cubeBinaryPly({1, 6, -1})),
                   "face 11 refers to vertex below 0");
  expectSceneError(dir.file("fewer.ply", cubeBinaryPly({}, 11)),
                   "13 bytes after the elements its header declares (8 vertex, 11 face)");
  expectSceneError(dir.file("trailing.ply", cubeBinaryPly({}, 12, 5)),
                   "5 bytes after the elements its header declares");
  expectSceneError(dir.file("more.ply", cubeBinaryPly({}, 13)), "the data end inside PLY face 12");
}

// Valid files the first version of the seventh campaign's checks refused (a hunt over
// 1,007 real files from exporters): each must build, or fail for its own reasons.
TEST(SceneLoader, ValidFilesTheChecksOnceRefusedStillLoad) {
  const TempDir dir;
  // An ASCII STL indented (assimp skips spaces before "solid"), a binary PLY ending in a
  // line end, an ASCII PLY with nan normals.
  EXPECT_EQ(loadScene(dir.file("indented.stl", "  " + cubeStl())).triangles.size(), 12u);
  EXPECT_EQ(loadScene(dir.file("newline.ply", cubeBinaryPly() + "\n")).triangles.size(), 12u);
  std::string normals = cubePly();
  normals.replace(normals.find("property float z\n"), 17, "property float z\nproperty float nx\n");
  for (std::size_t at = normals.find("end_header\n") + 11, k = 0; k < 8; ++k) {
    at = normals.find('\n', at);
    normals.insert(at, " nan");
    at = normals.find('\n', at) + 1;
  }
  EXPECT_EQ(loadScene(dir.file("normals.ply", normals)).triangles.size(), 12u);
  // Required extensions of materials and textures only.
  for (const char* extension : {"KHR_techniques_webgl", "EXT_texture_webp", "KHR_materials_unlit"})
    EXPECT_EQ(
        loadScene(
            dir.file(
                std::string(extension) + ".gltf",
                cubeGltfWith(R"({"asset":{"version":"2.0"},)",
                             std::string(R"({"asset":{"version":"2.0"},"extensionsRequired":[")") +
                                 extension + R"("],)")))
            .triangles.size(),
        12u)
        << extension;
  // Zip containers by definition (.3mf, .zae) are not "a zip archive" to unpack.
  try {
    loadScene(dir.file("printer.3mf", std::string("PK\x03\x04", 4) + std::string(40, '\0')));
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()).find("unpack it first"), std::string::npos) << e.what();
  }
  // What stays refused, named truly: a blank line before "solid", old Mac line ends.
  expectSceneError(dir.file("blank.stl", "\n" + cubeStl()),
                   "broken ASCII STL file: a line end before its first word \"solid\"");
  std::string mac = cubePly();
  for (char& ch : mac)
    if (ch == '\n') ch = '\r';
  expectSceneError(dir.file("mac.ply", mac),
                   "the PLY header's lines end in a carriage return alone");
}

TEST(SceneLoader, AnImportBeyondItsMemoryLimitIsStopped) {
  if (kSanitizedBuild) GTEST_SKIP() << "no address-space limit under a sanitizer";
  const TempDir dir;
  const std::string obj = dir.file("box.obj", cubeObj());
  LoadOptions o;
  o.memoryLimitBytes = std::uint64_t{1} << 20;  // 1 MiB beyond the caller's mappings
  try {
    loadScene(obj, o);
    ADD_FAILURE() << "imported within 1 MiB";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("memory limit of 0.000977 GiB"), std::string::npos)
        << e.what();
  }
  o.memoryLimitBytes = 0;  // the default budget imports it
  EXPECT_EQ(loadScene(obj, o).triangles.size(), 12u);
}

// The importer runs in a child process; the child dies with its parent. Before, a `vtp
// build` killed by its pid left the importer running on its own, without the parent's
// time limit (the fourth hostile campaign). Here a process imports a mesh that takes
// assimp seconds, is killed with SIGKILL as soon as its importer child exists, and the
// child must be gone (or a zombie) within 1 s.
bool alive(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  if (!std::getline(stat, text)) return false;
  const std::size_t close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z' &&
         text[close + 2] != 'X';
}

TEST(SceneLoader, TheImporterDiesWithItsParent) {
  const TempDir dir;
  // A 1000 x 1000 grid of quads: 1M vertices, 2M triangles, about 60 MB of OBJ (assimp
  // takes seconds).
  std::ostringstream obj;
  constexpr int kN = 1000;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j)
      obj << "v " << i << " " << ((i * 7 + j * 3) % 5) * 0.1 << " " << j << "\n";
  for (int i = 0; i + 1 < kN; ++i)
    for (int j = 0; j + 1 < kN; ++j) {
      const int a = i * kN + j + 1, b = a + 1, c = a + kN, d = c + 1;
      obj << "f " << a << " " << b << " " << d << "\nf " << a << " " << d << " " << c << "\n";
    }
  const std::string path = dir.file("grid.obj", obj.str());
  const pid_t parent = ::fork();
  ASSERT_GE(parent, 0);
  if (parent == 0) {
    try {
      loadScene(path);
    } catch (...) {
    }
    ::_exit(0);
  }
  // Its importer child, from /proc (the parent's only child).
  pid_t child = 0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (child == 0 && std::chrono::steady_clock::now() < until) {
    std::ifstream children("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) +
                           "/children");
    if (!(children >> child)) child = 0;
    if (child == 0) ::usleep(2000);
  }
  // Into its import (past the child's check that its parent still lives), then killed.
  ::usleep(300000);
  ::kill(parent, SIGKILL);
  int status = 0;
  ::waitpid(parent, &status, 0);
  ASSERT_NE(child, 0) << "no importer child appeared";
  const auto killed = std::chrono::steady_clock::now();
  while (alive(child) && std::chrono::steady_clock::now() - killed < std::chrono::seconds(1))
    ::usleep(5000);
  const bool survived = alive(child);
  if (survived) ::kill(child, SIGKILL);
  EXPECT_FALSE(survived) << "the importer " << child << " outlived its parent by 1 s";
}

// --- the shared real scenes (../shared/datasets/scenes, datasets/README.md there) ---------
struct RealScene {
  const char* file;
  std::size_t triangles;  // triangle faces in the file, after instancing
  Vec3 extent;            // after assimp's unit and up axis (and `up`)
  std::optional<UpAxis> up;
};

// The README counts faces: willowgarage_office's 13,861 include 22 line segments, so
// 13,839 triangles. cafe: 12,308 faces in 77 meshes become 23,834 after instancing.
// hospital_floor1_walls declares Y_UP but its height is along Z: it needs "up": "z".
const RealScene kRealScenes[] = {
    {"willowgarage_office.dae", 13839, {58.6, 2.84, 48.6}, {}},
    {"cafe.dae", 23834, {10.2, 2.9, 24.4}, {}},
    {"parking_garage.dae", 6413, {60.5, 45.9, 41.5}, {}},
    {"truss_bridge.dae", 3404, {8.5, 4.9, 15.6}, {}},
    {"hospital_floor1_walls.dae", 5081, {25.1, 6.0, 56.1}, UpAxis::Z},
    {"small_house_walls.dae", 241, {19, 3, 11.4}, {}},
};

TEST(SceneLoader, SharedRealScenes) {
  const fs::path root = VTP_SHARED_SCENES_DIR;
  if (!fs::exists(root)) GTEST_SKIP() << root << " is absent";
  for (const RealScene& s : kRealScenes) {
    SCOPED_TRACE(s.file);
    const fs::path p = root / s.file;
    if (!fs::exists(p)) {
      ADD_FAILURE() << p << " missing";
      continue;
    }
    LoadReport report;
    const auto t0 = std::chrono::steady_clock::now();
    LoadOptions options;
    options.up = s.up;
    const TriangleMesh m = loadScene(p.string(), options, &report);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const Vec3 e = report.bounds.size();
    std::printf(
        "[ scene    ] %-26s %6zu triangles (%zu degenerate, %zu duplicate dropped) in %3zu "
        "meshes, extent %.2f x %.2f x %.2f, y %.2f..%.2f, %.0f ms\n",
        s.file, report.triangles, report.degenerateDropped, report.duplicateDropped, report.meshes,
        e.x, e.y, e.z, report.bounds.lo.y, report.bounds.hi.y, ms);
    EXPECT_EQ(report.triangles + report.degenerateDropped + report.duplicateDropped, s.triangles);
    EXPECT_EQ(m.triangles.size(), report.triangles);
    EXPECT_NEAR(e.x, s.extent.x, 0.1);
    EXPECT_NEAR(e.y, s.extent.y, 0.1);
    EXPECT_NEAR(e.z, s.extent.z, 0.1);
  }
  // The README's orientation fact: the office's height is Y, from 0 to 2.84.
  const TriangleMesh office = loadScene((root / "willowgarage_office.dae").string());
  EXPECT_NEAR(office.bounds().lo.y, 0.0, 0.01);
  EXPECT_NEAR(office.bounds().hi.y, 2.84, 0.01);
}

}  // namespace
}  // namespace vtp
