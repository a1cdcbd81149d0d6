#pragma once
// The one error type of model loading: a malformed or inconsistent model file.

#include <stdexcept>
#include <string>

namespace hyperdog::sim {

/// Thrown by the model parsers. what() reads "FILE:LINE: element 'NAME': problem" so the
/// user can go straight to the offending line; callers print it and exit with code 2.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hyperdog::sim
