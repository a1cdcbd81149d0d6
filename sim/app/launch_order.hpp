#pragma once
// The order in which a suite starts its runs: the longest first, so that with several jobs the
// last runs to start are short ones and the jobs end close together (longest processing time
// first, a 4/3-approximation of the shortest makespan).

#include <cstddef>
#include <vector>

namespace hyperdog::sim {

/// Indices of `cost` (e.g. each run's simulated duration [s]) from the largest cost to the
/// smallest; equal costs keep their order. A NaN cost counts as 0 (its run goes last).
std::vector<size_t> longest_first(const std::vector<double>& cost);

}  // namespace hyperdog::sim
