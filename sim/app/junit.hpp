#pragma once
// JUnit XML of a suite report: one <testcase> per scenario, <failure> with each failed
// expectation's reason, <error> for a bad scenario, a run error, a crash, a diverged or an
// interrupted run (type="diverged", "interrupted"), <skipped> for one the suite never started.

#include <string>

#include "sim/app/suite_report.hpp"

namespace hyperdog::sim {

/// Text escaped for XML 1.0 element content (attribute = false) or a double-quoted attribute
/// value (attribute = true: line breaks and tabs kept as character references). Characters
/// XML cannot hold (control characters, invalid UTF-8) become '?'.
std::string xml_escape(const std::string& text, bool attribute);

/// Writes <testsuites><testsuite name="hyperdog" ...> with the report's rows in index
/// order. Throws SuiteError if the file cannot be written.
void write_junit(const SuiteReport& report, const std::string& path);

}  // namespace hyperdog::sim
