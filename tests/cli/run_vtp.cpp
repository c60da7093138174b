#include "run_vtp.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vtp::test {
namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (ch == '\'') {
      q += "'\\''";
    } else {
      q += ch;
    }
  }
  return q + "'";
}

}  // namespace

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

void expectRefused(const ProcessResult& r, std::initializer_list<std::string> parts,
                   const std::string& what) {
  EXPECT_EQ(r.exitCode, 2) << what << ": " << r.err;
  for (const std::string& p : parts)
    EXPECT_NE(r.err.find(p), std::string::npos) << what << ": no \"" << p << "\" in: " << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << what << ": " << r.err;
  EXPECT_EQ(r.err.find(": Success"), std::string::npos) << what << ": " << r.err;
}

std::string freshTempDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("vtp_cli_test_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string fixture(const std::string& name) {
  return std::string(VTP_CLI_FIXTURES) + "/" + name;
}

ProcessResult runVtp(const std::vector<std::string>& args, const std::string& stdoutTo) {
  return runVtpPrefixed("", args, stdoutTo);
}

ProcessResult runVtpWithoutRoot(const std::vector<std::string>& args) {
  if (::geteuid() != 0) return runVtpPrefixed("", args, "");
  // nobody may not reach the build tree (a clone in a folder only root may enter): run a
  // copy of the executable from a fresh folder anyone may enter.
  const char* other = std::getenv("VTP_TEST_CLI_EXE");
  const std::string exe = other != nullptr && *other != 0 ? other : VTP_CLI_EXE;
  static int copies = 0;
  const std::string dir = freshTempDir("exe" + std::to_string(copies++));
  std::filesystem::permissions(dir, std::filesystem::perms(0755));
  const std::string copy = dir + "/vtp";
  std::filesystem::copy_file(exe, copy);
  std::filesystem::permissions(copy, std::filesystem::perms(0755));
  const ProcessResult r =
      runVtpPrefixed("setpriv --reuid=65534 --regid=65534 --clear-groups ", args, "", copy);
  std::filesystem::remove_all(dir);
  return r;
}

ProcessResult runVtpPrefixed(const std::string& prefix, const std::vector<std::string>& args,
                             const std::string& stdoutTo, const std::string& exe) {
  // Output goes to files: both streams are kept apart and nothing can block on a pipe.
  static int counter = 0;
  const std::string dir = freshTempDir("run" + std::to_string(counter++));
  const std::string outPath = dir + "/stdout";
  const std::string errPath = dir + "/stderr";
  // A hang is exit 124 (a failure of the test), not a stuck test run.
  // VTP_TEST_CLI_EXE runs the same tests against another build of vtp (an older one, to
  // see a regression test fail on the code it guards against).
  const char* other = std::getenv("VTP_TEST_CLI_EXE");
  // (Appended piece by piece: GCC 12 warns, falsely, on "literal" + std::string&&.)
  std::string command = "timeout -k 5 300 ";
  command += prefix;
  command += shellQuote(!exe.empty()                      ? exe
                        : other != nullptr && *other != 0 ? std::string(other)
                                                          : std::string(VTP_CLI_EXE));
  for (const std::string& a : args) {
    command += ' ';
    command += shellQuote(a);
  }
  command += " >";
  command += shellQuote(stdoutTo.empty() ? outPath : stdoutTo);
  command += " 2>";
  command += shellQuote(errPath);

  ProcessResult r;
  const int status = std::system(command.c_str());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = stdoutTo.empty() ? readText(outPath) : std::string();
  r.err = readText(errPath);
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace vtp::test
