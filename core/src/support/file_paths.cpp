#include "vtp/support/file_paths.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>  // renameat2, RENAME_NOREPLACE
#include <cstring>
#include <filesystem>
#include <initializer_list>
#include <mutex>

namespace vtp {
namespace fs = std::filesystem;
namespace {

// Whether p lies in one of the folders `roots` ("/proc/", ...), lexically.
bool under(const fs::path& p, std::initializer_list<const char*> roots) {
  const std::string s = p.lexically_normal().string();
  for (const char* root : roots)
    if (s.rfind(root, 0) == 0) return true;
  return false;
}

// Whether p lies in a system folder of devices or process files (/dev/stdout is a link to
// /proc/self/fd/1: replaced by a regular file, it was gone for every program).
bool systemPath(const fs::path& p) {
  return under(p, {"/dev/", "/proc/", "/sys/"});
}

// "a folder", "a named pipe", ... for what is not a regular file.
std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a named pipe";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  return "not a regular file";
}

std::string errnoText(int e) {
  return e != 0 ? std::strerror(e) : "unknown error";
}

// requireInputFile, then the file opened read-only and checked again on its descriptor
// (into st); the caller closes the descriptor.
int openRegularFile(const std::string& path, const std::string& role, std::uint64_t maxBytes,
                    struct stat& st) {
  requireInputFile(path, role, maxBytes);
  // O_NONBLOCK: a file swapped for a FIFO after the check still cannot block the open.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw InputError("cannot open " + role + " " + quotedPath(path) + ": " + errnoText(errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(role + " " + quotedPath(path) + " is not a regular file");
  }
  return fd;
}

}  // namespace

std::string quotedPath(const std::string& path) {
  std::string q = "\"";
  if (path.size() <= 200) return q.append(path).append("\"");
  q.append(path, 0, 100).append("...").append(path, path.size() - 60, 60);
  return q.append("\" (").append(std::to_string(path.size())).append(" bytes)");
}

void requireInputFile(const std::string& path, const std::string& role, std::uint64_t maxBytes) {
  if (path.empty()) throw InputError(role + ": no file given");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) throw InputError(role + " not found: " + quotedPath(path));
    throw InputError("cannot open " + role + " " + quotedPath(path) + ": " + errnoText(e));
  }
  if (!S_ISREG(st.st_mode))
    throw InputError(role + " " + quotedPath(path) + " is " + kindOf(st.st_mode) + ", not a file");
  // /proc and /sys files say 0 bytes and are made as they are read (/proc/self/maps was
  // "empty file (0 bytes)"): none is an input.
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(path, ec);
  if (!ec && under(real, {"/proc/", "/sys/"}))
    throw InputError(role + " " + quotedPath(path) + " is a process's or the system's file, not " +
                     "a file to read");
  if (static_cast<std::uint64_t>(st.st_size) > maxBytes)
    throw InputError(role + " " + quotedPath(path) + " is " + std::to_string(st.st_size) +
                     " bytes, above the limit of " + std::to_string(maxBytes));
}

std::string readInputFile(const std::string& path, const std::string& role,
                          std::uint64_t maxBytes) {
  struct stat st {};
  const int fd = openRegularFile(path, role, maxBytes, st);
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      throw InputError("cannot read " + role + " " + quotedPath(path) + ": " + errnoText(e));
    }
    bytes.append(buffer, static_cast<std::size_t>(n));
    if (bytes.size() > maxBytes) {
      ::close(fd);
      throw InputError(role + " " + quotedPath(path) + " is above the limit of " +
                       std::to_string(maxBytes) + " bytes");
    }
  }
  ::close(fd);
  return bytes;
}

namespace {

// The file an output path names: the path itself, or, where it is a symbolic link, the end
// of its chain of links (the link is kept and its target replaced, as an editor does).
// Refuses a path, or a link, into /dev, /proc or /sys, and a loop of links.
std::string outputTarget(const std::string& path, const std::string& role) {
  fs::path p(path);
  for (int links = 0;; ++links) {
    if (systemPath(p) || systemPath(fs::absolute(p)))
      throw InputError(
          role + " " + quotedPath(path) +
          (links == 0 ? std::string(" is") : " leads to " + quotedPath(p.string()) + ",") +
          " a device or a process's file; write to a file, or to standard output "
          "by the command's own option");
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p.string();
    if (links == 40) throw InputError(role + " " + quotedPath(path) + ": too many levels of links");
    std::error_code ec;
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) throw InputError(role + " " + quotedPath(path) + ": " + ec.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
}

}  // namespace

void requireOutputPath(const std::string& given, const std::string& role,
                       const std::vector<std::string>& inputs) {
  if (given.empty()) throw InputError(role + ": no output file given");
  if (given.back() == '/') throw InputError(role + " " + quotedPath(given) + " names a folder");
  if (given.size() >= 4096)  // PATH_MAX: it was "folder ... does not exist"
    throw InputError(role + " " + quotedPath(given.substr(0, 60) + "...") + ": the path is " +
                     std::to_string(given.size()) + " bytes, longer than the 4095 a path holds");
  const std::string output = outputTarget(given, role);
  if (fs::path(output).filename().string().size() > 255)
    throw InputError(role + " " + quotedPath(given) +
                     ": its file name is longer than 255 bytes, the most a folder holds");
  const fs::path folder = fs::path(output).parent_path();
  struct stat st {};
  if (::stat(output.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      throw InputError(role + " " + quotedPath(output) + " is " + kindOf(st.st_mode) +
                       ", not a file it can replace");
  } else {
    std::error_code ec;
    if (!folder.empty() && !fs::is_directory(folder, ec))
      throw InputError(role + " " + quotedPath(output) + ": folder " + quotedPath(folder.string()) +
                       " does not exist");
  }
  // The file is written as a temporary file in its folder, then renamed: the folder must
  // take a new file, whether or not the output exists (a read-only folder was found only at
  // the write, after the work: the sixth hostile campaign). access() knows a read-only file
  // system also for root.
  const std::string folderText = folder.empty() ? std::string(".") : folder.string();
  if (::access(folderText.c_str(), W_OK | X_OK) != 0)
    throw InputError(role + " " + quotedPath(output) + ": cannot create a file in folder " +
                     quotedPath(folderText) + " (" + errnoText(errno) + ")");
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    std::error_code ec;
    const bool same = fs::weakly_canonical(input, ec) == fs::weakly_canonical(output, ec) ||
                      fs::equivalent(input, output, ec);
    if (same)
      throw InputError(role + " " + quotedPath(output) +
                       " is also an input; it would be overwritten (write somewhere else)");
  }
}

std::shared_ptr<const MappedFile> MappedFile::open(const std::string& path, const std::string& role,
                                                   std::uint64_t maxBytes) {
  struct stat st {};
  const int fd = openRegularFile(path, role, maxBytes, st);
  std::shared_ptr<MappedFile> f(new MappedFile);
  f->size_ = static_cast<std::size_t>(st.st_size);
  if (f->size_ > 0) {
    void* p = ::mmap(nullptr, f->size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED) {
      const int e = errno;
      ::close(fd);
      f->size_ = 0;
      throw InputError("cannot read " + role + " " + quotedPath(path) + ": " + errnoText(e));
    }
    ::madvise(p, f->size_, MADV_SEQUENTIAL);
    f->data_ = static_cast<const char*>(p);
  }
  ::close(fd);
  return f;
}

void MappedFile::release() const {
  if (data_ != nullptr) ::madvise(const_cast<char*>(data_), size_, MADV_DONTNEED);
}

MappedFile::~MappedFile() {
  if (data_ != nullptr) ::munmap(const_cast<char*>(data_), size_);
}

namespace {

// The temporary files being written, removed by the handler of a terminating signal
// (SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2) before the signal ends the process:
// a build stopped while its roadmap was being written left a 15 MB ".office.vtpmap.tmp4572" (the
// fourth hostile campaign). Slots of pointers into the AtomicFiles' own strings, set and cleared
// atomically; the handler calls only unlink, signal and raise (async-signal-safe).
constexpr int kTempSlots = 16;
std::atomic<const char*> gTemps[kTempSlots];

extern "C" void removeTempsAndDie(int sig) {
  for (std::atomic<const char*>& slot : gTemps)
    if (const char* p = slot.load()) ::unlink(p);
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// Installed once, for the signals whose action is still the default (a program's own
// handler, or an ignored signal, is left alone).
void installTempCleanup() {
  static std::once_flag once;
  std::call_once(once, [] {
    // (SIGQUIT is Ctrl+\; SIGALRM, SIGUSR1 and SIGUSR2 end a process too: each left the
    // temporary file, the ninth hostile campaign.)
    for (const int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;
      struct sigaction act {};
      act.sa_handler = &removeTempsAndDie;
      sigemptyset(&act.sa_mask);
      ::sigaction(sig, &act, nullptr);
    }
    // Past a file-size limit (ulimit -f) the write fails with EFBIG, which is reported,
    // instead of SIGXFSZ ending the process with the temporary file left (exit 153).
    struct sigaction old {};
    if (::sigaction(SIGXFSZ, nullptr, &old) == 0 && old.sa_handler == SIG_DFL)
      ::signal(SIGXFSZ, SIG_IGN);
  });
}

int registerTemp(const char* path) {
  for (int i = 0; i < kTempSlots; ++i) {
    const char* empty = nullptr;
    if (gTemps[i].compare_exchange_strong(empty, path)) return i;
  }
  return -1;  // more than 16 at once: not removed on a signal
}

void unregisterTemp(int slot) {
  if (slot >= 0) gTemps[slot].store(nullptr);
}

}  // namespace

TemporaryFileGuard::TemporaryFileGuard(std::string path) : path_(std::move(path)) {
  installTempCleanup();
  slot_ = registerTemp(path_.c_str());
}

TemporaryFileGuard::~TemporaryFileGuard() {
  unregisterTemp(slot_);
}

AtomicFile::AtomicFile(const std::string& given) : path_(outputTarget(given, "cannot write")) {
  const fs::path target(path_);
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode))
    throw InputError("cannot write " + quotedPath(given) + ": it is " + kindOf(st.st_mode));
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  // "." + name + ".tmp" + pid [+ "-" + attempt], the name cut so that it stays within a
  // folder's 255 bytes. Created exclusively and never through a link: a file or a link
  // planted at that name (to have the roadmap written over another file) is left alone,
  // and another name taken.
  std::string stem = target.filename().string();
  if (stem.size() > 200) stem.resize(200);
  installTempCleanup();
  int error = 0;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string name = ".";  // appended: GCC 12 warns of a false -Wrestrict for "." + ...
    name += stem;
    name += ".tmp";
    name += std::to_string(::getpid());
    if (attempt > 0) {
      name += '-';
      name += std::to_string(attempt);
    }
    tmp_ = (dir / name).string();
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ >= 0 || errno != EEXIST) break;
  }
  if (fd_ < 0) {
    error = errno;
    throw InputError("cannot write " + quotedPath(given) + " (cannot create a file in " +
                     quotedPath(dir.string()) + ": " + errnoText(error) + ")");
  }
  slot_ = registerTemp(tmp_.c_str());
  // A file replaced keeps its permissions and, where allowed, its owner (a private 0600
  // file became world-readable).
  if (exists) {
    (void)::fchmod(fd_, st.st_mode & 07777);
    if (st.st_uid != ::geteuid() || st.st_gid != ::getegid())
      (void)!::fchown(fd_, st.st_uid, st.st_gid);
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
  unregisterTemp(slot_);
}

void AtomicFile::fail(int error) {
  ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  fs::remove(tmp_, ec);
  unregisterTemp(slot_);
  slot_ = -1;
  throw InputError("cannot write " + vtp::quotedPath(path_) + ": " + errnoText(error));
}

void AtomicFile::write(const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::write(fd_, p + done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
}

void AtomicFile::writeAt(std::uint64_t offset, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t n = ::pwrite(fd_, p + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
}

void AtomicFile::sync() {
  if (::fsync(fd_) != 0 && errno != EINVAL) fail(errno);
}

bool AtomicFile::commit(WhenExists whenExists) {
  if (::fsync(fd_) != 0 && errno != EINVAL) fail(errno);
  const int closed = ::close(fd_);
  const int closeError = errno;
  fd_ = -1;
  std::error_code ec;
  if (closed != 0) {
    fs::remove(tmp_, ec);
    unregisterTemp(slot_);
    slot_ = -1;
    throw InputError("cannot write " + vtp::quotedPath(path_) + ": " + errnoText(closeError));
  }
  if (whenExists == WhenExists::Keep) {
    int error = 0;
    if (::renameat2(AT_FDCWD, tmp_.c_str(), AT_FDCWD, path_.c_str(), RENAME_NOREPLACE) != 0) {
      error = errno;
      if (error == EINVAL || error == ENOSYS) {  // no RENAME_NOREPLACE here: link, then unlink
        error = ::link(tmp_.c_str(), path_.c_str()) == 0 ? 0 : errno;
        if (error == 0) ::unlink(tmp_.c_str());
        // No hard links either (vboxsf, 9p, some FUSE): a rename where nothing is there now
        // (a file made between the test and the rename is replaced: the small race left).
        struct stat st {};
        if ((error == EPERM || error == EOPNOTSUPP || error == ENOSYS) &&
            ::lstat(path_.c_str(), &st) != 0 && errno == ENOENT)
          error = ::rename(tmp_.c_str(), path_.c_str()) == 0 ? 0 : errno;
      }
    }
    if (error != 0) fs::remove(tmp_, ec);  // (removed before unregistered: no window)
    unregisterTemp(slot_);
    slot_ = -1;
    if (error == EEXIST) return false;
    if (error != 0)
      throw InputError("cannot write " + vtp::quotedPath(path_) + ": " + errnoText(error));
    return true;
  }
  fs::rename(tmp_, path_, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp_, ignored);
  }
  unregisterTemp(slot_);
  slot_ = -1;
  if (ec) throw InputError("cannot write " + vtp::quotedPath(path_) + ": " + ec.message());
  return true;
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  AtomicFile file(path);
  file.write(bytes.data(), bytes.size());
  file.commit();
}

}  // namespace vtp
