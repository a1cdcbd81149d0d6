// The statistics, tolerances, verdicts and ordering of `hyperdog compare` on constructed data
// (sim/app/compare_stats.*, sim/app/compare.*).

#include "sim/app/compare_stats.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sim/app/compare.hpp"

namespace hyperdog::sim {
namespace {
namespace fs = std::filesystem;

MetricSamples samples(std::vector<double> v, uint64_t first_seed = 1) {
  MetricSamples s;
  for (size_t i = 0; i < v.size(); ++i) s.seeds.push_back(first_seed + i);
  s.values = std::move(v);
  return s;
}

const std::vector<double> kNoisy = {1.00, 1.03, 0.98, 1.01, 0.99};

TEST(Bootstrap, IdenticalRunsGiveAZeroIntervalAndSame) {
  const DiffCi d = bootstrap_mean_difference(samples(kNoisy), samples(kNoisy), 2000, 7);
  EXPECT_TRUE(d.paired);
  EXPECT_EQ(d.n_pairs, 5);
  EXPECT_EQ(d.diff, 0.0);
  EXPECT_EQ(d.lo, 0.0);
  EXPECT_EQ(d.hi, 0.0);
  EXPECT_EQ(verdict_of(d, 0.01, Direction::kLower), Verdict::kSame);
}

TEST(Bootstrap, IsReproducibleWithItsSeedAndDependsOnIt) {
  const std::vector<double> b = {1.00, 1.03, 0.98, 1.01, 0.99, 1.02, 0.97, 1.04};
  const std::vector<double> shift = {0.051, 0.113, -0.027, 0.072, 0.034, 0.089, -0.011, 0.066};
  std::vector<double> c = b;
  double mean_shift = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    c[i] += shift[i];
    mean_shift += shift[i] / static_cast<double>(c.size());
  }
  const DiffCi a = bootstrap_mean_difference(samples(b), samples(c), 997, 42);
  const DiffCi again = bootstrap_mean_difference(samples(b), samples(c), 997, 42);
  const DiffCi other = bootstrap_mean_difference(samples(b), samples(c), 997, 43);
  EXPECT_EQ(a.lo, again.lo);
  EXPECT_EQ(a.hi, again.hi);
  EXPECT_TRUE(a.lo != other.lo || a.hi != other.hi);
  // The interval holds the mean difference and lies within the differences' range.
  EXPECT_NEAR(a.diff, mean_shift, 1e-12);
  EXPECT_LT(a.lo, a.diff);
  EXPECT_GT(a.hi, a.diff);
  EXPECT_GT(a.lo, -0.027);
  EXPECT_LT(a.hi, 0.113);
}

TEST(Bootstrap, AShiftedCandidateIsWorseOrBetterByDirection) {
  std::vector<double> up = kNoisy;
  for (double& v : up) v += 0.5;
  const MetricSamples b = samples(kNoisy), c = samples(up);
  const DiffCi raw = bootstrap_mean_difference(b, c, 2000, 1);
  EXPECT_NEAR(raw.diff, 0.5, 1e-12);
  EXPECT_GT(raw.lo, 0.0);
  // Higher values: worse under a max bound, better under a min bound.
  const DiffCi lower =
      bootstrap_mean_difference(badness(b, Direction::kLower, 0), badness(c, Direction::kLower, 0), 2000, 1);
  EXPECT_EQ(verdict_of(lower, 0.1, Direction::kLower), Verdict::kWorse);
  const DiffCi higher =
      bootstrap_mean_difference(badness(b, Direction::kHigher, 0), badness(c, Direction::kHigher, 0), 2000, 1);
  EXPECT_EQ(verdict_of(higher, 0.1, Direction::kHigher), Verdict::kBetter);
  // No direction: changed, either way.
  EXPECT_EQ(verdict_of(raw, 0.1, Direction::kNone), Verdict::kChanged);
  // The shift within the tolerance: same.
  EXPECT_EQ(verdict_of(lower, 0.6, Direction::kLower), Verdict::kSame);
}

TEST(Bootstrap, TargetDirectionJudgesTheDistanceToTheTarget) {
  // Target 1.5: the baseline at ~1.0 is 0.5 away, a candidate at ~1.4 is 0.1 away (better),
  // one at ~2.2 is 0.7 away (worse) though both moved up.
  std::vector<double> near = kNoisy, far = kNoisy;
  for (double& v : near) v += 0.4;
  for (double& v : far) v += 1.2;
  const MetricSamples b = badness(samples(kNoisy), Direction::kTarget, 1.5);
  EXPECT_EQ(verdict_of(bootstrap_mean_difference(b, badness(samples(near), Direction::kTarget, 1.5), 2000, 3), 0.05,
                       Direction::kTarget),
            Verdict::kBetter);
  EXPECT_EQ(verdict_of(bootstrap_mean_difference(b, badness(samples(far), Direction::kTarget, 1.5), 2000, 3), 0.05,
                       Direction::kTarget),
            Verdict::kWorse);
}

TEST(Bootstrap, NoiseWithinToleranceIsSame) {
  // Seed-to-seed noise of +-0.03 and no shift: the interval straddles 0.
  const std::vector<double> c = {1.02, 1.00, 1.01, 0.98, 1.00};
  const DiffCi d = bootstrap_mean_difference(samples(kNoisy), samples(c), 2000, 5);
  EXPECT_LT(d.lo, 0.0);
  EXPECT_GT(d.hi, 0.0);
  EXPECT_EQ(verdict_of(d, 0.0, Direction::kLower), Verdict::kSame);
}

TEST(Bootstrap, PairingBySeedRemovesTheSpreadBetweenSeeds) {
  // Seeds differ by a lot, the candidate adds 0.5 to each.
  const std::vector<double> base = {1, 5, 9, 13, 17};
  std::vector<double> cand = base;
  for (double& v : cand) v += 0.5;
  const DiffCi paired = bootstrap_mean_difference(samples(base, 1), samples(cand, 1), 2000, 9);
  EXPECT_TRUE(paired.paired);
  EXPECT_EQ(paired.lo, 0.5);
  EXPECT_EQ(paired.hi, 0.5);
  EXPECT_EQ(verdict_of(paired, 0.1, Direction::kLower), Verdict::kWorse);
  // The same values on other seeds: unpaired, the interval spans the seeds' spread.
  const DiffCi unpaired = bootstrap_mean_difference(samples(base, 1), samples(cand, 101), 2000, 9);
  EXPECT_FALSE(unpaired.paired);
  EXPECT_EQ(unpaired.n_pairs, 0);
  EXPECT_NEAR(unpaired.diff, 0.5, 1e-12);
  EXPECT_LT(unpaired.lo, 0.0);
  EXPECT_GT(unpaired.hi, 1.0);
  EXPECT_EQ(verdict_of(unpaired, 0.1, Direction::kLower), Verdict::kSame);
  // Partly common seeds: paired on those only.
  const DiffCi some = bootstrap_mean_difference(samples(base, 1), samples(cand, 4), 100, 9);
  EXPECT_TRUE(some.paired);
  EXPECT_EQ(some.n_pairs, 2);
}

TEST(Bootstrap, AMissingSideIsMissing) {
  const DiffCi d = bootstrap_mean_difference(samples(kNoisy), MetricSamples{}, 100, 1);
  EXPECT_EQ(d.n_cand, 0);
  EXPECT_EQ(verdict_of(d, 0.0, Direction::kLower), Verdict::kMissing);
}

TEST(Tolerance, IsTheLargerOfAbsoluteAndRelative) {
  EXPECT_DOUBLE_EQ((Tolerance{0.5, 0.05}).of(2.0), 0.5);
  EXPECT_DOUBLE_EQ((Tolerance{0.5, 0.05}).of(-40.0), 2.0);
  const Tolerances t = default_tolerances();
  EXPECT_DOUBLE_EQ(t.rule("s", "max_tilt", "deg", Direction::kLower, 0).tolerance.abs, 0.5);
  EXPECT_DOUBLE_EQ(t.rule("s", "x", "furlong", Direction::kLower, 0).tolerance.rel, 0.05);
}

// A tolerance file in a temporary folder.
std::string tolerance_file(const std::string& text) {
  static int n = 0;
  const fs::path p = fs::temp_directory_path() /
                     ("hyperdog_compare_tol_" + std::to_string(getpid()) + "_" + std::to_string(n++) + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

TEST(ToleranceFile, OverridesByUnitMetricAndScenario) {
  const std::string p = tolerance_file(
      "units:\n  deg: {abs: 2.0, rel: 0.1}\nmetrics:\n  distance: {abs: 0.2, direction: lower}\n"
      "scenarios:\n  trot: {distance: {direction: target, target: 1.0}}\n");
  const Tolerances t = read_tolerances(p);
  EXPECT_DOUBLE_EQ(t.rule("a", "max_tilt", "deg", Direction::kLower, 0).tolerance.abs, 2.0);
  const MetricRule other = t.rule("walk", "distance", "m", Direction::kHigher, 0);
  EXPECT_EQ(other.direction, Direction::kLower);
  EXPECT_DOUBLE_EQ(other.tolerance.abs, 0.2);
  const MetricRule trot = t.rule("trot", "distance", "m", Direction::kHigher, 0);
  EXPECT_EQ(trot.direction, Direction::kTarget);
  EXPECT_DOUBLE_EQ(trot.target, 1.0);
  EXPECT_DOUBLE_EQ(trot.tolerance.abs, 0.2);
  fs::remove(p);
}

TEST(ToleranceFile, ErrorsNameTheFileLineAndKey) {
  const struct {
    const char* text;
    const char* message;
  } cases[] = {
      {"metrics:\n  max_tilt: {abs: 1, tolerance: 2}\n", ":2: unknown key 'metrics.max_tilt.tolerance'"},
      {"metrics:\n  max_tilt: {abs: -1}\n", "key 'metrics.max_tilt.abs'"},
      {"metrics:\n  max_tilt: {direction: up}\n", "'up' is not a direction"},
      {"metrics:\n  d: {direction: target}\n", "target needs a `target` value"},
      {"units:\n  deg: {direction: lower}\n", "a unit takes only abs and rel"},
      {"speed: {}\n", ":1: unknown key 'speed'"},
      {"metrics: [1, 2\n", "malformed YAML"},
      {"metrics:\n  a: {abs: 1}\n  a: {abs: 2}\n", "given twice"},
      {"- 1\n", "must be a map"},
  };
  for (const auto& c : cases) {
    const std::string p = tolerance_file(c.text);
    try {
      read_tolerances(p);
      ADD_FAILURE() << "no error for:\n" << c.text;
    } catch (const CompareError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(p), std::string::npos) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << what << "\nwanted: " << c.message;
    }
    fs::remove(p);
  }
  EXPECT_THROW(read_tolerances("/nonexistent/tolerances.yaml"), CompareError);
}

// A suite of constructed runs: per scenario the outcomes per seed and one metric's values.
struct FakeScenario {
  std::string name;
  std::vector<Outcome> outcomes;
  std::vector<double> values;
};
LoadedSuite fake_suite(const std::vector<FakeScenario>& scenarios) {
  LoadedSuite L;
  for (const FakeScenario& f : scenarios) {
    ScenarioRuns s;
    s.name = f.name;
    MetricSeries m;
    m.key = "max_tilt";
    m.metric = "max tilt";
    m.unit = "deg";
    m.kind = "max_tilt";
    m.direction = Direction::kLower;
    for (size_t i = 0; i < f.outcomes.size(); ++i) {
      SuiteRow row;
      row.name = f.name;
      row.seed = i + 1;
      row.outcome = f.outcomes[i];
      s.rows.push_back(row);
      m.samples.seeds.push_back(i + 1);
      m.samples.values.push_back(f.values[i]);
    }
    s.metrics.push_back(m);
    L.scenarios.push_back(std::move(s));
  }
  return L;
}

TEST(CompareSuites, NewlyFailingFirstThenWorseBetterSame) {
  const auto P = Outcome::kPass;
  const LoadedSuite base = fake_suite({{"a_same", {P, P, P}, {2, 2.1, 2}},
                                       {"b_better", {P, P, P}, {5, 5.1, 5}},
                                       {"c_worse", {P, P, P}, {2, 2.1, 2}},
                                       {"d_fails", {P, P, P}, {2, 2.1, 2}},
                                       {"e_diverges", {P, P, P}, {2, 2.1, 2}}});
  const LoadedSuite cand = fake_suite({{"a_same", {P, P, P}, {2, 2.1, 2}},
                                       {"b_better", {P, P, P}, {3, 3.1, 3}},
                                       {"c_worse", {P, P, P}, {4, 4.1, 4}},
                                       {"d_fails", {P, Outcome::kFail, P}, {2, 2.1, 2}},
                                       {"e_diverges", {P, P, Outcome::kDiverged}, {2, 2.1, 2}}});
  const Comparison c = compare_suites(base, &cand, default_tolerances(), 500);
  ASSERT_EQ(c.scenarios.size(), 5u);
  EXPECT_EQ(c.scenarios[0].name, "d_fails");
  EXPECT_EQ(c.scenarios[1].name, "e_diverges");
  EXPECT_EQ(c.scenarios[0].status, ScenarioStatus::kNewlyFailing);
  EXPECT_EQ(c.scenarios[1].status, ScenarioStatus::kNewlyFailing);
  EXPECT_EQ(c.scenarios[2].name, "c_worse");
  EXPECT_EQ(c.scenarios[2].status, ScenarioStatus::kWorse);
  EXPECT_EQ(c.scenarios[3].name, "b_better");
  EXPECT_EQ(c.scenarios[3].status, ScenarioStatus::kBetter);
  EXPECT_EQ(c.scenarios[4].status, ScenarioStatus::kSame);
  EXPECT_EQ(c.scenarios[0].outcome_changes.front(), "seed 2: pass -> fail");
  EXPECT_EQ(c.scenarios[1].outcome_changes.front(), "seed 3: pass -> diverged");
  EXPECT_EQ(c.exit_code(), 1);
  // The Markdown lists the regressions, not the better or the same.
  const std::string md = comparison_markdown(c);
  EXPECT_NE(md.find("| d_fails | newly_failing | outcome"), std::string::npos) << md;
  EXPECT_NE(md.find("| c_worse | worse | max_tilt"), std::string::npos) << md;
  EXPECT_EQ(md.find("b_better"), std::string::npos) << md;
}

TEST(CompareSuites, NothingWorseExitsZero) {
  const auto P = Outcome::kPass;
  const LoadedSuite base = fake_suite({{"a", {P, P}, {5, 5.1}}, {"b", {Outcome::kFail, P}, {2, 2}}});
  const LoadedSuite cand = fake_suite({{"a", {P, P}, {3, 3.1}}, {"b", {P, P}, {2, 2}}});
  const Comparison c = compare_suites(base, &cand, default_tolerances(), 500);
  EXPECT_EQ(c.count(ScenarioStatus::kBetter), 2);  // a lower tilt; b passes more often
  EXPECT_EQ(c.exit_code(), 0);
  EXPECT_NE(comparison_markdown(c).find("no regressions"), std::string::npos);
}

TEST(CompareSuites, ToleranceDecidesBetweenWorseAndSame) {
  const auto P = Outcome::kPass;
  const LoadedSuite base = fake_suite({{"a", {P, P}, {2, 2.1}}});
  // 0.7 deg more: above the default 0.5 deg, below 1 deg.
  const LoadedSuite cand = fake_suite({{"a", {P, P}, {2.7, 2.8}}});
  EXPECT_EQ(compare_suites(base, &cand, default_tolerances(), 500).exit_code(), 1);
  Tolerances loose = default_tolerances();
  loose.by_metric["max_tilt"].abs = 1.0;
  EXPECT_EQ(compare_suites(base, &cand, loose, 500).exit_code(), 0);
}

}  // namespace
}  // namespace hyperdog::sim
