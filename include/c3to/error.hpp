#pragma once
// The one exception type that c3to throws for bad input and failed set-up.

#include <stdexcept>
#include <string>

namespace c3to {

/// Thrown for every user-facing failure: a file that cannot be read, a parameter out of range,
/// a plugin that does not load. The message is complete on its own: it names the file (and line
/// and column where there is one), the field, and what was expected.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace c3to
