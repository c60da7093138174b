#pragma once
// The message of an exception as the CLI prints it: the project's errors carry their own
// text (the file, the field, the value); the standard library's terse ones get a sentence.

#include <exception>
#include <filesystem>
#include <new>
#include <string>

#include "vtp/support/file_paths.h"

namespace vtp::cli {

inline std::string errorText(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr)
    return "out of memory: the input asks for more memory than this machine can give "
           "(std::bad_alloc)";
  // std::filesystem's own text ("filesystem error: status: File name too long [<the
  // whole path>]") named the call and printed a 256-byte name uncut: the path, cut, and
  // what the system said.
  if (const auto* fe = dynamic_cast<const std::filesystem::filesystem_error*>(&e)) {
    std::string text = fe->path1().empty() ? std::string("a file") : quotedPath(fe->path1());
    if (!fe->path2().empty()) text += " and " + quotedPath(fe->path2());
    return text + ": " + fe->code().message();
  }
  return e.what();
}

}  // namespace vtp::cli
