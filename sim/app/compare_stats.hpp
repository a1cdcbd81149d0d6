#pragma once
// The statistics of `hyperdog compare`: a bootstrap confidence interval of the mean
// difference between a candidate's and a baseline's values of one metric (paired by seed when
// both have the same seeds), and the verdict against a tolerance in the metric's direction.

#include <cstdint>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// Which way a metric improves: an expectation's max bound (lower), its min bound (higher),
/// both (closer to the target, the middle of the range), or no direction (only "changed").
enum class Direction { kLower, kHigher, kTarget, kNone };
const char* to_string(Direction d);  // "lower", "higher", "target", "none"

/// The change a metric may make and still count as noise: max(abs, rel * |baseline mean|).
struct Tolerance {
  double abs = 0.0;  // in the metric's unit
  double rel = 0.0;  // fraction of the baseline mean's magnitude
  double of(double base_mean) const;
};

/// A metric's values in one suite: one per run that measured it (finite values only).
struct MetricSamples {
  std::vector<uint64_t> seeds;  // the runs' seeds, same length as values
  std::vector<double> values;
};

/// The bootstrap estimate of mean(candidate) - mean(baseline). Paired: the seeds both suites
/// measured, resampled together (the differences per seed); unpaired (no common seed): each
/// side resampled on its own.
struct DiffCi {
  bool paired = false;
  int n_base = 0;        // values in the baseline
  int n_cand = 0;        // values in the candidate
  int n_pairs = 0;       // seeds in both (paired)
  double base_mean = 0;  // over the values used (paired: the common seeds)
  double cand_mean = 0;
  double diff = 0;  // cand_mean - base_mean
  double lo = 0;    // the 95 % percentile interval of the resampled differences
  double hi = 0;
};

/// The percentile bootstrap (`resamples` draws, a fixed-seed generator: `rng_seed` gives the
/// same interval every time) of the mean difference, with `score` applied to every value first
/// (none: the values). Needs at least one value on each side (else n_base or n_cand is 0 and
/// the rest is 0).
DiffCi bootstrap_mean_difference(const MetricSamples& base, const MetricSamples& cand, int resamples,
                                 uint64_t rng_seed);

/// The samples as "badness" in `dir` (lower is better): the value (lower), its negative
/// (higher), its distance to `target` (target); kNone: the value.
MetricSamples badness(const MetricSamples& s, Direction dir, double target);

/// better / worse / same within noise; changed: a significant change in a metric without a
/// direction; missing: one side has no value.
enum class Verdict { kWorse, kBetter, kChanged, kSame, kMissing };
const char* to_string(Verdict v);  // "worse", "better", "changed", "same", "missing"

/// From the interval of the badness difference (`bad`): worse when it lies entirely above 0
/// and its mean exceeds `tolerance`, better when entirely below 0 and the mean is below
/// -tolerance, else same; with `dir` kNone the same tests on either side give changed.
Verdict verdict_of(const DiffCi& bad, double tolerance, Direction dir);

/// FNV-1a of a text: a fixed bootstrap seed per scenario and metric.
uint64_t text_seed(const std::string& text);

}  // namespace hyperdog::sim
