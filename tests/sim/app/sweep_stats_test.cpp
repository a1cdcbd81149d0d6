// Tests of sim/app/sweep_stats and the seed sweep's aggregates: Student's t quantile against a
// printed table, mean, sample standard deviation and confidence interval against a hand
// computation, and a scenario's rows (some passing, some failing, some not completed) grouped.

#include "sim/app/sweep_stats.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sim/app/suite_report.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(StudentT, QuantilesMatchTheTable) {
  // t(0.975, dof) tabulated to six decimals (each checked by integrating the t density with
  // Simpson's rule: the CDF there is 0.975 within 3e-8), and the normal's 1.959964 as the limit.
  const std::pair<int64_t, double> table[] = {{1, 12.706205}, {2, 4.302653},   {3, 3.182446},   {4, 2.776445},
                                              {5, 2.570582},  {9, 2.262157},   {10, 2.228139},  {29, 2.045230},
                                              {30, 2.042272}, {100, 1.983972}, {1000, 1.962339}};
  for (const auto& [dof, t] : table) EXPECT_NEAR(student_t_quantile(0.975, dof), t, 5e-6) << dof;
  EXPECT_NEAR(student_t_quantile(0.975, 10000000), 1.959964, 5e-6);
  // Other probabilities: t(0.95, 1) = tan(0.45 pi) exactly (the Cauchy distribution), t(0.5) = 0.
  EXPECT_NEAR(student_t_quantile(0.95, 1), std::tan(0.45 * M_PI), 1e-9);
  EXPECT_NEAR(student_t_quantile(0.995, 4), 4.604095, 5e-6);
  EXPECT_NEAR(student_t_quantile(0.5, 7), 0.0, 1e-12);
  EXPECT_TRUE(std::isnan(student_t_quantile(0.975, 0)));
  EXPECT_TRUE(std::isnan(student_t_quantile(1.0, 3)));
}

TEST(StudentT, IncompleteBetaAgainstClosedForms) {
  // I_x(1, 1) = x; I_x(a, 1) = x^a; I_x(1/2, 1/2) = 2/pi asin(sqrt(x)).
  for (double x : {0.0, 0.1, 0.5, 0.77, 1.0}) {
    EXPECT_NEAR(regularized_incomplete_beta(1, 1, x), x, 1e-14);
    EXPECT_NEAR(regularized_incomplete_beta(3.5, 1, x), std::pow(x, 3.5), 1e-14);
    EXPECT_NEAR(regularized_incomplete_beta(0.5, 0.5, x), 2 / M_PI * std::asin(std::sqrt(x)), 1e-13);
  }
}

TEST(SampleStats, MeanSdAndIntervalByHand) {
  // 1, 2, 4: mean 7/3; squared deviations 16/9 + 1/9 + 25/9 = 42/9, over n - 1 = 2: sd = sqrt(7/3);
  // half width t(0.975, 2) sd / sqrt(3) = 4.302653 * 1.527525 / 1.732051 = 3.794583.
  const SampleStats s = sample_stats({1.0, 2.0, 4.0});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 7.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.sd, std::sqrt(7.0 / 3.0));
  EXPECT_NEAR(s.ci95_low, 7.0 / 3.0 - 3.794583, 2e-6);
  EXPECT_NEAR(s.ci95_high, 7.0 / 3.0 + 3.794583, 2e-6);
  // Equal values: no spread, the interval is the mean.
  const SampleStats flat = sample_stats({0.25, 0.25, 0.25, 0.25});
  EXPECT_EQ(flat.sd, 0.0);
  EXPECT_EQ(flat.ci95_low, 0.25);
  EXPECT_EQ(flat.ci95_high, 0.25);
  // One value: a mean, no deviation, no interval; none: nothing.
  const SampleStats one = sample_stats({5.0});
  EXPECT_EQ(one.n, 1);
  EXPECT_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isnan(one.sd) && std::isnan(one.ci95_low) && std::isnan(one.ci95_high));
  const SampleStats none = sample_stats({});
  EXPECT_EQ(none.n, 0);
  EXPECT_TRUE(std::isnan(none.mean));
}

SuiteRow run_of(const std::string& name, uint64_t seed, Outcome o, std::vector<MetricValue> metrics) {
  SuiteRow row;
  row.name = name;
  row.seed = seed;
  row.outcome = o;
  row.metrics = std::move(metrics);
  return row;
}

TEST(ScenarioAggregate, PassRateCountsEveryRunAndStatisticsOnlyTheCompletedOnes) {
  SuiteReport r;
  r.seeds = 5;
  const auto d = [](double v) { return MetricValue{"walks", "distance", "m", v}; };
  const auto t = [](double v) { return MetricValue{"level", "max_tilt", "deg", v}; };
  r.rows = {run_of("trot", 1, Outcome::kPass, {d(1.0), t(3.0)}),
            run_of("trot", 2, Outcome::kFail, {d(2.0), t(kNaN)}),  // a value not measured: left out
            run_of("trot", 3, Outcome::kDiverged, {d(100.0), t(100.0)}),
            run_of("trot", 4, Outcome::kPass, {d(4.0), t(5.0)}),
            run_of("trot", 5, Outcome::kError, {}),
            run_of("stand", 1, Outcome::kPass, {t(0.5)})};
  const std::vector<ScenarioAggregate> a = aggregate_scenarios(r);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].name, "trot");
  EXPECT_EQ(a[0].runs, 5);
  EXPECT_EQ(a[0].passed, 2);
  EXPECT_EQ(a[0].failed, 1);
  EXPECT_EQ(a[0].diverged, 1);
  EXPECT_EQ(a[0].errors, 1);
  EXPECT_DOUBLE_EQ(a[0].pass_rate, 0.4);
  ASSERT_EQ(a[0].metrics.size(), 2u);
  // distance over the pass, fail, pass runs: 1, 2, 4 (the diverged run's 100 left out).
  EXPECT_EQ(a[0].metrics[0].name, "walks");
  EXPECT_EQ(a[0].metrics[0].unit, "m");
  EXPECT_EQ(a[0].metrics[0].stats.n, 3);
  EXPECT_DOUBLE_EQ(a[0].metrics[0].stats.mean, 7.0 / 3.0);
  EXPECT_NEAR(a[0].metrics[0].stats.ci95_high, 7.0 / 3.0 + 3.794583, 2e-6);
  // tilt: 3 and 5: mean 4, sd sqrt(2), half width t(0.975, 1) sqrt(2) / sqrt(2) = 12.706205.
  EXPECT_EQ(a[0].metrics[1].stats.n, 2);
  EXPECT_DOUBLE_EQ(a[0].metrics[1].stats.mean, 4.0);
  EXPECT_DOUBLE_EQ(a[0].metrics[1].stats.sd, std::sqrt(2.0));
  EXPECT_NEAR(a[0].metrics[1].stats.ci95_low, 4.0 - 12.706205, 5e-6);
  EXPECT_EQ(a[1].name, "stand");
  EXPECT_EQ(a[1].runs, 1);
  EXPECT_DOUBLE_EQ(a[1].pass_rate, 1.0);
  EXPECT_EQ(a[1].metrics[0].stats.mean, 0.5);
  EXPECT_TRUE(std::isnan(a[1].metrics[0].stats.ci95_low));
  // The names of the runs carry their seeds in a sweep, not otherwise.
  EXPECT_EQ(run_name(r, r.rows[2]), "trot[seed=3]");
  r.seeds = 0;
  EXPECT_EQ(run_name(r, r.rows[2]), "trot");
}

}  // namespace
}  // namespace hyperdog::sim
