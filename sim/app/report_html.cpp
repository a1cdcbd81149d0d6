// report.html: inline CSS, SVG and a few lines of JS; nothing loaded from elsewhere.

#include "sim/app/report_html.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <sstream>

#include "sim/run/output_file.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kW = 420.0, kH = 150.0;                                   // plot size [px]
constexpr double kLeft = 52.0, kRight = 8.0, kTop = 20.0, kBottom = 22.0;  // margins [px]
constexpr char kBaseColor[] = "#1f5fbf";
constexpr char kCandColor[] = "#d8432b";

std::string esc(const std::string& s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += ch;
    }
  }
  return o;
}

std::string num(double v, int digits = 4) {
  if (!std::isfinite(v)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// One plotted line: time and value.
struct Series {
  const std::vector<double>* t = nullptr;
  const std::vector<double>* v = nullptr;
  bool ok() const { return t && v && !v->empty() && v->size() == t->size(); }
};

// The indices kept: per time bucket its first, minimum and maximum sample, in time order.
std::vector<size_t> thin(const std::vector<double>& v) {
  std::vector<size_t> keep;
  const size_t n = v.size();
  if (n <= 3 * static_cast<size_t>(kPlotBuckets)) {
    for (size_t i = 0; i < n; ++i) keep.push_back(i);
    return keep;
  }
  for (int b = 0; b < kPlotBuckets; ++b) {
    const size_t i0 = n * static_cast<size_t>(b) / kPlotBuckets, i1 = n * static_cast<size_t>(b + 1) / kPlotBuckets;
    size_t lo = i0, hi = i0;
    for (size_t i = i0; i < i1; ++i) {
      if (v[i] < v[lo]) lo = i;
      if (v[i] > v[hi]) hi = i;
    }
    keep.push_back(i0);
    if (std::min(lo, hi) != i0) keep.push_back(std::min(lo, hi));
    if (std::max(lo, hi) != std::min(lo, hi)) keep.push_back(std::max(lo, hi));
  }
  return keep;
}

struct Frame {
  double t0 = 0, t1 = 1, y0 = 0, y1 = 1;
  double x(double t) const { return kLeft + (t - t0) / (t1 - t0) * (kW - kLeft - kRight); }
  double y(double v) const { return kH - kBottom - (v - y0) / (y1 - y0) * (kH - kTop - kBottom); }
};

std::string svg_open(const std::string& title, const std::string& unit) {
  return "<svg width=\"" + px(kW) + "\" height=\"" + px(kH) + "\" viewBox=\"0 0 " + px(kW) + " " + px(kH) +
         "\"><text x=\"" + px(kLeft) + "\" y=\"13\" class=\"t\">" + esc(title) +
         (unit.empty() ? "" : " [" + esc(unit) + "]") + "</text>";
}

std::string axes(const Frame& f) {
  std::string s =
      "<path class=\"ax\" d=\"M" + px(kLeft) + " " + px(kTop) + "V" + px(kH - kBottom) + "H" + px(kW - kRight) + "\"/>";
  s += "<text x=\"" + px(kLeft - 4) + "\" y=\"" + px(kTop + 8) + "\" class=\"l\">" + num(f.y1, 3) + "</text>";
  s += "<text x=\"" + px(kLeft - 4) + "\" y=\"" + px(kH - kBottom) + "\" class=\"l\">" + num(f.y0, 3) + "</text>";
  s += "<text x=\"" + px(kLeft) + "\" y=\"" + px(kH - 6) + "\" class=\"b\">" + num(f.t0, 3) + " s</text>";
  s += "<text x=\"" + px(kW - kRight) + "\" y=\"" + px(kH - 6) + "\" class=\"e\">" + num(f.t1, 3) + " s</text>";
  return s;
}

void widen(Frame& f) {
  if (!(f.t1 > f.t0)) f.t1 = f.t0 + 1.0;
  if (!(f.y1 > f.y0)) {
    const double m = std::max(std::fabs(f.y0) * 0.05, 1e-6);
    f.y0 -= m;
    f.y1 += m;
  }
}

// A line plot of the baseline and the candidate over time.
std::string line_plot(const std::string& title, const std::string& unit, Series a, Series b) {
  std::string s = svg_open(title, unit);
  Frame f{HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
  for (const Series& x : {a, b}) {
    if (!x.ok()) continue;
    f.t0 = std::min(f.t0, x.t->front());
    f.t1 = std::max(f.t1, x.t->back());
    for (double v : *x.v)
      if (std::isfinite(v)) {
        f.y0 = std::min(f.y0, v);
        f.y1 = std::max(f.y1, v);
      }
  }
  if (!(a.ok() || b.ok()) || !std::isfinite(f.y0)) {
    return s + "<text x=\"" + px(kW / 2) + "\" y=\"" + px(kH / 2) +
           "\" class=\"m\">no such telemetry column</text></svg>";
  }
  widen(f);
  s += axes(f);
  for (int k = 0; k < 2; ++k) {
    const Series& x = k == 0 ? a : b;
    if (!x.ok()) continue;
    std::string d;
    bool pen = false;
    for (size_t i : thin(*x.v)) {
      const double v = (*x.v)[i];
      if (!std::isfinite(v)) {
        pen = false;
        continue;
      }
      d.append(pen ? "L" : "M").append(px(f.x((*x.t)[i]))).append(" ").append(px(f.y(v)));
      pen = true;
    }
    s += "<path class=\"" + std::string(k == 0 ? "base" : "cand") + "\" d=\"" + d + "\"/>";
  }
  return s + "</svg>";
}

// The stance slip of every completed stance phase (a square per phase), else the per-run
// mean stance slip of summary.json as two bars.
std::string slip_plot(const RunTrace* a, const RunTrace* b, double mean_a_m, double mean_b_m) {
  const bool points = (a && !a->slips.empty()) || (b && !b->slips.empty());
  if (!points) {
    std::string s = svg_open("mean stance slip per run (summary.json)", "mm");
    const double top =
        std::max({std::isfinite(mean_a_m) ? mean_a_m : 0.0, std::isfinite(mean_b_m) ? mean_b_m : 0.0, 1e-9});
    Frame f{0, 2, 0, top * 1000.0};
    s += axes(f);
    for (int k = 0; k < 2; ++k) {
      const double m = k == 0 ? mean_a_m : mean_b_m;
      if (!std::isfinite(m)) continue;
      const double x0 = f.x(k + 0.25), x1 = f.x(k + 0.75), y = f.y(m * 1000.0);
      s += "<path class=\"" + std::string(k == 0 ? "fb" : "fc") + "\" d=\"M" + px(x0) + " " + px(kH - kBottom) + "V" +
           px(y) + "H" + px(x1) + "V" + px(kH - kBottom) + "Z\"/>";
    }
    return s + "</svg>";
  }
  std::string s = svg_open("stance slip per step (liftoff time)", "mm");
  Frame f{HUGE_VAL, -HUGE_VAL, 0.0, 0.0};
  for (const RunTrace* t : {a, b}) {
    if (!t || t->t_s.empty()) continue;
    f.t0 = std::min(f.t0, t->t_s.front());
    f.t1 = std::max(f.t1, t->t_s.back());
    for (const PawSlip& p : t->slips) f.y1 = std::max(f.y1, p.slip_m * 1000.0);
  }
  widen(f);
  s += axes(f);
  for (int k = 0; k < 2; ++k) {
    const RunTrace* t = k == 0 ? a : b;
    if (!t) continue;
    std::string d;
    for (const PawSlip& p : t->slips)
      d.append("M")
          .append(px(f.x(p.t_s) - 1.5))
          .append(" ")
          .append(px(f.y(p.slip_m * 1000.0) - 1.5))
          .append("h3v3h-3z");
    if (!d.empty()) s += "<path class=\"" + std::string(k == 0 ? "fb" : "fc") + "\" d=\"" + d + "\"/>";
  }
  return s + "</svg>";
}

// Each paw's contact over time: the baseline in the upper half of its row, the candidate in
// the lower.
std::string contact_plot(const RunTrace* a, const RunTrace* b) {
  std::string s = svg_open("paw contact (upper: baseline, lower: candidate)", "");
  std::vector<std::string> paws = a ? a->paws : b ? b->paws : std::vector<std::string>{};
  Frame f{HUGE_VAL, -HUGE_VAL, 0.0, static_cast<double>(std::max<size_t>(paws.size(), 1))};
  for (const RunTrace* t : {a, b}) {
    if (!t || t->t_s.empty()) continue;
    f.t0 = std::min(f.t0, t->t_s.front());
    f.t1 = std::max(f.t1, t->t_s.back());
  }
  if (paws.empty() || !std::isfinite(f.t0))
    return s + "<text x=\"" + px(kW / 2) + "\" y=\"" + px(kH / 2) + "\" class=\"m\">no contact links</text></svg>";
  widen(f);
  s += "<text x=\"" + px(kLeft) + "\" y=\"" + px(kH - 6) + "\" class=\"b\">" + num(f.t0, 3) + " s</text><text x=\"" +
       px(kW - kRight) + "\" y=\"" + px(kH - 6) + "\" class=\"e\">" + num(f.t1, 3) + " s</text>";
  const double row_h = (kH - kTop - kBottom) / static_cast<double>(paws.size());
  for (size_t p = 0; p < paws.size(); ++p) {
    const double y = kTop + row_h * static_cast<double>(p);
    std::string label = paws[p];
    if (const size_t u = label.find('_'); u != std::string::npos) label = label.substr(0, u);
    s += "<text x=\"" + px(kLeft - 4) + "\" y=\"" + px(y + row_h * 0.65) + "\" class=\"l\">" + esc(label) + "</text>";
    for (int k = 0; k < 2; ++k) {
      const RunTrace* t = k == 0 ? a : b;
      if (!t || p >= t->contact.size()) continue;
      const std::vector<bool>& c = t->contact[p];
      std::string d;
      const double y0 = y + (k == 0 ? 1.0 : row_h / 2), h = row_h / 2 - 1.0;
      for (size_t i = 0; i < c.size();) {
        if (!c[i]) {
          ++i;
          continue;
        }
        size_t j = i;
        while (j < c.size() && c[j]) ++j;
        const double x0 = f.x(t->t_s[i]), x1 = f.x(t->t_s[j - 1 < t->t_s.size() ? j - 1 : i]);
        const double w = std::max(x1 - x0, 0.5);
        d.append("M").append(px(x0)).append(" ").append(px(y0)).append("h").append(px(w));
        d.append("v").append(px(h)).append("h").append(px(-w)).append("z");
        i = j;
      }
      s += "<path class=\"" + std::string(k == 0 ? "fb" : "fc") + "\" d=\"" + d + "\"/>";
    }
  }
  return s + "</svg>";
}

const char* status_class(ScenarioStatus s) {
  switch (s) {
    case ScenarioStatus::kNewlyFailing:
      return "nf";
    case ScenarioStatus::kWorse:
      return "wo";
    case ScenarioStatus::kBetter:
      return "be";
    case ScenarioStatus::kChanged:
      return "ch";
    default:
      return "sa";
  }
}

const char* verdict_class(Verdict v) {
  switch (v) {
    case Verdict::kWorse:
      return "wo";
    case Verdict::kBetter:
      return "be";
    case Verdict::kChanged:
      return "ch";
    default:
      return "sa";
  }
}

std::string anchor(const std::string& name) {
  std::string a = "s-";
  for (char ch : name) a += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
  return a;
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

constexpr char kStyle[] = R"(<style>
body{font:14px/1.4 sans-serif;margin:1.2em;color:#222}
table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #ccc;padding:2px 6px;text-align:left}
th{background:#eee}.nf{background:#f7b6b0}.wo{background:#fbdad5}.be{background:#d5f1d5}.ch{background:#fff3c4}
.plots{display:flex;flex-wrap:wrap;gap:6px}svg{border:1px solid #ddd;background:#fff}
svg .t{font-size:11px;font-weight:bold}svg .l{font-size:9px;text-anchor:end}svg .b{font-size:9px}
svg .e{font-size:9px;text-anchor:end}svg .m{font-size:11px;text-anchor:middle;fill:#888}
svg .ax{fill:none;stroke:#999;stroke-width:1}svg .base{fill:none;stroke:#1f5fbf;stroke-width:1.3}
svg .cand{fill:none;stroke:#d8432b;stroke-width:1.3;stroke-dasharray:4 2}svg .fb{fill:#1f5fbf;opacity:.75}
svg .fc{fill:#d8432b;opacity:.75}.key span{display:inline-block;width:2em;height:.6em;margin:0 .3em}
code{background:#f4f4f4;padding:0 3px}
</style>)";

constexpr char kScript[] = R"(<script>
(function () {
  window.addEventListener("error", function (e) { console.error("hyperdog-report-error " + e.message); });
  document.addEventListener("DOMContentLoaded", function () {
    var counts = {
      svg: document.querySelectorAll("svg").length,
      paths: document.querySelectorAll("svg path").length,
      rows: document.querySelectorAll("#summary tbody tr").length
    };
    document.body.setAttribute("data-report-counts", JSON.stringify(counts));
    console.log("hyperdog-report " + JSON.stringify(counts));
    var only = document.getElementById("only-changes");
    if (only) only.addEventListener("change", function () {
      document.querySelectorAll("#summary tbody tr.sa").forEach(function (r) { r.hidden = only.checked; });
    });
  });
})();
</script>)";

}  // namespace

std::string counts_json(const ReportCounts& c) {
  return "{\"svg\": " + std::to_string(c.svg) + ", \"paths\": " + std::to_string(c.paths) +
         ", \"rows\": " + std::to_string(c.rows) + "}";
}

std::string report_html(const Comparison& c, ReportCounts& counts) {
  const bool two = c.cand != nullptr;
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>HyperDog "
    << (two ? "compare" : "suite report") << "</title>" << kStyle << kScript << "</head><body>\n";
  h << "<h1>HyperDog " << (two ? "compare" : "suite report") << "</h1>\n";
  // Provenance of both runs.
  h << "<table id=\"provenance\"><tr><th></th><th>baseline</th>" << (two ? "<th>candidate</th>" : "") << "</tr>";
  const auto cell = [&](const LoadedSuite* s, const std::string& key) -> std::string {
    if (!s) return "";
    for (const auto& [k, v] : s->provenance)
      if (k == key) return esc(v);
    return "-";
  };
  std::vector<std::string> keys;
  for (const LoadedSuite* s : {c.base, c.cand})
    if (s)
      for (const auto& kv : s->provenance)
        if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  const auto row = [&](const std::string& label, const std::function<std::string(const LoadedSuite*)>& f) {
    h << "<tr><th>" << esc(label) << "</th><td>" << f(c.base) << "</td>" << (two ? "<td>" + f(c.cand) + "</td>" : "")
      << "</tr>";
  };
  row("folder", [](const LoadedSuite* s) { return "<code>" + esc(s->dir) + "</code>"; });
  row("runs", [](const LoadedSuite* s) {
    return std::to_string(s->report.rows.size()) +
           (s->report.seeds > 0
                ? " (seeds " + std::to_string(s->report.seed_base) + ".." +
                      std::to_string(s->report.seed_base + static_cast<uint64_t>(s->report.seeds) - 1) + ")"
                : "");
  });
  if (keys.empty()) row("provenance", [](const LoadedSuite*) { return std::string("not recorded"); });
  for (const std::string& k : keys) row(k, [&](const LoadedSuite* s) { return cell(s, k); });
  h << "</table>\n";
  // The summary table.
  if (two) {
    h << "<p>" << c.scenarios.size() << " scenarios: <b>" << c.count(ScenarioStatus::kNewlyFailing)
      << "</b> newly failing, <b>" << c.count(ScenarioStatus::kWorse) << "</b> worse, <b>"
      << c.count(ScenarioStatus::kBetter) << "</b> better, " << c.count(ScenarioStatus::kChanged) << " changed, "
      << c.count(ScenarioStatus::kSame) << " same within noise. Bootstrap of the mean difference (candidate - "
      << "baseline), " << c.resamples << " resamples, 95 % interval, paired by seed where both ran it. "
      << "<label><input type=\"checkbox\" id=\"only-changes\"> only changes</label></p>\n";
    h << "<p class=\"key\"><span style=\"background:" << kBaseColor
      << "\"></span>baseline <span style=\"background:" << kCandColor << "\"></span>candidate (dashed)</p>\n";
  }
  h << "<table id=\"summary\"><thead><tr><th>scenario</th>" << (two ? "<th>status</th>" : "")
    << "<th>baseline pass</th>"
    << (two ? "<th>candidate pass</th><th>worse</th><th>better</th><th>outcome changes</th>" : "")
    << "</tr></thead><tbody>\n";
  for (const ScenarioComparison& s : c.scenarios) {
    int worse = 0, better = 0;
    for (const MetricComparison& m : s.metrics) {
      worse += m.verdict == Verdict::kWorse;
      better += m.verdict == Verdict::kBetter;
    }
    const auto pass = [](const ScenarioRuns* r) {
      return r ? std::to_string(r->passed()) + "/" + std::to_string(r->rows.size()) : std::string("-");
    };
    std::string changes;
    for (const std::string& o : s.outcome_changes) changes += (changes.empty() ? "" : "; ") + o;
    h << "<tr class=\"" << (two ? status_class(s.status) : "sa") << "\"><td><a href=\"#" << anchor(s.name) << "\">"
      << esc(s.name) << "</a></td>";
    if (two) h << "<td>" << to_string(s.status) << "</td>";
    h << "<td>" << pass(s.base) << "</td>";
    if (two)
      h << "<td>" << pass(s.cand) << "</td><td>" << worse << "</td><td>" << better << "</td><td>" << esc(changes)
        << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody></table>\n";
  // Per scenario: the metrics and the plots.
  for (const ScenarioComparison& s : c.scenarios) {
    h << "<h2 id=\"" << anchor(s.name) << "\">" << esc(s.name)
      << (two ? " &mdash; " + std::string(to_string(s.status)) : "") << "</h2>\n";
    h << "<table><tr><th>metric</th><th>what</th><th>better</th><th>baseline mean</th>"
      << (two ? "<th>candidate mean</th><th>diff</th><th>95 % CI</th><th>tolerance</th><th>runs</th><th>verdict</th>"
              : "<th>runs</th>")
      << "</tr>\n";
    for (const MetricComparison& m : s.metrics) {
      const std::string unit = m.unit.empty() ? std::string() : std::string(" ").append(esc(m.unit));
      std::string better = to_string(m.rule.direction);
      if (m.rule.direction == Direction::kTarget) better.append(" ").append(num(m.rule.target));
      h << "<tr class=\"" << (two ? verdict_class(m.verdict) : "sa") << "\"><td><code>" << esc(m.key)
        << "</code></td><td>" << esc(m.metric) << "</td><td>" << better << "</td><td>" << num(m.raw.base_mean) << unit
        << "</td>";
      const bool both = m.raw.n_base > 0 && m.raw.n_cand > 0;
      if (two) {
        h << "<td>" << (m.raw.n_cand > 0 ? num(m.raw.cand_mean) + unit : "-") << "</td><td>"
          << (both ? num(m.raw.diff, 3) : "-") << "</td><td>"
          << (both ? std::string("[").append(num(m.raw.lo, 3)).append(", ").append(num(m.raw.hi, 3)).append("]") : "-")
          << "</td><td>" << num(m.tolerance, 3) << "</td><td>"
          << (both ? (m.raw.paired ? "paired n=" + std::to_string(m.raw.n_pairs)
                                   : "unpaired " + std::to_string(m.raw.n_base) + "/" + std::to_string(m.raw.n_cand))
                   : std::to_string(m.raw.n_base) + "/" + std::to_string(m.raw.n_cand))
          << "</td><td>" << to_string(m.verdict) << "</td>";
      } else {
        h << "<td>" << m.raw.n_base << "</td>";
      }
      h << "</tr>\n";
    }
    h << "</table>\n";
    const RunTrace* a = s.base ? s.base->trace.get() : nullptr;
    const RunTrace* b = s.cand ? s.cand->trace.get() : nullptr;
    if (!a && !b) {
      std::string why = s.base && !s.base->trace_note.empty() ? s.base->trace_note : "no completed run with telemetry";
      h << "<p>No plots: " << esc(why) << ".</p>\n";
      continue;
    }
    // Which run is plotted.
    h << "<p>Plotted: ";
    if (two && s.base && s.cand && s.base->plot_seed && s.cand->plot_seed && *s.base->plot_seed == *s.cand->plot_seed)
      h << "seed " << *s.base->plot_seed << (s.base->rows.size() > 1 ? ", the first seed both suites ran" : "");
    else {
      if (s.base && s.base->plot_seed) h << "baseline seed " << *s.base->plot_seed;
      if (s.cand && s.cand->plot_seed)
        h << (s.base && s.base->plot_seed ? ", " : "") << "candidate seed " << *s.cand->plot_seed;
      if (two) h << " (no seed in common)";
    }
    h << ".</p>\n<div class=\"plots\">\n";
    const auto ser = [](const RunTrace* t, const std::vector<double> RunTrace::*v) {
      return t ? Series{&t->t_s, &(t->*v)} : Series{};
    };
    h << line_plot("base forward speed", "m/s", ser(a, &RunTrace::forward_speed_mps),
                   ser(b, &RunTrace::forward_speed_mps))
      << "\n";
    h << line_plot("base height", "m", ser(a, &RunTrace::height_m), ser(b, &RunTrace::height_m)) << "\n";
    h << line_plot("roll", "deg", ser(a, &RunTrace::roll_deg), ser(b, &RunTrace::roll_deg)) << "\n";
    h << line_plot("pitch", "deg", ser(a, &RunTrace::pitch_deg), ser(b, &RunTrace::pitch_deg)) << "\n";
    h << line_plot("yaw", "deg", ser(a, &RunTrace::yaw_deg), ser(b, &RunTrace::yaw_deg)) << "\n";
    h << slip_plot(a, b, s.base ? s.base->mean_stance_slip_m : std::nan(""),
                   s.cand ? s.cand->mean_stance_slip_m : std::nan(""))
      << "\n";
    h << line_plot("servo current, sum of all servos", "A", ser(a, &RunTrace::servo_current_A),
                   ser(b, &RunTrace::servo_current_A))
      << "\n";
    h << line_plot("battery power", "W", ser(a, &RunTrace::battery_power_W), ser(b, &RunTrace::battery_power_W))
      << "\n";
    h << contact_plot(a, b) << "\n</div>\n";
  }
  h << "</body></html>\n";
  std::string page = h.str();
  counts.svg = count_of(page, "<svg ");
  counts.paths = count_of(page, "<path ");
  counts.rows = static_cast<int>(c.scenarios.size());
  return page;
}

std::string write_suite_report_html(const std::string& out_dir) {
  try {
    const LoadedSuite suite = load_suite(out_dir);
    const Comparison c = compare_suites(suite, nullptr, default_tolerances(), 1);
    ReportCounts counts;
    write_file_atomically((std::filesystem::path(out_dir) / "report.html").string(), report_html(c, counts));
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace hyperdog::sim
