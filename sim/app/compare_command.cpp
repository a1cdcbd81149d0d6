// `hyperdog compare BASELINE CANDIDATE`: the command around compare.* and report_html.*.

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "sim/app/commands.hpp"
#include "sim/app/compare.hpp"
#include "sim/app/report_html.hpp"
#include "sim/app/video_compare.hpp"
#include "sim/run/output_file.hpp"

namespace hyperdog::sim {
namespace fs = std::filesystem;
namespace {

bool completed(Outcome o) {
  return o == Outcome::kPass || o == Outcome::kFail;
}

// Per scenario the first seed (ascending) that completed in both suites: the plotted run.
std::map<std::string, uint64_t> first_common_seeds(const SuiteReport& a, const SuiteReport& b) {
  std::map<std::string, std::set<uint64_t>> in_a;
  for (const SuiteRow& r : a.rows)
    if (r.seed && completed(r.outcome)) in_a[r.name].insert(*r.seed);
  std::map<std::string, uint64_t> out;
  for (const SuiteRow& r : b.rows) {
    if (!r.seed || !completed(r.outcome)) continue;
    const auto it = in_a.find(r.name);
    if (it == in_a.end() || !it->second.count(*r.seed)) continue;
    const auto o = out.find(r.name);
    if (o == out.end() || *r.seed < o->second) out[r.name] = *r.seed;
  }
  return out;
}

}  // namespace

int compare_command(const CompareArgs& args) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const Tolerances tol = args.tolerances.empty() ? default_tolerances() : read_tolerances(args.tolerances);
    SuiteReport base_report = read_suite_dir(args.baseline);
    SuiteReport cand_report = read_suite_dir(args.candidate);
    const std::map<std::string, uint64_t> plot = first_common_seeds(base_report, cand_report);
    const LoadedSuite base = load_suite(args.baseline, std::move(base_report), plot);
    const LoadedSuite cand = load_suite(args.candidate, std::move(cand_report), plot);
    const Comparison c = compare_suites(base, &cand, tol, args.bootstrap);
    // The outputs.
    const fs::path out = args.out_dir.empty() ? fs::path(args.candidate) / "compare" : fs::path(args.out_dir);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec) throw CompareError(out.string() + ": cannot create the output folder: " + ec.message());
    ReportCounts counts;
    const std::string html = report_html(c, counts);
    try {
      write_file_atomically((out / "report.html").string(), html);
      write_file_atomically((out / "compare.json").string(), comparison_json(c, counts_json(counts)));
      write_file_atomically((out / "summary.md").string(), comparison_markdown(c));
    } catch (const OutputError& e) {
      throw CompareError(e.what());
    }
    if (args.video) {
      // One side-by-side video per scenario's plotted run in both suites.
      for (const ScenarioComparison& s : c.scenarios) {
        if (!s.base || !s.cand || !s.base->plot_seed || !s.cand->plot_seed) continue;
        const auto run_dir = [&s](const LoadedSuite& L, uint64_t seed) {
          return (L.report.seeds > 0 ? fs::path(L.dir) / s.name / ("seed-" + std::to_string(seed))
                                     : fs::path(L.dir) / s.name)
              .string();
        };
        const fs::path left = fs::path(run_dir(base, *s.base->plot_seed)) / "video.mp4";
        const fs::path right = fs::path(run_dir(cand, *s.cand->plot_seed)) / "video.mp4";
        for (const fs::path& v : {left, right})
          if (!fs::exists(v))
            throw CompareError(v.string() + ": not found (--video needs both suites run with --video)");
        try {
          write_side_by_side(left.string(), right.string(), (out / (s.name + ".mp4")).string(), "baseline",
                             "candidate");
        } catch (const std::exception& e) {
          throw CompareError(e.what());
        }
      }
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!args.quiet) {
      print_comparison(c, stdout);
      std::printf("outputs in %s/ (report.html, compare.json, summary.md); %.2f s\n", out.string().c_str(), wall_s);
    }
    return c.exit_code() == 0 ? kExitOk : kExitFailed;
  } catch (const CompareError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
}

}  // namespace hyperdog::sim
