#pragma once
// Statistics of a seed sweep's values: mean, sample standard deviation and the 95 %
// confidence interval of the mean (Student t), and the t distribution's quantile they need.

#include <cstdint>
#include <vector>

namespace hyperdog::sim {

/// The statistics of n values; NaN where n is too small for one.
struct SampleStats {
  int64_t n = 0;           // values
  double mean = 0.0;       // n >= 1, else NaN
  double sd = 0.0;         // sample standard deviation (n - 1 in the denominator): n >= 2, else NaN
  double ci95_low = 0.0;   // mean - t(0.975, n - 1) * sd / sqrt(n): n >= 2, else NaN
  double ci95_high = 0.0;  // mean + t(0.975, n - 1) * sd / sqrt(n): n >= 2, else NaN
};

/// Mean, sample standard deviation and 95 % confidence interval of the mean of `values`
/// (two passes in the given order, so the same values give the same bits).
SampleStats sample_stats(const std::vector<double>& values);

/// The regularized incomplete beta function I_x(a, b), a, b > 0, x in [0, 1].
double regularized_incomplete_beta(double a, double b, double x);

/// The quantile t with P(T <= t) = p of Student's t distribution with `dof` >= 1 degrees of
/// freedom, p in [0.5, 1): bisection on its two-sided tail, I_{dof/(dof+t^2)}(dof/2, 1/2) = 2 (1 - p).
double student_t_quantile(double p, int64_t dof);

}  // namespace hyperdog::sim
