#include "sim/app/launch_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace hyperdog::sim {

std::vector<size_t> longest_first(const std::vector<double>& cost) {
  std::vector<size_t> order(cost.size());
  std::iota(order.begin(), order.end(), size_t{0});
  const auto key = [&cost](size_t i) { return std::isnan(cost[i]) ? 0.0 : cost[i]; };
  std::stable_sort(order.begin(), order.end(), [&key](size_t a, size_t b) { return key(a) > key(b); });
  return order;
}

}  // namespace hyperdog::sim
