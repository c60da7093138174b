#include "vtp/support/file_paths.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace vtp {
namespace fs = std::filesystem;
namespace {

std::string quoted(const std::string& path) {
  return "\"" + path + "\"";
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
    throw InputError("cannot open " + role + " " + quoted(path) + ": " + errnoText(errno));
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw InputError(role + " " + quoted(path) + " is not a regular file");
  }
  return fd;
}

}  // namespace

void requireInputFile(const std::string& path, const std::string& role, std::uint64_t maxBytes) {
  if (path.empty()) throw InputError(role + ": no file given");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    const int e = errno;
    if (e == ENOENT || e == ENOTDIR) throw InputError(role + " not found: " + quoted(path));
    throw InputError("cannot open " + role + " " + quoted(path) + ": " + errnoText(e));
  }
  if (!S_ISREG(st.st_mode))
    throw InputError(role + " " + quoted(path) + " is " + kindOf(st.st_mode) + ", not a file");
  if (static_cast<std::uint64_t>(st.st_size) > maxBytes)
    throw InputError(role + " " + quoted(path) + " is " + std::to_string(st.st_size) +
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
      throw InputError("cannot read " + role + " " + quoted(path) + ": " + errnoText(e));
    }
    bytes.append(buffer, static_cast<std::size_t>(n));
    if (bytes.size() > maxBytes) {
      ::close(fd);
      throw InputError(role + " " + quoted(path) + " is above the limit of " +
                       std::to_string(maxBytes) + " bytes");
    }
  }
  ::close(fd);
  return bytes;
}

void requireOutputPath(const std::string& output, const std::string& role,
                       const std::vector<std::string>& inputs) {
  if (output.empty()) throw InputError(role + ": no output file given");
  if (output.back() == '/') throw InputError(role + " " + quoted(output) + " names a folder");
  struct stat st {};
  if (::stat(output.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode))
      throw InputError(role + " " + quoted(output) + " is " + kindOf(st.st_mode) +
                       ", not a file it can replace");
  } else {
    const fs::path parent = fs::path(output).parent_path();
    std::error_code ec;
    if (!parent.empty() && !fs::is_directory(parent, ec))
      throw InputError(role + " " + quoted(output) + ": folder " + quoted(parent.string()) +
                       " does not exist");
  }
  for (const std::string& input : inputs) {
    if (input.empty()) continue;
    std::error_code ec;
    const bool same = fs::weakly_canonical(input, ec) == fs::weakly_canonical(output, ec) ||
                      fs::equivalent(input, output, ec);
    if (same)
      throw InputError(role + " " + quoted(output) +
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
      throw InputError("cannot read " + role + " " + quoted(path) + ": " + errnoText(e));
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

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  const fs::path target(path);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw InputError("cannot write " + quoted(path) + ": it is " + kindOf(st.st_mode));
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::string tmpName = target.filename().string();
  tmpName.insert(0, 1, '.');
  tmpName.append(".tmp").append(std::to_string(::getpid()));
  tmp_ = (dir / tmpName).string();
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const int e = errno;
    throw InputError("cannot write " + quoted(path) + " (cannot create a file in " +
                     quoted(dir.string()) + ": " + errnoText(e) + ")");
  }
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) {
    ::close(fd_);
    std::error_code ec;
    fs::remove(tmp_, ec);
  }
}

void AtomicFile::fail(int error) {
  ::close(fd_);
  fd_ = -1;
  std::error_code ec;
  fs::remove(tmp_, ec);
  throw InputError("cannot write " + vtp::quoted(path_) + ": " + errnoText(error));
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

void AtomicFile::commit() {
  if (::fsync(fd_) != 0 && errno != EINVAL) fail(errno);
  const int closed = ::close(fd_);
  const int closeError = errno;
  fd_ = -1;
  std::error_code ec;
  if (closed != 0) {
    fs::remove(tmp_, ec);
    throw InputError("cannot write " + vtp::quoted(path_) + ": " + errnoText(closeError));
  }
  fs::rename(tmp_, path_, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp_, ignored);
    throw InputError("cannot write " + vtp::quoted(path_) + ": " + ec.message());
  }
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  AtomicFile file(path);
  file.write(bytes.data(), bytes.size());
  file.commit();
}

}  // namespace vtp
