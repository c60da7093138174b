#pragma once
// The error of every reader and writer of the project's files: bad input, named in the
// message (the file, the field, the value). The CLI maps it to exit code 2.

#include <stdexcept>

namespace vtp {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace vtp
