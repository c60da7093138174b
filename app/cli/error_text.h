#pragma once
// The message of an exception as the CLI prints it: the project's errors carry their own
// text (the file, the field, the value); the standard library's terse ones get a sentence.

#include <exception>
#include <new>
#include <string>

namespace vtp::cli {

inline std::string errorText(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e) != nullptr)
    return "out of memory: the input asks for more memory than this machine can give "
           "(std::bad_alloc)";
  return e.what();
}

}  // namespace vtp::cli
