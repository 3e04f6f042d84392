// The exception for bad input (error tier 1 in DESIGN.md): files, flags, configs. Its message
// names where the problem is (file, line or field), what was expected and what was found; the
// command-line tool prints it and exits non-zero before writing any result.
#pragma once

#include <stdexcept>
#include <string>

namespace dodge {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dodge
