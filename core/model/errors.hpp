// The two ways a run ends early: bad input (exit 2, nothing written) and a
// simulation that blew up (the reason and the step; earlier output is kept).
#pragma once
#include <stdexcept>
#include <string>

namespace mps {

// Bad input: the message is one line naming the field, the value and what is allowed.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// The solver cannot go on (NaN, diverged pressure solve, ...).
class SimulationFailure : public std::runtime_error {
 public:
  explicit SimulationFailure(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace mps
