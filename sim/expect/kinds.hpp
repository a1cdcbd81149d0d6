#pragma once
// The table of expectation kinds: the scenario parser looks a kind's name up here, the run's
// tracker starts each expectation's monitor through its row. Adding a kind is a file in
// kinds/ with its row, and the row's line in kinds.cpp.

#include <span>
#include <string_view>

#include "sim/expect/kind.hpp"

namespace hyperdog::sim {

using ExpectationKinds = std::span<const ExpectationKind* const>;

/// Every kind, in the order of scenarios/README.md's table (and of errors listing them).
ExpectationKinds expectation_kinds();
/// The kind of that name, null if there is none.
const ExpectationKind* find_expectation_kind(std::string_view name, ExpectationKinds kinds = expectation_kinds());

}  // namespace hyperdog::sim
