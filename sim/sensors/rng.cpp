#include "sim/sensors/rng.hpp"

#include <cmath>

namespace hyperdog::sim {

double rng_normal(RngStream& r) {
  if (r.has_spare) {
    r.has_spare = false;
    return r.spare_normal;
  }
  // Polar method: a uniform point in the unit disc -> two independent N(0, 1) deviates
  double u = 0, v = 0, q = 0;
  do {
    u = 2.0 * rng_uniform(r) - 1.0;
    v = 2.0 * rng_uniform(r) - 1.0;
    q = u * u + v * v;
  } while (q >= 1.0 || q == 0.0);
  const double scale = std::sqrt(-2.0 * std::log(q) / q);
  r.spare_normal = v * scale;
  r.has_spare = true;
  return u * scale;
}

}  // namespace hyperdog::sim
