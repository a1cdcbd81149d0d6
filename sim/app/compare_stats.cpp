// Bootstrap intervals and verdicts of `hyperdog compare`.

#include "sim/app/compare_stats.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace hyperdog::sim {
namespace {

// splitmix64: a small, fully specified generator (the same numbers on every platform).
struct SplitMix64 {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n) (Lemire's multiply-shift; the bias is below 2^-32 for n < 2^32).
  size_t below(size_t n) { return static_cast<size_t>((static_cast<unsigned __int128>(next()) * n) >> 64); }
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

// The 2.5 % and 97.5 % points of sorted draws (linear interpolation between ranks).
void percentile_interval(std::vector<double>& draws, double& lo, double& hi) {
  std::sort(draws.begin(), draws.end());
  const auto at = [&](double q) {
    const double pos = q * static_cast<double>(draws.size() - 1);
    const size_t i = static_cast<size_t>(pos);
    const double f = pos - static_cast<double>(i);
    return i + 1 < draws.size() ? draws[i] * (1.0 - f) + draws[i + 1] * f : draws[i];
  };
  lo = at(0.025);
  hi = at(0.975);
}

}  // namespace

const char* to_string(Direction d) {
  switch (d) {
    case Direction::kLower:
      return "lower";
    case Direction::kHigher:
      return "higher";
    case Direction::kTarget:
      return "target";
    case Direction::kNone:
      break;
  }
  return "none";
}

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::kWorse:
      return "worse";
    case Verdict::kBetter:
      return "better";
    case Verdict::kChanged:
      return "changed";
    case Verdict::kSame:
      return "same";
    case Verdict::kMissing:
      break;
  }
  return "missing";
}

double Tolerance::of(double base_mean) const {
  return std::max(abs, rel * std::fabs(base_mean));
}

DiffCi bootstrap_mean_difference(const MetricSamples& base, const MetricSamples& cand, int resamples,
                                 uint64_t rng_seed) {
  DiffCi r;
  r.n_base = static_cast<int>(base.values.size());
  r.n_cand = static_cast<int>(cand.values.size());
  if (r.n_base == 0 || r.n_cand == 0) return r;
  // The seeds both measured, in ascending order.
  std::map<uint64_t, double> by_seed;
  for (size_t i = 0; i < base.values.size(); ++i) by_seed.emplace(base.seeds[i], base.values[i]);
  std::vector<double> b, c;
  std::map<uint64_t, double> cand_by_seed;
  for (size_t i = 0; i < cand.values.size(); ++i) cand_by_seed.emplace(cand.seeds[i], cand.values[i]);
  for (const auto& [seed, cv] : cand_by_seed) {
    const auto it = by_seed.find(seed);
    if (it == by_seed.end()) continue;
    b.push_back(it->second);
    c.push_back(cv);
  }
  SplitMix64 rng{rng_seed};
  std::vector<double> draws(static_cast<size_t>(std::max(resamples, 1)));
  if (!b.empty()) {
    // Paired: the per-seed differences, resampled.
    r.paired = true;
    r.n_pairs = static_cast<int>(b.size());
    std::vector<double> d(b.size());
    for (size_t i = 0; i < b.size(); ++i) d[i] = c[i] - b[i];
    r.base_mean = mean(b);
    r.cand_mean = mean(c);
    r.diff = mean(d);
    for (double& x : draws) {
      double s = 0.0;
      for (size_t k = 0; k < d.size(); ++k) s += d[rng.below(d.size())];
      x = s / static_cast<double>(d.size());
    }
  } else {
    // Unpaired: each side resampled on its own.
    const std::vector<double>& bv = base.values;
    const std::vector<double>& cv = cand.values;
    r.base_mean = mean(bv);
    r.cand_mean = mean(cv);
    r.diff = r.cand_mean - r.base_mean;
    for (double& x : draws) {
      double sb = 0.0, sc = 0.0;
      for (size_t k = 0; k < bv.size(); ++k) sb += bv[rng.below(bv.size())];
      for (size_t k = 0; k < cv.size(); ++k) sc += cv[rng.below(cv.size())];
      x = sc / static_cast<double>(cv.size()) - sb / static_cast<double>(bv.size());
    }
  }
  percentile_interval(draws, r.lo, r.hi);
  return r;
}

MetricSamples badness(const MetricSamples& s, Direction dir, double target) {
  MetricSamples out = s;
  for (double& v : out.values) {
    if (dir == Direction::kHigher) v = -v;
    if (dir == Direction::kTarget) v = std::fabs(v - target);
  }
  return out;
}

Verdict verdict_of(const DiffCi& bad, double tolerance, Direction dir) {
  if (bad.n_base == 0 || bad.n_cand == 0) return Verdict::kMissing;
  const bool up = bad.lo > 0.0 && bad.diff > tolerance;
  const bool down = bad.hi < 0.0 && bad.diff < -tolerance;
  if (dir == Direction::kNone) return up || down ? Verdict::kChanged : Verdict::kSame;
  if (up) return Verdict::kWorse;
  if (down) return Verdict::kBetter;
  return Verdict::kSame;
}

uint64_t text_seed(const std::string& text) {
  uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char ch : text) h = (h ^ ch) * 0x100000001b3ULL;
  return h;
}

}  // namespace hyperdog::sim
