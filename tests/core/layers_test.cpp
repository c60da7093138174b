// The architecture as a test (issue 13): the folders of core/ depend on each other in one
// direction only, core includes neither VTK, Qt nor the widgets, and the widgets never
// include the applications. A new include that runs back up fails here, naming the file.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// Lowest first: a folder may include itself and the folders before it.
const std::vector<std::string> kLayers = {"support", "geometry", "scene",     "visibility",
                                          "roadmap", "planning", "smoothing", "camera",
                                          "flight",  "io"};

int rank(const std::string& folder) {
  const auto it = std::find(kLayers.begin(), kLayers.end(), folder);
  return it == kLayers.end() ? -1 : static_cast<int>(it - kLayers.begin());
}

std::vector<fs::path> sources(const fs::path& root) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && (e.path().extension() == ".h" || e.path().extension() == ".cpp"))
      out.push_back(e.path());
  return out;
}

std::vector<std::string> includes(const fs::path& file) {
  static const std::regex include(R"(^\s*#\s*include\s*[<"]([^">]+)[">])");
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, include)) out.push_back(m[1]);
  }
  return out;
}

TEST(Layers, CoreFoldersIncludeOnlyTheFoldersBeforeThem) {
  const fs::path core = fs::path(VTP_SOURCE_DIR) / "core";
  int checked = 0;
  for (const fs::path& base : {core / "include" / "vtp", core / "src"}) {
    for (const fs::path& file : sources(base)) {
      const std::string folder = fs::relative(file, base).begin()->string();
      const int own = rank(folder);
      ASSERT_GE(own, 0) << file << ": folder \"" << folder << "\" is not in kLayers";
      for (const std::string& inc : includes(file)) {
        ++checked;
        EXPECT_EQ(inc.rfind("vtp/widgets", 0), std::string::npos) << file << " includes " << inc;
        EXPECT_EQ(inc.rfind("vtk", 0), std::string::npos) << file << " includes " << inc;
        EXPECT_EQ(inc.rfind("Q", 0), std::string::npos) << file << " includes " << inc;
        if (inc.rfind("vtp/", 0) != 0) continue;
        const std::string to = inc.substr(4, inc.find('/', 4) - 4);
        EXPECT_LE(rank(to), own) << file << " (" << folder << ") includes " << inc << " (" << to
                                 << "), a folder above it";
      }
    }
  }
  EXPECT_GT(checked, 300);
}

TEST(Layers, WidgetsNeverIncludeTheApplications) {
  for (const fs::path& file : sources(fs::path(VTP_SOURCE_DIR) / "widgets"))
    for (const std::string& inc : includes(file)) {
      EXPECT_EQ(inc.find("studio/"), std::string::npos) << file << " includes " << inc;
      EXPECT_EQ(inc.find("cli/"), std::string::npos) << file << " includes " << inc;
    }
}

// One concept per file (issue 13): no source file of the library, the widgets or the apps
// above 600 lines unless it says why at its top ("Over 600 lines: ..." in its first lines).
TEST(Layers, NoSourceFileAbove600LinesWithoutAReason) {
  int checked = 0;
  for (const char* folder : {"core", "widgets", "app"})
    for (const fs::path& file : sources(fs::path(VTP_SOURCE_DIR) / folder)) {
      std::ifstream in(file);
      int lines = 0;
      bool reason = false;
      for (std::string line; std::getline(in, line); ++lines)
        if (lines < 12 && line.find("Over 600 lines:") != std::string::npos) reason = true;
      ++checked;
      EXPECT_TRUE(lines <= 600 || reason)
          << file << " has " << lines << " lines and gives no reason at its top";
    }
  EXPECT_GT(checked, 150);
}

}  // namespace
