// JUnit XML, as CI servers (Jenkins, GitLab, GitHub test reporters) read it.

#include "sim/app/junit.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <utility>
#include <vector>

#include "sim/run/output_file.hpp"

namespace hyperdog::sim {
namespace {

// Length of the valid UTF-8 sequence at s[i], or 0 if it is not one.
size_t utf8_length(const std::string& s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = b(i);
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // no overlong forms
    if (c == 0xED) hi = 0x9F;  // no surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;  // at most U+10FFFF
  } else
    return 0;
  if (i + n > s.size() || b(i + 1) < lo || b(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (b(i + k) < 0x80 || b(i + k) > 0xBF) return 0;
  return n;
}

std::string seconds(double t_s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", t_s);
  return buf;
}

// A metric value: the shortest text that reads back the same double, "nan" for none.
std::string value_text(double v) {
  if (!std::isfinite(v)) return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// <property name=".." value=".."/> lines at `indent`.
void properties(std::ostringstream& out, const std::string& indent,
                const std::vector<std::pair<std::string, std::string>>& props) {
  out << indent << "<properties>\n";
  for (const auto& [name, value] : props)
    out << indent << "  <property name=\"" << xml_escape(name, true) << "\" value=\"" << xml_escape(value, true)
        << "\"/>\n";
  out << indent << "</properties>\n";
}

}  // namespace

std::string xml_escape(const std::string& text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x80) {
      const size_t n = utf8_length(text, i);
      if (n == 0) {
        out += '?';
        ++i;
      } else {
        out.append(text, i, n);
        i += n;
      }
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      case '\n':
        out += attribute ? "&#10;" : "\n";
        break;
      case '\t':
        out += attribute ? "&#9;" : "\t";
        break;
      case '\r':
        out += "&#13;";
        break;
      default:
        out += c < 0x20 ? '?' : static_cast<char>(c);
    }
    ++i;
  }
  return out;
}

void write_junit(const SuiteReport& r, const std::string& path) {
  std::ostringstream out;
  const SuiteTotals t = totals(r);
  // A diverged or interrupted scenario is an <error>, one not run <skipped>.
  const std::string counts = "tests=\"" + std::to_string(r.rows.size()) + "\" failures=\"" + std::to_string(t.failed) +
                             "\" errors=\"" + std::to_string(t.errors + t.diverged + t.interrupted) + "\"";
  const auto a = [](const std::string& s) { return xml_escape(s, true); };
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out << "<testsuites name=\"hyperdog\" " << counts << " time=\"" << seconds(r.wall_time_s) << "\">\n";
  out << "  <testsuite name=\"hyperdog\" " << counts << " skipped=\"" << t.not_run + t.skipped << "\" time=\""
      << seconds(r.wall_time_s) << "\">\n";
  // The suite's provenance: the build and the drive.
  const SuiteProvenance& pv = r.provenance;
  properties(out, "    ",
             {{"git_commit", pv.git_commit},
              {"git_tree", pv.git_tree},
              {"drive", pv.firmware ? "firmware" : "controller"},
              {"firmware_sha256", pv.firmware ? pv.firmware_sha256 : ""}});
  for (const SuiteRow& row : r.rows) {
    out << "    <testcase classname=\"hyperdog.scenarios\" name=\"" << a(run_name(r, row)) << "\" file=\""
        << a(row.file) << "\" time=\"" << seconds(row.wall_time_s) << "\">\n";
    // What differs per run: seed, model, drive, protection events; every expectation's value and verdict.
    std::vector<std::pair<std::string, std::string>> props = {{"seed", row.seed ? std::to_string(*row.seed) : ""},
                                                              {"drive", row.drive},
                                                              {"model", row.model},
                                                              {"model_sha256", row.model_sha256},
                                                              {"events", std::to_string(row.events)}};
    if (!row.first_event.empty()) props.push_back({"first_event", row.first_event});
    if (!row.params_sha256.empty()) {
      props.push_back({"params_sha256", row.params_sha256});
      props.push_back({"params_overrides", row.params_overrides});
    }
    for (const MetricValue& m : row.metrics) {
      props.push_back({"expectation." + m.name + ".metric", m.metric});
      props.push_back({"expectation." + m.name + ".value", value_text(m.value)});
      props.push_back({"expectation." + m.name + ".unit", m.unit});
      props.push_back({"expectation." + m.name + ".passed", m.passed ? "true" : "false"});
    }
    properties(out, "      ", props);
    if (row.outcome == Outcome::kPass) {
      out << "    </testcase>\n";
      continue;
    }
    if (row.outcome == Outcome::kFail) {
      // The message lists every failed expectation; the body has one per line.
      std::string message, body;
      for (const FailedExpectation& f : row.failures) {
        message += (message.empty() ? "" : "; ") + f.name + ": " + f.reason;
        body += f.name + ": " + f.reason + "\n";
      }
      if (row.failures.empty()) message = body = "an expectation failed";
      out << "      <failure type=\"expectation\" message=\"" << a(message) << "\">" << xml_escape(body, false)
          << "</failure>\n";
    } else if (row.outcome == Outcome::kNotRun || row.outcome == Outcome::kSkipped) {
      out << "      <skipped message=\"" << a(row.error) << "\"/>\n";
    } else {
      const char* type = row.outcome == Outcome::kDiverged      ? "diverged"
                         : row.outcome == Outcome::kInterrupted ? "interrupted"
                         : row.signal != 0                      ? "crash"
                         : row.exit_code == -1                  ? "bad_scenario"
                                                                : "run_error";
      out << "      <error type=\"" << type << "\" message=\"" << a(row.error) << "\">"
          << xml_escape(row.log_tail.empty() ? row.error : row.log_tail, false) << "</error>\n";
    }
    out << "    </testcase>\n";
  }
  out << "  </testsuite>\n</testsuites>\n";
  // Written whole to PATH.partial, then renamed: a JUnit file is always complete.
  try {
    write_file_atomically(path, out.str());
  } catch (const OutputError& e) {
    throw SuiteError(e.what());
  }
}

}  // namespace hyperdog::sim
