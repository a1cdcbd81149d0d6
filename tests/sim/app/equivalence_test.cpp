// The physics equivalence check on constructed suites (sim/app/equivalence.*): relative bounds,
// the absolute floor of near-zero quantities, rows without values, scenarios in one suite
// only, suites of other seeds; and the run metrics it reads from a small synthetic telemetry
// (sim/app/run_trace.*).

#include "sim/app/equivalence.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

namespace hyperdog::sim {
namespace {
namespace fs = std::filesystem;

// A scenario's runs with seeds 1..n, all passed, and per metric key its values (one per seed).
ScenarioRuns runs(const std::string& name, const std::map<std::string, std::vector<double>>& values, int n = 5) {
  ScenarioRuns s;
  s.name = name;
  for (int i = 0; i < n; ++i) {
    SuiteRow row;
    row.name = name;
    row.seed = static_cast<uint64_t>(i + 1);
    row.outcome = Outcome::kPass;
    s.rows.push_back(row);
  }
  for (const auto& [key, v] : values) {
    MetricSeries m;
    m.key = key;
    m.kind = "run";
    for (size_t i = 0; i < v.size(); ++i) {
      m.samples.seeds.push_back(i + 1);
      m.samples.values.push_back(v[i]);
    }
    s.metrics.push_back(m);
  }
  return s;
}

LoadedSuite suite(std::vector<ScenarioRuns> scenarios) {
  LoadedSuite L;
  L.scenarios = std::move(scenarios);
  return L;
}

// Five values with the given mean (spread +-2 %, mean exact).
std::vector<double> around(double mean) {
  return {mean * 0.98, mean * 1.02, mean * 0.99, mean * 1.01, mean};
}

// A trot-like scenario's five metrics, each scaled by its factor (1: the baseline's values).
std::map<std::string, std::vector<double>> trot(double speed = 1, double height_mm = 0, double roll = 1,
                                                double pitch = 1, double slip = 1) {
  return {{"run.mean_forward_speed_mps", around(0.1 * speed)},
          {"run.mean_height_m", around(0.2375 + height_mm / 1000.0)},
          {"run.rms_roll_deg", around(1.5 * roll)},
          {"run.rms_pitch_deg", around(1.1 * pitch)},
          {"run.mean_stance_slip_m", around(0.004 * slip)}};
}

const EquivalenceRow& row(const EquivalenceReport& r, const std::string& scenario, const std::string& key) {
  for (const ScenarioEquivalence& s : r.scenarios)
    if (s.name == scenario)
      for (const EquivalenceRow& x : s.rows)
        if (x.bound.key == key) return x;
  throw std::runtime_error("no row " + scenario + "/" + key);
}

std::string printed(const EquivalenceReport& r) {
  char* buf = nullptr;
  size_t len = 0;
  FILE* f = open_memstream(&buf, &len);
  print_equivalence(r, f);
  std::fclose(f);
  std::string s(buf, len);
  std::free(buf);
  return s;
}

TEST(Equivalence, TheBoundsAreTheDocumentedOnes) {
  const std::vector<EquivalenceBound> b = physics_equivalence_bounds();
  ASSERT_EQ(b.size(), 5u);
  EXPECT_EQ(b[0].key, "run.mean_forward_speed_mps");
  EXPECT_EQ(b[0].tolerance.rel, 0.05);
  EXPECT_EQ(b[1].key, "run.mean_height_m");
  EXPECT_EQ(b[1].tolerance.abs, 0.001);
  EXPECT_EQ(b[1].tolerance.rel, 0.0);
  EXPECT_EQ(b[2].key, "run.rms_roll_deg");
  EXPECT_EQ(b[3].key, "run.rms_pitch_deg");
  EXPECT_EQ(b[2].tolerance.rel, 0.10);
  EXPECT_EQ(b[3].tolerance.rel, 0.10);
  EXPECT_EQ(b[4].key, "run.mean_stance_slip_m");
  EXPECT_EQ(b[4].tolerance.rel, 0.20);
}

TEST(Equivalence, IdenticalSuitesPass) {
  const LoadedSuite a = suite({runs("trot", trot())});
  const EquivalenceReport r = check_equivalence(a, a, physics_equivalence_bounds());
  EXPECT_TRUE(r.passed());
  EXPECT_EQ(r.failed_rows(), 0);
  ASSERT_EQ(r.scenarios.size(), 1u);
  EXPECT_EQ(r.scenarios[0].rows.size(), 5u);
  EXPECT_EQ(r.scenarios[0].seeds, (std::vector<uint64_t>{1, 2, 3, 4, 5}));
  for (const EquivalenceRow& x : r.scenarios[0].rows) EXPECT_EQ(x.diff, 0.0);
  EXPECT_NE(printed(r).find("equivalence: PASS, 1 scenario, 0 failing rows"), std::string::npos) << printed(r);
}

TEST(Equivalence, EachRowPassesInsideItsBoundAndFailsOutside) {
  const LoadedSuite base = suite({runs("trot", trot())});
  // Inside: speed +4.9 %, height +0.9 mm, roll -9.9 %, pitch +9.9 %, slip -19.9 %.
  const LoadedSuite inside = suite({runs("trot", trot(1.049, 0.9, 0.901, 1.099, 0.801))});
  EXPECT_TRUE(check_equivalence(base, inside, physics_equivalence_bounds()).passed())
      << printed(check_equivalence(base, inside, physics_equivalence_bounds()));
  // Outside, one row at a time: only that row fails.
  const std::vector<std::pair<std::string, ScenarioRuns>> outside = {
      {"run.mean_forward_speed_mps", runs("trot", trot(1.051))},
      {"run.mean_forward_speed_mps", runs("trot", trot(0.949))},
      {"run.mean_height_m", runs("trot", trot(1, 1.1))},
      {"run.mean_height_m", runs("trot", trot(1, -1.1))},
      {"run.rms_roll_deg", runs("trot", trot(1, 0, 1.101))},
      {"run.rms_pitch_deg", runs("trot", trot(1, 0, 1, 0.899))},
      {"run.mean_stance_slip_m", runs("trot", trot(1, 0, 1, 1, 1.201))},
  };
  for (const auto& [key, cand_runs] : outside) {
    const EquivalenceReport r = check_equivalence(base, suite({cand_runs}), physics_equivalence_bounds());
    EXPECT_FALSE(r.passed()) << key;
    EXPECT_EQ(r.failed_rows(), 1) << key;
    EXPECT_FALSE(row(r, "trot", key).passed) << key;
    EXPECT_EQ(row(r, "trot", key).absolute, key == "run.mean_height_m") << key;  // the height's bound is 1 mm
    const std::string text = printed(r);
    EXPECT_NE(text.find("trot: FAIL"), std::string::npos) << text;
    EXPECT_NE(text.find("equivalence: FAIL, 1 scenario, 1 failing row\n"), std::string::npos) << text;
  }
}

TEST(Equivalence, NearZeroQuantitiesAreJudgedAbsolutely) {
  // A stand: forward speed 0.3 mm/s, slip 0.14 mm; 5 % and 20 % of these are below the floors.
  const auto stand = [](double speed_mps, double slip_m) {
    return std::map<std::string, std::vector<double>>{{"run.mean_forward_speed_mps", around(speed_mps)},
                                                      {"run.mean_height_m", around(0.2314)},
                                                      {"run.rms_roll_deg", around(0.138)},
                                                      {"run.rms_pitch_deg", around(0.175)},
                                                      {"run.mean_stance_slip_m", around(slip_m)}};
  };
  const LoadedSuite base = suite({runs("stand", stand(0.0003, 0.00014))});
  // Three times the speed and twice the slip, but within 1 mm/s and 0.2 mm: passes.
  const EquivalenceReport near =
      check_equivalence(base, suite({runs("stand", stand(0.0009, 0.00028))}), physics_equivalence_bounds());
  EXPECT_TRUE(near.passed()) << printed(near);
  EXPECT_TRUE(row(near, "stand", "run.mean_forward_speed_mps").absolute);
  EXPECT_DOUBLE_EQ(row(near, "stand", "run.mean_forward_speed_mps").limit, 0.001);
  EXPECT_TRUE(row(near, "stand", "run.mean_stance_slip_m").absolute);
  EXPECT_FALSE(row(near, "stand", "run.rms_roll_deg").absolute);  // 0.138 deg: relative
  EXPECT_NE(printed(near).find("(abs)"), std::string::npos);
  // Beyond the floors: fails.
  const EquivalenceReport far =
      check_equivalence(base, suite({runs("stand", stand(-0.0008, 0.00036))}), physics_equivalence_bounds());
  EXPECT_FALSE(row(far, "stand", "run.mean_forward_speed_mps").passed);
  EXPECT_FALSE(row(far, "stand", "run.mean_stance_slip_m").passed);
  EXPECT_EQ(far.failed_rows(), 2);
}

TEST(Equivalence, AMissingValueFailsItsRow) {
  const LoadedSuite base = suite({runs("trot", trot())});
  std::map<std::string, std::vector<double>> no_slip = trot();
  no_slip.erase("run.mean_stance_slip_m");
  const EquivalenceReport r = check_equivalence(base, suite({runs("trot", no_slip)}), physics_equivalence_bounds());
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(row(r, "trot", "run.mean_stance_slip_m").note, "no value in the candidate");
  EXPECT_NE(printed(r).find("FAIL: no value in the candidate"), std::string::npos) << printed(r);
}

TEST(Equivalence, ScenariosInOneSuiteOrOfOtherSeedsFail) {
  const LoadedSuite base = suite({runs("trot", trot()), runs("walk", trot())});
  const EquivalenceReport only = check_equivalence(base, suite({runs("trot", trot())}), physics_equivalence_bounds());
  EXPECT_FALSE(only.passed());
  ASSERT_EQ(only.scenarios.size(), 2u);
  EXPECT_EQ(only.scenarios[1].problem, "only in the baseline");
  EXPECT_EQ(only.failed_rows(), 1);
  // The candidate lost a run (a diverged seed): the means are over other runs.
  ScenarioRuns four = runs("trot", trot());
  four.rows[2].outcome = Outcome::kDiverged;
  const EquivalenceReport seeds =
      check_equivalence(suite({runs("trot", trot())}), suite({four}), physics_equivalence_bounds());
  EXPECT_FALSE(seeds.passed());
  EXPECT_EQ(seeds.scenarios[0].problem,
            "the suites completed other runs: seeds 1..5 in the baseline, 1,2,4,5 in the candidate");
}

// The run metrics the check reads, on a telemetry of three rows computed by hand.
TEST(RunTrace, MeanHeightAndRmsRollAndPitch) {
  const fs::path dir = fs::temp_directory_path() / ("equivalence_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string path = (dir / "telemetry.csv").string();
  {
    std::ofstream f(path);
    f << "t_s,base_vx_mps,base_vy_mps,base_z_m,base_roll_rad,base_pitch_rad,base_yaw_rad,other\n"
         "0.00,0.10,0.00,0.230,0.010,-0.030,0.0,7\n"
         "0.01,0.20,0.00,0.240,-0.020,0.000,0.0,7\n"
         "0.02,0.00,0.30,0.250,0.020,0.040,1.5707963267948966,7\n";
  }
  const TraceMetrics m = trace_metrics(read_run_trace(path));
  const double deg = 180.0 / M_PI;
  EXPECT_NEAR(m.mean_height_m, 0.240, 1e-12);
  EXPECT_NEAR(m.rms_roll_deg, std::sqrt((1e-4 + 4e-4 + 4e-4) / 3.0) * deg, 1e-9);
  EXPECT_NEAR(m.rms_pitch_deg, std::sqrt((9e-4 + 0.0 + 16e-4) / 3.0) * deg, 1e-9);
  EXPECT_NEAR(m.mean_forward_speed_mps, (0.1 + 0.2 + 0.3) / 3.0, 1e-12);
  // RMS, not the mean: a roll that swings symmetrically has mean 0 and RMS its amplitude.
  EXPECT_GT(m.rms_roll_deg, 0.5);
  // Without the columns: no value (NaN), never 0.
  {
    std::ofstream f(path);
    f << "t_s,base_vx_mps\n0.0,0.1\n";
  }
  const TraceMetrics none = trace_metrics(read_run_trace(path));
  EXPECT_TRUE(std::isnan(none.mean_height_m));
  EXPECT_TRUE(std::isnan(none.rms_roll_deg));
  EXPECT_TRUE(std::isnan(none.rms_pitch_deg));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hyperdog::sim
