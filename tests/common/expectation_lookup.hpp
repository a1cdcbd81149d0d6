// A run's expectations by name, for the tests that check which of them a change makes fail.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "sim/run/runner.hpp"

namespace hyperdog::test {

/// Whether the run's expectation named `expectation` failed (a test failure when the run has
/// no such expectation).
inline bool failed(const sim::RunResult& r, const std::string& expectation) {
  for (const sim::ExpectationResult& e : r.expectations)
    if (e.name == expectation) return !e.passed;
  ADD_FAILURE() << "no expectation " << expectation << " in " << r.scenario;
  return false;
}

}  // namespace hyperdog::test
