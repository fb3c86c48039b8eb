#pragma once
// The exception c3to throws for bad input and failed set-up, and its one refinement.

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

/// A class that serves the scenario's ground truth (CreationContext::ground_truth) was created
/// without a scenario: not a fault of the pipeline, which a host without a scenario (c3to
/// validate P.yaml) reports as "needs a scenario" instead of failing.
class ScenarioRequired final : public Error {
 public:
  using Error::Error;
};

}  // namespace c3to
