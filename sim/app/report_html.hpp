#pragma once
// report.html of `hyperdog compare` and `hyperdog suite`: one self-contained page (inline CSS,
// inline SVG plots, a few lines of inline JS; no network, no external file): both runs'
// provenance, the summary table with the regressions highlighted, and per scenario the
// metrics and the plots of the baseline and the candidate overlaid.

#include <string>

#include "sim/app/compare.hpp"

namespace hyperdog::sim {

/// What the page holds, as its own script counts it in the browser (`console.log`
/// "hyperdog-report {...}" and the body's data-report-counts attribute).
struct ReportCounts {
  int svg = 0;    // <svg> elements: kPlotsPerScenario per scenario with telemetry
  int paths = 0;  // <path> elements inside them
  int rows = 0;   // rows of the summary table: one per scenario
};

/// Plots per scenario with telemetry: forward speed, height, roll, pitch, yaw, stance slip,
/// servo current, battery power, paw contacts.
constexpr int kPlotsPerScenario = 9;

/// Points per plotted series at most: the samples are thinned to the minimum and maximum of
/// each of kPlotBuckets time buckets.
constexpr int kPlotBuckets = 240;

/// The page (a null c.cand: the baseline suite alone) and its counts.
std::string report_html(const Comparison& c, ReportCounts& counts);

/// `{"svg": N, "paths": M, "rows": K}`.
std::string counts_json(const ReportCounts& counts);

/// `hyperdog suite`'s report: OUT/report.html of the suite in `out_dir` (read back from its
/// suite.json and runs). Returns "" or the reason it could not be written.
std::string write_suite_report_html(const std::string& out_dir);

}  // namespace hyperdog::sim
