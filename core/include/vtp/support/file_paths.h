#pragma once
// What the readers and writers require of a path, checked before any work: an input is an
// existing regular file (a folder, named pipe, socket or device is refused by name, so a
// FIFO never blocks a read), an output is not an input and not a folder, pipe or device,
// and an output is written atomically (a temporary file in the same folder, then rename),
// so it is either the old file or the whole new one.
// Errors are InputError with the role and the path in the message.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vtp/support/input_error.h"

namespace vtp {

// Documented size limits of the inputs (README, "Limits").
inline constexpr std::uint64_t kMaxJsonBytes = std::uint64_t{256} << 20;  // scenarios, cases

// A path in quotes for a message; one of thousands of bytes is cut in the middle, with its
// length, so that the message stays readable.
std::string quotedPath(const std::string& path);

// Throws unless `path` is an existing regular file (symbolic links are followed) no larger
// than maxBytes. `role` names it in the message: "scenario", "roadmap file", "mesh".
void requireInputFile(const std::string& path, const std::string& role,
                      std::uint64_t maxBytes = std::uint64_t{1} << 40);

// The whole file, after requireInputFile.
std::string readInputFile(const std::string& path, const std::string& role,
                          std::uint64_t maxBytes = std::uint64_t{1} << 40);

// A regular file mapped read-only into memory (after requireInputFile): its pages are read
// when first touched, so a large roadmap file is not copied into the heap. The bytes stay
// valid while the object lives. An empty file has an empty view. (The tool's own writers
// replace files by rename, which leaves a mapped file intact.)
class MappedFile {
 public:
  static std::shared_ptr<const MappedFile> open(const std::string& path, const std::string& role,
                                                std::uint64_t maxBytes = std::uint64_t{1} << 40);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  std::string_view bytes() const { return {data_, size_}; }
  // Gives the pages back to the system (madvise DONTNEED); the bytes stay readable, read
  // again from the page cache where they are touched next.
  void release() const;

 private:
  MappedFile() = default;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
};

// Throws when `output` exists and is not a regular file, when its folder does not exist,
// or when it is the same file as one of `inputs` (same path or same inode; empty entries
// are skipped). `role` names the output: "--out", "--json", "--diff".
void requireOutputPath(const std::string& output, const std::string& role,
                       const std::vector<std::string>& inputs = {});

// Writes bytes to path atomically (temporary file in the same folder, fsync'd, then
// rename). Throws InputError naming the path and the reason. A path that is a symbolic
// link writes its target (the link stays); a path or link into /dev, /proc or /sys is
// refused; a file replaced keeps its permissions; a terminating signal (SIGINT, SIGTERM,
// SIGHUP, SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2, when the program has no handler of its own)
// removes the temporary file first, and a file-size limit is an error (SIGXFSZ ignored).
void writeFileAtomically(const std::string& path, const std::string& bytes);

// A temporary file written by other code (VTK's video encoder), removed by the handler of a
// terminating signal as AtomicFile's are, for as long as the guard lives (the file itself
// is not removed by the guard).
class TemporaryFileGuard {
 public:
  explicit TemporaryFileGuard(std::string path);
  ~TemporaryFileGuard();
  TemporaryFileGuard(const TemporaryFileGuard&) = delete;
  TemporaryFileGuard& operator=(const TemporaryFileGuard&) = delete;

 private:
  std::string path_;
  int slot_ = -1;
};

// The same, for a file written in pieces (a roadmap of many MB without its copy in memory):
// write() appends, writeAt() overwrites bytes already written (a header patched at the end),
// commit() fsyncs and renames. Destroyed without commit(), it removes its temporary file and
// the target is untouched. Throws InputError naming the path and the reason.
// commit(Keep) renames only where no file of that name exists at that moment (renameat2's
// RENAME_NOREPLACE, or link where a file system lacks it) and returns false, the temporary
// file removed, where one does: a file the user made while this one was written (vtp plan
// building a scenario's missing roadmap.file while the user's `vtp build` wrote it) is kept.
class AtomicFile {
 public:
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  void write(const void* data, std::size_t size);
  void writeAt(std::uint64_t offset, const void* data, std::size_t size);
  // fsync without the rename (a pair of files synced, then both committed: a full disk
  // fails them before either replaces its target).
  void sync();
  enum class WhenExists { Replace, Keep };
  bool commit(WhenExists whenExists = WhenExists::Replace);

 private:
  [[noreturn]] void fail(int error);
  std::string path_, tmp_;
  int fd_ = -1;
  int slot_ = -1;  // in the table of temporary files removed on a terminating signal
};

}  // namespace vtp
