#pragma once
// Runs the `vtp` executable under test as a child process and captures what it printed.

#include <initializer_list>
#include <string>
#include <vector>

namespace vtp::test {

struct ProcessResult {
  int exitCode = -1;
  std::string out;  // standard output
  std::string err;  // standard error
};

// Runs `vtp ARGS...` (each argument is quoted for the shell).
// stdoutTo: where standard output goes instead (e.g. /dev/full); out is then empty.
ProcessResult runVtp(const std::vector<std::string>& args, const std::string& stdoutTo = "");

// runVtp with `prefix` before the executable: a wrapper command that ends by running its
// arguments ("sh -c 'ulimit -f 100; exec \"$0\" \"$@\"' "). exe: another executable.
ProcessResult runVtpPrefixed(const std::string& prefix, const std::vector<std::string>& args,
                             const std::string& stdoutTo = "", const std::string& exe = "");

// runVtp as a user without root's rights: as root, a copy of the executable in a folder
// anyone may enter, through `setpriv` as nobody (65534), so that a folder's permissions
// apply (root writes into a read-only folder); else as is. Its inputs must be readable by
// nobody (a copy in a freshTempDir folder).
ProcessResult runVtpWithoutRoot(const std::vector<std::string>& args);

// Exit 2 with every part in the message (and no trace of a raw library message); `what`
// names the input in the failure.
void expectRefused(const ProcessResult& r, std::initializer_list<std::string> parts,
                   const std::string& what);

// A fresh, empty folder for one test's files.
std::string freshTempDir(const std::string& name);

std::string readText(const std::string& path);
void writeText(const std::string& path, const std::string& text);

// Where the test fixtures live (tests/cli/fixtures).
std::string fixture(const std::string& name);

}  // namespace vtp::test
