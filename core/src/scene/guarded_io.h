#pragma once
// GuardedIO: assimp's file system, guarded (internal to the scene loader).

#include <assimp/DefaultIOSystem.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace vtp::detail {

// assimp's file access, guarded: a file the mesh refers to (a glTF buffer, an OBJ's mtllib,
// a COLLADA image) is opened only when it is a regular file (a named pipe there blocked the
// import until its time limit: assimp's own Exists() opens the file), and every file it
// opens is recorded, so that an output cannot replace one of them (`vtp build scene.gltf
// --out buffer.bin` overwrote the scene's buffer: the fifth hostile campaign).
class GuardedIO : public Assimp::DefaultIOSystem {
 public:
  explicit GuardedIO(const std::string& mainFile) : main_(mainFile) {}
  // A file that is there but not a regular file is refused (recorded) whether assimp asks
  // whether it exists or opens it: its OBJ reader asks first and went on without the
  // material library in silence (the seventh hostile campaign).
  bool Exists(const char* file) const override {
    struct stat st {};
    if (file == nullptr || ::stat(file, &st) != 0) return false;
    if (!S_ISREG(st.st_mode)) refuse(file, st);
    return S_ISREG(st.st_mode);
  }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (file == nullptr) return nullptr;
    struct stat st {};
    if (::stat(file, &st) != 0) return nullptr;  // assimp says the file is missing
    if (!S_ISREG(st.st_mode)) {
      refuse(file, st);
      return nullptr;
    }
    std::error_code ec;
    const std::string real = std::filesystem::weakly_canonical(file, ec).string();
    if (!ec && real != main_ && std::find(opened_.begin(), opened_.end(), real) == opened_.end())
      opened_.push_back(real);
    return Assimp::DefaultIOSystem::Open(file, mode);
  }
  const std::vector<std::string>& opened() const { return opened_; }
  const std::string& refused() const { return refused_; }

 private:
  void refuse(const char* file, const struct stat& st) const {
    const std::string why = std::string("\"") + file + "\" is " +
                            (S_ISFIFO(st.st_mode)                         ? "a named pipe"
                             : S_ISDIR(st.st_mode)                        ? "a folder"
                             : S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode) ? "a device"
                                                                          : "not a regular file") +
                            ", not a file to read";
    if (refused_.find(why) == std::string::npos) refused_ += (refused_.empty() ? "" : "; ") + why;
  }
  std::string main_;
  std::vector<std::string> opened_;
  mutable std::string refused_;  // Exists() is const in assimp's interface
};

}  // namespace vtp::detail
