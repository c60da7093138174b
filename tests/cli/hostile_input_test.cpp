// Hostile input through the whole `vtp` command (issue 12): every reproducer of the
// mutation campaign ends with exit code 2 and a message naming the file or the field,
// never a crash (exit 128 + signal through the shell), a hang (124 from `timeout`) or a
// changed input file. Reproducers live in tests/cli/fixtures/hostile (README there);
// the large ones are generated here.

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "run_vtp.h"
#include "vtp/io/roadmap_file.h"

namespace vtp::test {
namespace {

std::string hostile(const std::string& name) {
  return fixture("hostile/" + name);
}

std::string scenarioFile(const std::string& name) {
  return std::string(VTP_SCENARIOS_DIR) + "/" + name;
}

std::string baseline(const std::string& name) {
  return std::string(VTP_BASELINES_DIR) + "/" + name;
}

// assimp crashes inside the importer: the import runs in a child process, whose death is
// exit 2 naming the file.
TEST(HostileInput, MeshImporterCrashesEndInAMessage) {
  const std::string dir = freshTempDir("hostile_mesh");
  // 100,000 nested <node>s: assimp's recursive parser overflows its stack.
  std::string deep = readText(hostile("collada_stride_4294967295.dae"));
  deep.replace(deep.find("stride=\"4294967295\""), 19, "stride=\"3\"");
  const std::size_t at = deep.find("<node id=\"n\"");
  std::string nested;
  for (int i = 0; i < 100000; ++i)
    nested += "<node>";
  deep.insert(at, nested);
  const std::size_t close = deep.find("</visual_scene>");
  std::string closing;
  for (int i = 0; i < 100000; ++i)
    closing += "</node>";
  deep.insert(close, closing);
  writeText(dir + "/deep.dae", deep);

  for (const std::string& mesh : {hostile("collada_stride_4294967295.dae"), dir + "/deep.dae"}) {
    const ProcessResult r =
        runVtp({"build", mesh, "--out", dir + "/m.vtpmap", "--visibility-rays", "0"});
    expectRefused(r, {mesh, "crashed"}, mesh);
    EXPECT_FALSE(std::filesystem::exists(dir + "/m.vtpmap"));
  }
  const ProcessResult zero = runVtp({"build", hostile("collada_accessor_count_0.dae"), "--out",
                                     dir + "/m.vtpmap", "--visibility-rays", "0"});
  expectRefused(zero, {"collada_accessor_count_0.dae"}, "count 0");
}

// Corrupt meshes that assimp imported without a word (campaign B1, B2, H5, H6, U4): a NaN or
// 1e300 vertex (its triangles were dropped in silence), a face index beyond the vertices
// (assimp's OFF reader clamps it), element counts the data cannot hold (assimp reserves
// memory for them: 1.2e9 OFF faces grew to gigabytes, 4294967295 PLY vertices was
// "std::bad_alloc"), and a letter inside a COLLADA <p> list (memory without end, now
// stopped by the importer's address-space limit). Each is exit 2 naming the file and what
// is wrong, and no roadmap is written.
TEST(HostileInput, CorruptMeshesAreRefusedNotRepaired) {
  const std::string dir = freshTempDir("hostile_corrupt_mesh");
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"obj_vertex_nan.obj", {"line 2, vertex 2: \"nan\" is not a finite number"}},
      {"obj_vertex_1e300.obj", {"vertex 2: \"1e300\" is not a finite number within float range"}},
      // The third campaign: "end_headerX" and "comment end_header" hung assimp; a NaN in
      // an ASCII PLY, a word for a face index, a list count beyond its line, two format
      // lines, a truncated ASCII STL and a 300-digit OBJ coordinate were accepted.
      {"ply_end_headerX.ply", {"no \"end_header\" line"}},
      {"ply_comment_end_header.ply", {"no \"end_header\" line"}},
      {"ply_vertex_nan.ply", {"PLY vertex 6: x \"nan\" is not a finite number"}},
      {"off_face_index_word.off", {"face 0: \"two\" is not a vertex index"}},
      {"ply_face_count_255.ply", {"the list count \"255\" does not match the 3 values after it"}},
      {"ply_two_formats.ply", {"a second format line"}},
      {"stl_ascii_truncated.stl", {"no \"endsolid\""}},
      {"obj_vertex_300_digits.obj", {"is not a finite number within float range"}},
      {"ply_vertex_without_xyz.ply", {"the vertex element has no property \"x\""}},
      {"collada_float_nan.dae", {"aws_HouseWallB_01_visual-lib", "not a finite point"}},
      {"off_face_index_8_of_8.off", {"face 0 refers to vertex 8, but the file has 8 vertices"}},
      {"off_face_count_1.2e9.off", {"1200000000 faces", "the data has 20 lines"}},
      {"ply_vertex_count_9_of_8.ply", {"declares 9 vertex, 12 face (21 lines)", "20 lines"}},
      {"ply_vertex_count_4294967295.ply", {"4294967295 vertex", "broken PLY file"}},
      // A letter in a face list: assimp grew by 1 GB in 6 s (then its memory limit stopped
      // it); now the face list check names the token.
      {"collada_letter_in_p.dae", {"face list 1 (<p>) holds \"1M3\", which is not a vertex index"}},
      // The sixth campaign: numbers assimp reads as 0 (a 20-digit whole part, hexadecimal),
      // an ASCII STL's numbers unchecked, a <vcount> of 2^32 + 3 read as 3, a second
      // <unit meter="-1"/> (assimp keeps the last) that mirrored the scene.
      {"obj_vertex_20_digits.obj", {"\"99999999999999999999\" is not a finite number"}},
      {"obj_vertex_hex.obj", {"\"0x10\" is not a finite number", "decimal"}},
      {"stl_vertex_20_digits.stl", {"broken ASCII STL file", "\"99999999999999999999\""}},
      {"collada_vcount_4294967299.dae",
       {"(<vcount>) holds \"4294967299\", which is not a polygon's corner count"}},
      {"collada_second_unit_negative.dae", {"<unit meter=\"-1\">"}},
      // The seventh campaign, each built from garbage or with triangles dropped, exit 0:
      // an accessor's offset or a sparse range past its view (assimp read past its buffer,
      // valgrind), a stride under the element, an index beyond the vertices, a GLB one byte
      // longer than its header says, a required extension or instancing it ignored, a
      // 15-number matrix; and messages that blamed the wrong thing (OBJ, binary STL).
      {"gltf_accessor_offset_past_view.gltf", {"needs 296 bytes of bufferView 0, which has 288"}},
      {"gltf_sparse_values_past_view.gltf", {"sparse values needs 36 bytes of bufferView 3"}},
      {"gltf_stride_4.gltf", {"byteStride 4, less than its 12-byte elements"}},
      {"gltf_index_24_of_24.gltf", {"is 24, but POSITION (accessor 0) has 24 vertices"}},
      {"glb_one_byte_inserted.glb", {"its header says 1272 bytes, but the file has 1273"}},
      {"gltf_required_extension.gltf", {"it requires extension \"EXT_bogus\""}},
      {"gltf_gpu_instancing.gltf", {"\"EXT_mesh_gpu_instancing\""}},
      {"gltf_matrix_15_numbers.gltf", {"node 0's matrix is not 16 finite numbers"}},
      {"obj_vertex_2_numbers.obj", {"line 1, vertex 1: 2 numbers; a vertex is x y z"}},
      {"stl_binary_35_of_36.stl", {"declares 35 triangles", "(the data hold 36 triangles)"}},
      {"stl_binary_solid_header_1000.stl", {"broken binary STL file", "1000 triangles"}},
      // Found by the fuzzing of the in-process checks (tests/fuzz/fuzz_mesh_checks.cpp):
      // an OFF file of vertical tabs, "data" of no word to the OFF check, crashed vtp
      // itself (segmentation fault, exit 139), before the isolated import.
      {"off_vertical_tabs.off", {"cannot read"}},
      // The twelfth campaign: a glTF 2.0 file that says asset.version "1.0" got assimp's "No
      // suitable reader found" alone.
      {"gltf_2_layout_says_1.gltf", {"a glTF 2.0 file must say \"2.0\""}},
  };
  for (const auto& [name, parts] : cases) {
    const std::string mesh = hostile(name);
    const ProcessResult r =
        runVtp({"build", mesh, "--out", dir + "/m.vtpmap", "--visibility-rays", "0"});
    std::vector<std::string> all = parts;
    all.push_back(mesh);
    for (const std::string& p : all)
      EXPECT_NE(r.err.find(p), std::string::npos) << name << ": no \"" << p << "\" in: " << r.err;
    EXPECT_EQ(r.exitCode, 2) << name << ": " << r.err;
    EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir + "/m.vtpmap")) << name;
  }
}

// A COLLADA unit or up axis assimp cannot use is refused by name (the fifth campaign:
// "abc", "-1" and "W_UP" were ignored in silence, meter="0" and "1e-300" collapsed the scene
// to "no triangles (all 36 were degenerate)"); the valid file builds.
TEST(HostileInput, AColladaUnitOrUpAxisThatIsNoneIsRefusedByName) {
  const std::string dir = freshTempDir("hostile_collada_asset");
  std::string valid = readText(hostile("collada_stride_4294967295.dae"));
  valid.replace(valid.find("stride=\"4294967295\""), 19, "stride=\"3\"");
  writeText(dir + "/valid.dae", valid);
  ASSERT_EQ(
      runVtp({"build", dir + "/valid.dae", "--out", dir + "/v.vtpmap", "--visibility-rays", "0"})
          .exitCode,
      0);
  const auto mutated = [&](const std::string& from, const std::string& to) {
    std::string text = valid;
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    const std::string path = dir + "/m.dae";
    writeText(path, text);
    return runVtp({"build", path, "--out", dir + "/m.vtpmap", "--visibility-rays", "0"});
  };
  for (const char* meter : {"0", "1e-300", "abc", "-1", "1e300"})
    expectRefused(mutated("meter=\"1\"", std::string("meter=\"") + meter + "\""),
                  {"COLLADA <unit meter=\"" + std::string(meter) + "\">", "fix the unit"}, meter);
  // Face indices that are no vertex index: 4294967300 was read as 4 (a triangle the file
  // does not have), -1 and 2147483648 dropped faces in silence.
  for (const char* index : {"4294967300", "-1", "2147483648", "1e23"}) {
    const std::size_t p = valid.find("<p>");
    ASSERT_NE(p, std::string::npos);
    std::string text = valid;
    const std::size_t first = text.find_first_of("0123456789", p + 3);
    const std::size_t firstEnd = text.find_first_not_of("0123456789", first);
    text.replace(first, firstEnd - first, index);
    writeText(dir + "/i.dae", text);
    expectRefused(
        runVtp({"build", dir + "/i.dae", "--out", dir + "/m.vtpmap", "--visibility-rays", "0"}),
        {"face list 1 (<p>) holds \"" + std::string(index) + "\""}, index);
  }
  expectRefused(mutated("<up_axis>Y_UP", "<up_axis>W_UP"),
                {"COLLADA <up_axis>: \"W_UP\" is not X_UP, Y_UP or Z_UP"}, "W_UP");
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.vtpmap"));
}

// Unusual but valid files the checks must not refuse (the third campaign's false
// refusals): an OFF with two counts (no edge count), an nOFF with its dimension, an OFF
// with a 70 KB comment.
TEST(HostileInput, UnusualValidMeshesStillBuild) {
  const std::string dir = freshTempDir("hostile_valid_mesh");
  for (const std::string name :
       {"valid_off_two_counts.off", "valid_noff_dimension_3.off", "valid_off_70k_comment.off"}) {
    const ProcessResult r =
        runVtp({"build", hostile(name), "--out", dir + "/m.vtpmap", "--visibility-rays", "0",
                "--r-min", "0.2", "--coverage", "0.5"});
    EXPECT_EQ(r.exitCode, 0) << name << ": " << r.err;
  }
}

// A needle 65,536 long and 1 wide: no coverage within the sphere limit, refused quickly
// with the parameter to change.
TEST(HostileInput, ANeedleSceneIsRefusedWithTheParameterToChange) {
  const std::string dir = freshTempDir("hostile_needle");
  const ProcessResult r = runVtp({"build", hostile("obj_needle_65536.obj"), "--out",
                                  dir + "/n.vtpmap", "--visibility-rays", "0"});
  expectRefused(r,
                {"below the target", "--r-min", "--max-spheres (now 100000)",
                 "its limit of 100000 usable balls"},
                "needle");
}

// PNG files that libpng rejects, that declare more pixels than they hold, or that are
// 16-bit: exit 2 naming the image (VTK's reader segfaulted, allocated 2.6 GB, or said
// DIFFERENT). Plus 120 seeded mutations of a real baseline (truncations, byte flips).
TEST(HostileInput, BrokenPngFilesAreRefusedByName) {
  const std::string dir = freshTempDir("hostile_png");
  const std::string good = baseline("ball_in_region_1.png");
  for (const std::string& png : {hostile("bad_filter_byte.png"),
                                 hostile("declares_30000x30000.png"), hostile("rgb16_4x4.png")}) {
    const ProcessResult r = runVtp({"compare", png, good});
    expectRefused(r, {png}, png);
  }
  EXPECT_NE(runVtp({"compare", hostile("rgb16_4x4.png"), good}).err.find("16-bit"),
            std::string::npos);
  EXPECT_NE(runVtp({"compare", hostile("declares_30000x30000.png"), good}).err.find("limit"),
            std::string::npos);

  const std::string bytes = readText(good);
  std::mt19937_64 rng(20261218);
  int refused = 0, compared = 0;
  for (int k = 0; k < 120; ++k) {
    std::string m = bytes;
    if (k % 4 == 0) {
      m.resize(rng() % bytes.size());
    } else {
      for (int flips = 1 + static_cast<int>(rng() % 4); flips > 0; --flips)
        m[rng() % m.size()] ^= static_cast<char>(1 + rng() % 255);
    }
    writeText(dir + "/m.png", m);
    const ProcessResult r = runVtp({"compare", dir + "/m.png", good});
    ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1 || r.exitCode == 2)
        << "mutation " << k << " (seed 20261218): exit " << r.exitCode << ": " << r.err;
    if (r.exitCode == 2) {
      ++refused;
      EXPECT_NE(r.err.find(dir + "/m.png"), std::string::npos) << "mutation " << k << r.err;
    } else {
      ++compared;  // a flip in an ancillary chunk or in the image data that still decodes
    }
  }
  EXPECT_GT(refused, 60) << compared << " mutations compared";
}

// Coordinates beyond the documented limit, numbers beyond double range, alpha and --time
// beyond theirs: exit 2 naming the field, before any work (Embree asserted at 9e18).
TEST(HostileInput, NumbersBeyondTheLimitsAreRefusedByField) {
  const std::string dir = freshTempDir("hostile_numbers");
  const nlohmann::json base = nlohmann::json::parse(readText(scenarioFile("maze-plan.json")));
  struct Case {
    std::string field, text, expect;
  };
  const std::vector<Case> cases = {{"focus", "[9e18, 1.2, 3]", "focus[0]"},
                                   {"start", "[9e18, 1, 1]", "start[0]"},
                                   // Located, not only "number overflow".
                                   {"goal", "[1, 1, 1e309]", "the number 1e309 at line 1"},
                                   {"alpha", "1e307", "alpha"},
                                   {"camera_radius", "4.9e-324", "subnormal"},
                                   // Read as 0 by the JSON parser without a word.
                                   {"alpha", "1e-400", "the number 1e-400 at line 1"}};
  for (const Case& c : cases) {
    nlohmann::json j = base;
    j[c.field] = "@@";
    std::string text = j.dump();
    text.replace(text.find("\"@@\""), 4, c.text);
    const std::string file = dir + "/" + c.field + ".json";
    writeText(file, text);
    const ProcessResult r = runVtp({"plan", file});
    expectRefused(r, {file, c.expect}, c.field);
  }
  const std::string plan = scenarioFile("maze-plan.json");
  expectRefused(runVtp({"plan", plan, "--time", "100000"}), {"--time"}, "--time");
  expectRefused(runVtp({"plan", plan, "--duration", "1e300"}), {"--duration"}, "--duration");
  expectRefused(runVtp({"plan", plan, "--alpha", "1e307"}), {"--alpha"}, "--alpha");
  const std::string out = dir + "/o.vtpmap";
  expectRefused(runVtp({"build", "gen:rooms:1", "--out", out, "--scale", "1e300"}),
                {"--scale 1e+300", "limit of 1e9"}, "--scale");
  // And below the smallest scene (a scenario's "scale" was refused, --scale built balls of
  // 1e-13: the twelfth hostile campaign).
  expectRefused(runVtp({"build", "gen:rooms:1", "--out", out, "--scale", "1e-12"}),
                {"--scale 1e-12", "below the smallest of 1e-06"}, "--scale 1e-12");
  expectRefused(runVtp({"build", "maze", "--out", out, "--scale", "1e-8"}),
                {"--scale 1e-08", "below the smallest"}, "--scale 1e-8");
  expectRefused(runVtp({"build", "gen:rooms:1", "--out", out, "--camera-radius", "1e300"}),
                {"--camera-radius"}, "--camera-radius");
  EXPECT_FALSE(std::filesystem::exists(out));
}

// Messages a user can read (campaign U2, U3 and the seeds): a 401-digit number is not
// quoted whole, a range does not print 1.8e308 in full, a negative or 21-digit seed is
// refused instead of wrapping to 2^64 - 5 or clamping, K rays at most 65536, subnormal
// lengths and times refused as the scenario reader refuses them (r_min 1e-320 built).
TEST(HostileInput, MessagesAreShortAndSeedsAreNotWrapped) {
  const std::string dir = freshTempDir("hostile_messages");
  const ProcessResult digits = runVtp({"predicate", hostile("case_401_digit_number.json")});
  expectRefused(digits, {"case_401_digit_number.json", "number overflow", "(401 characters)"},
                "401 digits");
  EXPECT_LT(digits.err.size(), 300u) << digits.err;
  const std::string out = dir + "/m.vtpmap";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"predicate", "--random", "-1"}, "not in range 0 to 100000"},
      {{"predicate", "--random", "1e3"}, "expected a whole number (digits, no leading zeros)"},
      {{"predicate", "--random", "1", "--seed", "010"}, "without leading zeros, not \"010\""},
      {{"build", "gen:rooms", "--out", out, "--r-min", ""}, "--r-min: needs a number"},
      {{"compare-dir", dir, dir + "/x", "--report", ""}, "--report: needs a file name"},
      {{"build", "gen:rooms", "--out", out, "--rejection-budget", "0"}, "not in range 1 to"},
      {{"build", "gen:rooms", "--out", out, "--seed", "-5"}, "a seed is a whole number"},
      {{"build", "gen:rooms", "--out", out, "--seed", "99999999999999999999"}, "not \"9999"},
      {{"predicate", "--random", "2", "--seed", "-1"}, "a seed is a whole number"},
      {{"export", out, "--json", dir + "/e.json", "--seed", "1e3"}, "a seed is a whole number"},
      {{"build", "gen:maze:-1", "--out", out}, "must be a whole number from 0 to"},
      {{"build", "gen:maze:18446744073709551616", "--out", out}, "must be a whole number"},
      // As --seed 010 (campaign 8: gen:maze:010 was read as 10).
      {{"build", "gen:maze:010", "--out", out}, "written without a leading zero"},
      {{"build", "gen:rooms", "--out", out, "--visibility-rays", "65537"},
       "not in range 0 to 65536"},
      // Underflow to 0 (campaign 6: a camera radius of 1e-400 built with radius 0).
      {{"build", "gen:rooms", "--out", out, "--camera-radius", "1e-400"},
       "below the smallest number (2.2e-308) and would be read as 0"},
      {{"compare", dir + "/a.png", dir + "/b.png", "--bound", "1e-400"}, "read as 0"},
      // A sampler that can never stop (coverage 1 ran 359 s, then failed).
      {{"build", "gen:rooms", "--out", out, "--coverage", "1"}, "--coverage"},
      // std::filesystem's text printed a 256-byte name whole after "filesystem error: status:".
      {{"compare", dir + "/" + std::string(256, 'b') + ".png", dir + "/b.png"},
       "(" + std::to_string(dir.size() + 261) + " bytes): File name too long"},
      {{"compare-dir", dir + "/" + std::string(256, 'b'), dir}, "File name too long"},
  };
  for (const auto& [args, part] : cases) {
    const ProcessResult r = runVtp(args);
    expectRefused(r, {part}, args[0] + " " + args[args.size() - 1]);
    EXPECT_LT(r.err.size(), 400u) << r.err;
    EXPECT_EQ(r.err.find("179769"), std::string::npos) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A named pipe, a folder or a device as an input: a message saying so, at once (the
// commands blocked forever on a FIFO).
TEST(HostileInput, PipesFoldersAndDevicesAreNotFiles) {
  const std::string dir = freshTempDir("hostile_fifo");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::vector<std::vector<std::string>> commands = {
      {"predicate", fifo},
      {"plan", fifo},
      {"build", fifo, "--out", dir + "/x.vtpmap"},
      {"build", fifo + ".json", "--out", dir + "/x.vtpmap"},
      {"export", fifo, "--json", dir + "/x.json"},
  };
  std::filesystem::create_symlink(fifo, fifo + ".json");
  for (const auto& c : commands)
    expectRefused(runVtp(c), {"named pipe"}, c[0] + " " + c[1]);
  expectRefused(runVtp({"compare", fifo, baseline("ball_in_region_1.png")}), {"named pipe"},
                "compare");
  expectRefused(runVtp({"predicate", dir}), {"folder"}, "predicate on a folder");
  expectRefused(runVtp({"plan", "/dev/zero"}), {"device"}, "plan on a device");
  // An OBJ whose material library is a device, a folder or a pipe: the import went on
  // without the library and exited 0 (the seventh hostile campaign); refused by name now.
  const std::string box =
      "v 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nv 0 0 5\nv 4 0 5\nv 4 3 5\nv 0 3 5\nf 1 3 2\n"
      "f 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\n"
      "f 2 3 7\nf 2 7 6\n";
  std::filesystem::create_symlink("/dev/zero", dir + "/zero.mtl");
  std::filesystem::create_directories(dir + "/folder.mtl");
  for (const auto& [library, kind] : std::vector<std::pair<std::string, std::string>>{
           {"zero.mtl", "a device"}, {"folder.mtl", "a folder"}, {"fifo", "a named pipe"}}) {
    writeText(dir + "/m.obj", "mtllib " + library + "\n" + box);
    expectRefused(runVtp({"build", dir + "/m.obj", "--out", dir + "/m.vtpmap"}),
                  {"a file the mesh refers to is refused", library, kind}, "mtllib " + library);
  }
  // Outputs: a folder or a device is refused before any work is done.
  expectRefused(runVtp({"build", "gen:rooms:1", "--out", dir}), {"folder", "--out"}, "build out");
  expectRefused(runVtp({"build", "gen:rooms:1", "--out", "/dev/null"}), {"device", "--out"},
                "build out device");
}

// The files a mesh refers to are inputs too (the fifth campaign): a glTF's buffer or an
// OBJ's mtllib as the output is refused with the file's bytes kept, and a named pipe there
// is refused at once instead of blocking the import until its time limit.
TEST(HostileInput, TheFilesAMeshRefersToAreInputs) {
  const std::string dir = freshTempDir("hostile_companions");
  const std::string gltf = dir + "/gltf_box.gltf", buffer = dir + "/gltf_box.bin";
  writeText(gltf, readText(hostile("gltf_box.gltf")));
  const std::string bytes = readText(hostile("gltf_box.bin"));
  writeText(buffer, bytes);
  ASSERT_EQ(runVtp({"build", gltf, "--out", dir + "/ok.vtpmap"}).exitCode, 0);
  expectRefused(runVtp({"build", gltf, "--out", buffer}), {"gltf_box.bin", "input"},
                "build over the glTF's buffer");
  EXPECT_TRUE(readText(buffer) == bytes) << "the buffer was changed";
  // An OBJ and its material library.
  writeText(dir + "/box.mtl", "newmtl m\nKd 1 0 0\n");
  writeText(dir + "/box.obj",
            "mtllib box.mtl\nusemtl m\nv 0 0 0\nv 4 0 0\nv 4 3 0\nv 0 3 0\nv 0 0 5\nv 4 0 5\n"
            "v 4 3 5\nv 0 3 5\nf 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\n"
            "f 4 8 7\nf 4 7 3\nf 1 5 8\nf 1 8 4\nf 2 3 7\nf 2 7 6\n");
  expectRefused(runVtp({"build", dir + "/box.obj", "--out", dir + "/box.mtl"}),
                {"box.mtl", "input"}, "build over the OBJ's mtllib");
  EXPECT_EQ(readText(dir + "/box.mtl"), "newmtl m\nKd 1 0 0\n");
  // Files the mesh names that assimp does not open (the seventh hostile campaign: each was
  // replaced by a roadmap, exit 0): an OBJ's second material library and the texture map
  // it names, a glTF's image and a buffer no mesh reads, a COLLADA image.
  writeText(dir + "/a.mtl", "newmtl a\n");
  writeText(dir + "/b.mtl", "newmtl b\nmap_Kd -s 1 1 1 wall.jpg\n");
  writeText(dir + "/two.obj", "mtllib a.mtl b.mtl\n" + readText(dir + "/box.obj").substr(15));
  nlohmann::json textured = nlohmann::json::parse(readText(gltf));
  textured["images"] = {{{"uri", "tex.png"}}};
  textured["textures"] = {{{"source", 0}}};
  textured["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  textured["meshes"][0]["primitives"][0]["material"] = 0;
  textured["buffers"].push_back({{"uri", "spare.bin"}, {"byteLength", 8}});
  writeText(dir + "/textured.gltf", textured.dump());
  writeText(dir + "/house.dae", R"(<?xml version="1.0" encoding="utf-8"?>
<COLLADA xmlns="http://www.collada.org/2005/11/COLLADASchema" version="1.4.1">
  <asset><unit name="meter" meter="1"/><up_axis>Y_UP</up_axis></asset>
  <library_images><image id="i"><init_from>plaster.jpg</init_from></image></library_images>
  <library_geometries><geometry id="box"><mesh>
    <source id="p"><float_array id="pa" count="24">0 0 0 4 0 0 4 3 0 0 3 0 0 0 5 4 0 5 4 3 5 0 3 5</float_array>
      <technique_common><accessor source="#pa" count="8" stride="3">
        <param name="X" type="float"/><param name="Y" type="float"/><param name="Z" type="float"/>
      </accessor></technique_common></source>
    <vertices id="v"><input semantic="POSITION" source="#p"/></vertices>
    <triangles count="12"><input semantic="VERTEX" source="#v" offset="0"/>
      <p>0 2 1 0 3 2 4 5 6 4 6 7 0 1 5 0 5 4 3 7 6 3 6 2 0 4 7 0 7 3 1 2 6 1 6 5</p></triangles>
  </mesh></geometry></library_geometries>
  <library_visual_scenes><visual_scene id="s"><node id="n"><instance_geometry url="#box"/></node>
  </visual_scene></library_visual_scenes>
  <scene><instance_visual_scene url="#s"/></scene>
</COLLADA>
)");
  for (const auto& [mesh, named] :
       std::vector<std::pair<std::string, std::string>>{{"two.obj", "wall.jpg"},  // b.mtl names it
                                                        {"two.obj", "b.mtl"},
                                                        {"textured.gltf", "tex.png"},
                                                        {"textured.gltf", "spare.bin"},
                                                        {"house.dae", "plaster.jpg"}}) {
    writeText(dir + "/" + named, "PRECIOUS\n");
    expectRefused(runVtp({"build", dir + "/" + mesh, "--out", dir + "/" + named}),
                  {named, "is also an input"}, "build " + mesh + " over " + named);
    EXPECT_EQ(readText(dir + "/" + named), "PRECIOUS\n") << named << " was replaced";
  }
  // Not an input (the test's own control; the closed box has no free space to build in).
  EXPECT_EQ(runVtp({"build", dir + "/house.dae", "--out", dir + "/house.vtpmap"})
                .err.find("is also an input"),
            std::string::npos);
  // The buffer a named pipe: refused by name, at once.
  std::filesystem::remove(buffer);
  ASSERT_EQ(::mkfifo(buffer.c_str(), 0600), 0);
  const auto t0 = std::chrono::steady_clock::now();
  expectRefused(runVtp({"build", gltf, "--out", dir + "/x.vtpmap"}), {"gltf_box.bin", "named pipe"},
                "a glTF whose buffer is a pipe");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
}

// Standard output that cannot be written (a full disk, /dev/full behind `>`) is an error:
// exit 0 passed a truncated JSON on (the campaign: `vtp predicate --random 100 > /dev/full`
// exited 0, and on a full disk left 57 KB of a JSON).
TEST(HostileInput, AStandardOutputThatCannotBeWrittenIsAnError) {
  const std::string dir = freshTempDir("hostile_full");
  const std::string scenario = scenarioFile("maze-small.json");
  const std::vector<std::vector<std::string>> commands = {
      {"predicate", "--random", "100"},
      {"--help"},
      {"plan", scenario, "--json", "--cache", dir + "/small.vtpmap"},
      {"build", scenario, "--out", dir + "/built.vtpmap", "--json"},
  };
  for (const auto& c : commands)
    expectRefused(runVtp(c, "/dev/full"), {"cannot write the standard output"}, c[0]);
  // The same commands to a file exit 0 (the test's own control).
  EXPECT_EQ(runVtp({"predicate", "--random", "100"}).exitCode, 0);
}

// An output in a folder that takes no new file (every output is a temporary file there,
// then renamed) is refused before the work: `vtp build` built the whole roadmap first and
// failed at its write (the sixth hostile campaign). Run without root's rights, for whom a
// folder's permissions do not apply.
TEST(HostileInput, AnOutputInAFolderThatTakesNoFileIsRefusedBeforeTheWork) {
  const std::string dir = freshTempDir("hostile_readonly");
  const std::string readOnly = dir + "/read-only", open = dir + "/open";
  std::filesystem::create_directories(readOnly);
  std::filesystem::create_directories(open);
  std::filesystem::permissions(readOnly, std::filesystem::perms(0555));
  std::filesystem::permissions(open, std::filesystem::perms(0777));
  std::filesystem::permissions(dir, std::filesystem::perms(0755));
  const std::string scenario = dir + "/maze-small.json";  // nobody may not reach the clone
  std::filesystem::copy_file(scenarioFile("maze-small.json"), scenario);
  std::filesystem::permissions(scenario, std::filesystem::perms(0644));
  // Each command with the option its message must name (the old message came from the
  // write: "cannot write ... (cannot create a file in ...)", after the build).
  const std::vector<std::pair<std::string, std::vector<std::string>>> commands = {
      {"--out", {"build", scenario, "--out", readOnly + "/m.vtpmap"}},
      {"--cache", {"plan", scenario, "--cache", readOnly + "/m.vtpmap"}},
      {"--trajectory",
       {"plan", scenario, "--cache", open + "/m.vtpmap", "--trajectory", readOnly + "/t.csv"}},
      {"--out", {"predicate", "--random", "10", "--out", readOnly + "/cases.json"}}};
  for (const auto& [option, c] : commands) {
    const ProcessResult r = runVtpWithoutRoot(c);
    expectRefused(r,
                  {option + " \"" + readOnly, "cannot create a file in folder \"" + readOnly,
                   "Permission denied"},
                  c[0] + " " + option);
    EXPECT_EQ(r.err.find("building"), std::string::npos) << "built first: " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(readOnly + "/m.vtpmap"));
  // The same user writes into a folder that takes files (the test's own control).
  const ProcessResult r = runVtpWithoutRoot({"build", scenario, "--out", open + "/m.vtpmap"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(open + "/m.vtpmap"));
  std::filesystem::permissions(readOnly, std::filesystem::perms(0755));
}

// The second campaign's findings, each accepted before (exit 0 or exit 4):
// - a key twice in one scenario object: the last one won (a second camera_radius of 0.05
//   after 0.3 planned with 0.05);
// - a flat scene (one triangle): 65,756 balls sticking out of a domain of no volume;
// - a roadmap file claiming a camera radius its spheres do not keep (checksums valid): the
//   certificate caught the path and `vtp plan` reported its own bug (exit 4), where the
//   file is at fault (exit 2, naming it);
// - `export --pairs -1` and `--pairs ''` exported every pair; `bench-rays --rays -1` said
//   "cannot create std::vector larger than max_size()".
TEST(HostileInput, TheSecondCampaignsFindingsAreRefusedByName) {
  const std::string dir = freshTempDir("hostile_second");
  {
    std::string text = readText(scenarioFile("maze-small.json"));
    const std::size_t at = text.find("\"camera_radius\"");
    ASSERT_NE(at, std::string::npos);
    text.insert(at, "\"camera_radius\": 0.05, ");
    const std::string file = dir + "/twice.json";
    writeText(file, text);
    expectRefused(runVtp({"plan", file}), {"key \"camera_radius\" twice"}, "duplicate key");
  }
  {
    const std::string mesh = dir + "/one_triangle.obj";
    writeText(mesh, "v 0 0 0\nv 10 0 0\nv 0 0 10\nf 1 2 3\n");
    const std::string out = dir + "/flat.vtpmap";
    expectRefused(runVtp({"build", mesh, "--out", out}), {"flat in y", "domain"}, "flat scene");
    EXPECT_FALSE(std::filesystem::exists(out));
    // Nearly flat: a box 4e-12 thick (the seventh campaign: 16 balls of radius up to 1.3
    // standing out of it, exit 0), and one thinner than the camera it is built for.
    const std::string box =
        "v 0 0 0\nv 9 0 0\nv 9 3 0\nv 0 3 0\nv 0 0 T\nv 9 0 T\nv 9 3 T\nv 0 3 T\nf 1 3 2\n"
        "f 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 4 8 7\nf 4 7 3\nf 2 3 7\nf 2 7 6\n";
    // (open at x = 0, so that its inside is free space)
    for (const auto& [thickness, radius, words] :
         std::vector<std::tuple<std::string, std::string, std::string>>{
             {"4e-12", "",
              "flat in z: 4e-12 thick (the scene's bounds), less than a millionth of its "
              "width 3"},
             {"0.5", "0.3",
              "flat in z: 0.5 thick (the scene's bounds), less than the camera's "
              "diameter (2 x 0.3)"}}) {
      std::string text = box;
      for (std::size_t at = text.find('T'); at != std::string::npos; at = text.find('T'))
        text.replace(at, 1, thickness);
      writeText(mesh, text);
      std::vector<std::string> c = {"build", mesh, "--out", out};
      if (!radius.empty())
        c.insert(c.end(), {"--camera-radius", radius, "--r-min", "0.05", "--r-max", "1"});
      expectRefused(runVtp(c), {words}, "a box " + thickness + " thick");
      EXPECT_FALSE(std::filesystem::exists(out));
    }
  }
  {
    const std::string built = dir + "/small.vtpmap";
    ASSERT_EQ(runVtp({"build", scenarioFile("maze-small.json"), "--out", built}).exitCode, 0);
    Roadmap map = readRoadmap(built);
    map.cameraRadius = 5.0;  // its spheres keep 0.3
    const std::string claimed = dir + "/claims.vtpmap";
    writeRoadmap(claimed, map);
    nlohmann::json j = nlohmann::json::parse(readText(scenarioFile("maze-small.json")));
    j["roadmap"] = {{"file", claimed}};
    j["camera_radius"] = 0.9;
    const std::string file = dir + "/claims.json";
    writeText(file, j.dump());
    const std::string before = readText(claimed);
    const ProcessResult r = runVtp({"plan", file});
    expectRefused(r, {claimed, "does not keep the camera radius 5", "vtp build"}, "claimed radius");
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_EQ(readText(claimed), before);
    for (const char* pairs : {"-1", "", "18446744073709551616", "0"})
      expectRefused(runVtp({"export", built, "--json", dir + "/pairs.json", "--pairs", pairs}),
                    {"--pairs"}, std::string("--pairs ") + pairs);
    EXPECT_FALSE(std::filesystem::exists(dir + "/pairs.json"));
  }
  for (const char* rays : {"-1", "", "18446744073709551616", "99999999999999"})
    expectRefused(runVtp({"bench-rays", "gen:maze", "--rays", rays}), {"--rays"},
                  std::string("--rays ") + rays);
  // Smaller gaps: two motions for one obstacle, a comment that is not a string, a hex number.
  {
    nlohmann::json j = nlohmann::json::parse(readText(scenarioFile("maze-plan.json")));
    j["obstacles"][0]["velocity"] = {0.1, 0.0, 0.0};
    j["obstacles"][0]["keyframes"] = {{{"t", 0.0}, {"center", {7.0, 1.6, 7.7}}},
                                      {{"t", 5.0}, {"center", {8.0, 1.6, 7.7}}}};
    const std::string two = dir + "/two_motions.json";
    writeText(two, j.dump());
    expectRefused(runVtp({"plan", two}), {"obstacles[0]", "both \"velocity\" and \"keyframes\""},
                  "two motions");
    j = nlohmann::json::parse(readText(scenarioFile("maze-plan.json")));
    j["comment"] = 42;
    const std::string comment = dir + "/comment.json";
    writeText(comment, j.dump());
    expectRefused(runVtp({"plan", comment}), {"comment", "expected a string"}, "comment");
  }
  expectRefused(runVtp({"build", "gen:rooms:1", "--out", dir + "/hex.vtpmap", "--scale", "0x10"}),
                {"--scale", "not a decimal number"}, "--scale 0x10");
}

// An output that is one of the inputs is refused, and the input keeps every byte.
TEST(HostileInput, AnOutputNeverOverwritesAnInput) {
  const std::string dir = freshTempDir("hostile_same");
  const std::string cases = dir + "/cases.json";
  std::filesystem::copy_file(fixture("cases.json"), cases);
  const std::string mesh = dir + "/m.obj";
  writeText(mesh, "v 0 0 0\nv 4 0 0\nv 0 4 0\nv 0 0 4\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  ASSERT_EQ(runVtp({"build", "gen:rooms:1", "--out", dir + "/r.vtpmap", "--r-min", "0.3",
                    "--coverage", "0.6", "--visibility-rays", "2"})
                .exitCode,
            0);
  const std::string scenario = dir + "/s.json";
  std::filesystem::copy_file(scenarioFile("maze-plan.json"), scenario);
  struct Case {
    std::vector<std::string> args;
    std::string input, option;
  };
  std::vector<Case> all = {
      {{"predicate", cases, "--out", cases}, cases, "--out"},
      {{"predicate", cases, "--out", dir + "/./cases.json"}, cases, "--out"},
      {{"export", dir + "/r.vtpmap", "--json", dir + "/r.vtpmap"}, dir + "/r.vtpmap", "--json"},
      {{"build", mesh, "--out", mesh}, mesh, "--out"},
      {{"build", scenario, "--out", scenario}, scenario, "--out"},
      {{"plan", scenario, "--trajectory", scenario}, scenario, "--trajectory"},
      {{"plan", scenario, "--cache", scenario}, scenario, "--cache"},
  };
  const std::string image = dir + "/a.png";
  std::filesystem::copy_file(baseline("ball_in_region_1.png"), image);
  all.push_back(
      {{"compare", image, baseline("ball_in_region_2.png"), "--diff", image}, image, "--diff"});
  // The text sidecars are inputs of compare too, and every file of both folders of
  // compare-dir (the campaign's F1, F2: a --diff onto a sidecar, a --report onto a baseline).
  const std::string b = dir + "/b.png";
  std::filesystem::copy_file(baseline("ball_in_region_2.png"), b);
  std::filesystem::copy_file(baseline("ball_in_region_2.text.json"), dir + "/b.text.json");
  all.push_back(
      {{"compare", image, b, "--diff", dir + "/b.text.json"}, dir + "/b.text.json", "--diff"});
  std::filesystem::create_directories(dir + "/base");
  std::filesystem::create_directories(dir + "/out");
  for (const char* f : {"/base/b.png", "/out/b.png"})
    std::filesystem::copy_file(b, dir + f);
  std::filesystem::copy_file(dir + "/b.text.json", dir + "/base/b.text.json");
  all.push_back({{"compare-dir", dir + "/base", dir + "/out", "--report", dir + "/base/b.png"},
                 dir + "/base/b.png",
                 "--report"});
  all.push_back(
      {{"compare-dir", dir + "/base", dir + "/out", "--report", dir + "/base/b.text.json"},
       dir + "/base/b.text.json",
       "--report"});
  for (const Case& c : all) {
    const std::string before = readText(c.input);
    const ProcessResult r = runVtp(c.args);
    expectRefused(r, {c.option, "is also an input"}, c.args[0] + " " + c.option);
    EXPECT_EQ(readText(c.input), before) << c.args[0] << " changed its input " << c.input;
  }
  // --cache is rebuilt over a roadmap file only: a file that is not one (F5: notes.txt was
  // replaced by a roadmap) is refused and kept.
  const std::string notes = dir + "/notes.txt";
  writeText(notes, "my notes, not a roadmap\n");
  const ProcessResult cache = runVtp({"plan", scenario, "--cache", notes});
  expectRefused(cache, {"--cache", notes, "not a roadmap", "not overwriting"}, "plan --cache");
  EXPECT_EQ(readText(notes), "my notes, not a roadmap\n");
  // And so is `vtp build --out` (it replaced a CSV by a roadmap with exit 0, the 31st stop's
  // trial), before any building, the file named once.
  const ProcessResult build = runVtp({"build", scenario, "--out", notes});
  expectRefused(build, {"--out " + notes + ": not a roadmap", "not overwriting"}, "build --out");
  EXPECT_EQ(readText(notes), "my notes, not a roadmap\n");
  EXPECT_EQ(build.err.find("sampling"), std::string::npos) << build.err;
}

}  // namespace
}  // namespace vtp::test

namespace vtp::test {
namespace {

// A scenario whose domain is a billion metres long (inside the coordinate limit): the
// sampler stops at its sphere limit far below the coverage target, and `vtp plan` refuses it
// as `vtp build` does, in a second, instead of computing the visibility table of 100,000
// spheres (the campaign's H2 ran past 60 s).
TEST(HostileInput, AScenarioBuildStoppedBelowItsCoverageIsRefused) {
  const std::string dir = freshTempDir("hostile_big_domain");
  const std::string scenario = dir + "/s.json";
  std::filesystem::copy_file(hostile("plan-domain-1e9-long.json"), scenario);
  expectRefused(runVtp({"plan", scenario}), {"below the target", "usable balls", "r-min"},
                "plan on a billion-metre domain");
  // What is wrong is the domain, and the message says so first (it said only "raise
  // --r-min, lower --coverage or raise --max-spheres", the sixth hostile campaign).
  for (const std::string command : {"plan", "build"}) {
    std::vector<std::string> c = {command, scenario};
    if (command == "build") c.insert(c.end(), {"--out", dir + "/m.vtpmap"});
    const ProcessResult r = runVtp(c);
    expectRefused(r,
                  {"the domain is 1e+09 long along z, more than 100 times the scene's largest "
                   "side (30.3): give a domain that fits the scene"},
                  command + " on a billion-metre domain");
    EXPECT_LT(r.err.find("the domain is"), r.err.find("raise --r-min")) << r.err;
  }
}

}  // namespace
}  // namespace vtp::test
