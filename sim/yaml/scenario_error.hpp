#pragma once
// The one error of scenario files: "FILE:LINE: key 'a.b': what is wrong".

#include <stdexcept>

namespace hyperdog::sim {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hyperdog::sim
