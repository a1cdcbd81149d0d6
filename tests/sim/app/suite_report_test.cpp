// Tests of sim/app/suite_report: suite.json written and read back equal (strings with control
// characters, quotes and backslashes too, also through Python's json module), and strict
// reading: a missing or wrongly typed field is an error naming the file and the field.

#include "sim/app/suite_report.hpp"
#include "tests/common/test_files.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

namespace hyperdog::sim {
namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;

// Every control character JSON must escape, quotes, backslashes, a slash, UTF-8.
const std::string kNasty = std::string("line 1\nline 2\ttab\r\b\f\x01\x1f\x7f \"quoted\" back\\slash / ") +
                           "\xc3\xa9 \xe2\x82\xac " + std::string(1, '\0') + " end";

fs::path temp_dir(const std::string& tag) {
  return hyperdog::test::fresh_temp_dir("hyperdog_suite_report_test_" + tag);
}

SuiteReport report_with(const std::string& text) {
  SuiteReport r;
  r.shard_index = 2;
  r.shard_count = 3;
  r.selection_size = 7;
  r.jobs = 2;
  r.wall_time_s = 1.25;
  r.shards_merged = 0;
  r.longest_shard_wall_s = 0.0;
  SuiteRow pass;
  pass.index = 1;
  pass.name = "a" + text;
  pass.file = text + ".yaml";
  pass.outcome = Outcome::kPass;
  pass.exit_code = 0;
  pass.sim_time_s = 6.0;
  pass.wall_time_s = 0.3125;
  SuiteRow fail = pass;
  fail.index = 4;
  fail.outcome = Outcome::kFail;
  fail.exit_code = 1;
  fail.failures = {{text, text}, {"second", "moved 0.01 m < 1 m"}};
  SuiteRow error = pass;
  error.index = 6;
  error.outcome = Outcome::kError;
  error.exit_code = -1;
  error.signal = 11;
  error.sim_time_s = 0.0;
  error.error = text;
  error.log_tail = text + "\n" + text + "\n";
  // Provenance: the build, and per run the model, drive and protection events.
  r.provenance = {"0123456789abcdef0123456789abcdef01234567", "dirty", true, std::string(64, 'e')};
  pass.model = fail.model = text + ".urdf";
  pass.model_sha256 = fail.model_sha256 = std::string(64, 'c');
  pass.drive = fail.drive = "firmware";
  fail.events = 3;
  fail.first_event = "firmware latched " + text + " (servo 2) over-current at t = 1.230 s";
  fail.metrics = {{"walks", "distance", "m", 0.25, false}, {"level", "max_tilt", "deg", 1.5, true}};
  r.rows = {pass, fail, error};
  return r;
}

void expect_equal(const SuiteReport& a, const SuiteReport& b) {
  EXPECT_EQ(a.shard_index, b.shard_index);
  EXPECT_EQ(a.shard_count, b.shard_count);
  EXPECT_EQ(a.selection_size, b.selection_size);
  EXPECT_EQ(a.jobs, b.jobs);
  EXPECT_EQ(a.wall_time_s, b.wall_time_s);
  EXPECT_EQ(a.shards_merged, b.shards_merged);
  EXPECT_EQ(a.longest_shard_wall_s, b.longest_shard_wall_s);
  EXPECT_EQ(a.seeds, b.seeds);
  EXPECT_EQ(a.seed_base, b.seed_base);
  EXPECT_EQ(a.provenance.git_commit, b.provenance.git_commit);
  EXPECT_EQ(a.provenance.git_tree, b.provenance.git_tree);
  EXPECT_EQ(a.provenance.firmware, b.provenance.firmware);
  EXPECT_EQ(a.provenance.firmware_sha256, b.provenance.firmware_sha256);
  ASSERT_EQ(a.rows.size(), b.rows.size());
  for (size_t i = 0; i < a.rows.size(); ++i) {
    SCOPED_TRACE("row " + std::to_string(i));
    const SuiteRow &x = a.rows[i], &y = b.rows[i];
    EXPECT_EQ(x.index, y.index);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.file, y.file);
    EXPECT_EQ(x.outcome, y.outcome);
    EXPECT_EQ(x.exit_code, y.exit_code);
    EXPECT_EQ(x.signal, y.signal);
    EXPECT_EQ(x.sim_time_s, y.sim_time_s);
    EXPECT_EQ(x.wall_time_s, y.wall_time_s);
    ASSERT_EQ(x.failures.size(), y.failures.size());
    for (size_t k = 0; k < x.failures.size(); ++k) {
      EXPECT_EQ(x.failures[k].name, y.failures[k].name);
      EXPECT_EQ(x.failures[k].reason, y.failures[k].reason);
    }
    EXPECT_EQ(x.error, y.error);
    EXPECT_EQ(x.log_tail, y.log_tail);
    EXPECT_EQ(x.seed, y.seed);
    EXPECT_EQ(x.model, y.model);
    EXPECT_EQ(x.model_sha256, y.model_sha256);
    EXPECT_EQ(x.drive, y.drive);
    EXPECT_EQ(x.events, y.events);
    EXPECT_EQ(x.first_event, y.first_event);
    ASSERT_EQ(x.metrics.size(), y.metrics.size());
    for (size_t k = 0; k < x.metrics.size(); ++k) {
      EXPECT_EQ(x.metrics[k].name, y.metrics[k].name);
      EXPECT_EQ(x.metrics[k].metric, y.metrics[k].metric);
      EXPECT_EQ(x.metrics[k].unit, y.metrics[k].unit);
      EXPECT_EQ(x.metrics[k].passed, y.metrics[k].passed);
      EXPECT_TRUE(x.metrics[k].value == y.metrics[k].value ||
                  (std::isnan(x.metrics[k].value) && std::isnan(y.metrics[k].value)));
    }
  }
}

TEST(SuiteJson, RoundTripsStringsWithControlCharacters) {
  const fs::path d = temp_dir("strings");
  const std::string path = (d / "suite.json").string();
  const SuiteReport r = report_with(kNasty);
  write_suite_json(r, path);
  expect_equal(read_suite_json(path), r);
  // Written again from what was read: the same bytes.
  write_suite_json(read_suite_json(path), (d / "again.json").string());
  EXPECT_EQ(read_file(d / "again.json"), read_file(path));
  // An independent parser: Python's json module reads it and writes it back as ASCII-only
  // JSON (\u escapes), which reads back to the same report.
  ASSERT_EQ(std::system("python3 -c pass >/dev/null 2>&1"), 0) << "no python3 (tools/install-deps.sh installs it)";
  const std::string cmd =
      "python3 -c 'import json,sys; json.dump(json.load(open(sys.argv[1])), open(sys.argv[2], \"w\"), "
      "ensure_ascii=True)' " +
      path + " " + (d / "python.json").string();
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "python3 could not parse " << path;
  expect_equal(read_suite_json((d / "python.json").string()), r);
}

TEST(SuiteJson, BytesThatAreNotUtf8BecomeReplacementCharacters) {
  const fs::path d = temp_dir("utf8");
  const std::string path = (d / "suite.json").string();
  SuiteReport r = report_with("x");
  r.rows[2].log_tail = "a crash wrote \xff\xfe here\n";
  write_suite_json(r, path);
  EXPECT_EQ(read_suite_json(path).rows[2].log_tail, "a crash wrote \xef\xbf\xbd\xef\xbf\xbd here\n");
}

TEST(SuiteJson, NumbersAndLayout) {
  const fs::path d = temp_dir("layout");
  const std::string path = (d / "suite.json").string();
  write_suite_json(report_with("x"), path);
  const std::string text = read_file(path);
  const std::string start =
      "{\n  \"format\": \"hyperdog-suite-3\",\n  \"shard\": {\n    \"index\": 2,\n    \"count\": 3\n"
      "  },\n  \"selection_size\": 7,\n  \"jobs\": 2,\n  \"shards_merged\": 0,\n"
      "  \"longest_shard_wall_s\": 0,\n  \"seeds\": null,\n  \"provenance\": {\n"
      "    \"git_commit\": \"0123456789abcdef0123456789abcdef01234567\",\n    \"git_tree\": \"dirty\",\n"
      "    \"drive\": \"firmware\",\n    \"firmware_sha256\": \"" +
      std::string(64, 'e') +
      "\"\n  },\n"
      "  \"results\": [\n    {\n      \"index\": 1,\n";
  EXPECT_EQ(text.substr(0, start.size()), start);
  for (const char* line :
       {"\"sim_time_s\": 6,", "\"wall_time_s\": 0.3125,", "\"failures\": [],", "\"exit_code\": -1,", "\"signal\": 11,",
        "\"result\": \"error\",",
        "  \"aggregate\": {\n    \"passed\": 1,\n    \"failed\": 1,\n    \"errors\": 1,\n    \"diverged\": 0,\n"
        "    \"interrupted\": 0,\n    \"not_run\": 0,\n    \"skipped\": 0,\n    \"sim_time_s\": 12,\n    "
        "\"wall_time_s\": 1.25,\n    "
        "\"realtime_factor\": 9.6\n  }\n}\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
}

// A report with a diverged, an interrupted and a not-run scenario besides a pass.
SuiteReport report_with_stops() {
  SuiteReport r = report_with("x");
  r.rows.resize(1);  // the pass
  SuiteRow diverged = r.rows[0];
  diverged.index = 2;
  diverged.name = "diverges";
  diverged.outcome = Outcome::kDiverged;
  diverged.exit_code = 3;
  diverged.sim_time_s = 1.001;
  diverged.error = "run diverged at t = 1.001 s (step 1001): base_speed_mps = 1000 m/s > 50 m/s";
  diverged.log_tail = "diverged: ...\n";
  SuiteRow interrupted = diverged;
  interrupted.index = 3;
  interrupted.name = "long";
  interrupted.outcome = Outcome::kInterrupted;
  interrupted.exit_code = 130;
  interrupted.error = "run interrupted at t = 2.500 s (step 2500) by signal 2 (Interrupt)";
  interrupted.log_tail = "";
  SuiteRow not_run = interrupted;
  not_run.index = 5;
  not_run.name = "later";
  not_run.outcome = Outcome::kNotRun;
  not_run.exit_code = -1;
  not_run.sim_time_s = 0.0;
  not_run.wall_time_s = 0.0;
  not_run.error = "not run: the suite was interrupted (Interrupt)";
  r.rows = {r.rows[0], diverged, interrupted, not_run};
  return r;
}

TEST(SuiteJson, DivergedInterruptedAndNotRunAreOutcomesOfTheirOwn) {
  const fs::path d = temp_dir("stops");
  const std::string path = (d / "suite.json").string();
  SuiteReport r = report_with_stops();
  write_suite_json(r, path);
  expect_equal(read_suite_json(path), r);
  const std::string text = read_file(path);
  for (const char* line : {"\"result\": \"diverged\",", "\"result\": \"interrupted\",", "\"result\": \"not_run\",",
                           "\"errors\": 0,\n    \"diverged\": 1,\n    \"interrupted\": 1,\n    \"not_run\": 1,"})
    EXPECT_NE(text.find(line), std::string::npos) << line << "\n" << text;
  const SuiteTotals t = totals(r);
  EXPECT_EQ(t.passed, 1);
  EXPECT_EQ(t.diverged, 1);
  EXPECT_EQ(t.interrupted, 1);
  EXPECT_EQ(t.not_run, 1);
  EXPECT_EQ(t.errors, 0);
  // Exit codes: an incomplete suite is 2, a diverged scenario alone 3.
  EXPECT_EQ(exit_code_of(r), 2);
  r.rows.resize(2);
  EXPECT_EQ(exit_code_of(r), 3);
  r.rows[1].outcome = Outcome::kFail;
  EXPECT_EQ(exit_code_of(r), 1);
}

TEST(SuiteTable, CountsAndLabelsEveryOutcome) {
  char* buf = nullptr;
  size_t size = 0;
  FILE* out = open_memstream(&buf, &size);
  ASSERT_NE(out, nullptr);
  print_table(report_with_stops(), out);
  std::fclose(out);
  const std::string table(buf, size);
  std::free(buf);
  for (const char* line :
       {"scenario  result      ", "diverges  DIVERGED         1.00      0.31          3.2  run diverged at t = 1.001 s",
        "long      INTERRUPTED      1.00      0.31          3.2  run interrupted at t = 2.500 s",
        "later     NOT RUN          0.00      0.00            -  not run: the suite was interrupted (Interrupt)",
        "1 passed, 0 failed, 0 errors, 1 diverged, 1 interrupted, 1 not run of 4; 8.00 s simulated"})
    EXPECT_NE(table.find(line), std::string::npos) << line << "\n" << table;
  // A suite with none of them prints the aggregate as before.
  char* buf2 = nullptr;
  out = open_memstream(&buf2, &size);
  print_table(report_with("x"), out);
  std::fclose(out);
  const std::string plain(buf2, size);
  std::free(buf2);
  EXPECT_NE(plain.find("1 passed, 1 failed, 1 error of 3; "), std::string::npos) << plain;
  EXPECT_NE(plain.find("scenario  result "), std::string::npos) << plain;
}

// The error of reading a suite.json whose first result's `key` is `value` (raw JSON text,
// or "" to drop the key).
std::string error_with(const std::string& key, const std::string& value) {
  const fs::path d = temp_dir("strict");
  const std::string path = (d / "suite.json").string();
  write_suite_json(report_with("x"), path);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_file(path));
  if (value.empty())
    j["results"][0].erase(key);
  else
    j["results"][0][key] = nlohmann::ordered_json::parse(value);
  std::ofstream(path, std::ios::trunc) << j.dump(2);
  try {
    read_suite_json(path);
  } catch (const SuiteError& e) {
    return e.what();
  }
  return "no error";
}

TEST(SuiteJson, StrictFieldsNameTheFileAndTheField) {
  const std::string file = (fs::temp_directory_path() / "hyperdog_suite_report_test_strict" / "suite.json").string();
  const std::string tail = " (not a suite.json written by `hyperdog suite`?)";
  EXPECT_EQ(error_with("name", ""), file + ": results[0].name: missing" + tail);
  EXPECT_EQ(error_with("name", "null"), file + ": results[0].name: missing" + tail);
  EXPECT_EQ(error_with("name", "5"), file + ": results[0].name: must be a string" + tail);
  EXPECT_EQ(error_with("index", "\"1\""), file + ": results[0].index: must be an integer" + tail);
  EXPECT_EQ(error_with("index", "1.5"), file + ": results[0].index: must be an integer" + tail);
  EXPECT_EQ(error_with("exit_code", "4294967296"), file + ": results[0].exit_code: must be an integer" + tail);
  EXPECT_EQ(error_with("sim_time_s", "true"), file + ": results[0].sim_time_s: must be a number" + tail);
  EXPECT_EQ(error_with("failures", "{}"), file + ": results[0].failures: must be an array" + tail);
  EXPECT_EQ(
      error_with("result", "\"passed\""),
      file + ": results[0].result: must be pass, fail, error, diverged, interrupted, not_run or skipped, not 'passed'" +
          tail);
  EXPECT_EQ(error_with("model_sha256", ""), file + ": results[0].model_sha256: missing" + tail);
  EXPECT_EQ(error_with("events", "\"3\""), file + ": results[0].events: must be an integer" + tail);
  EXPECT_EQ(error_with("index", "9"), file + ": results[0].index: out of the selection's range" + tail);
  // A whole number written as 2.0 or 2 reads as a double either way.
  EXPECT_EQ(error_with("sim_time_s", "2"), "no error");
  EXPECT_EQ(error_with("sim_time_s", "2.0"), "no error");
}

TEST(SuiteJson, MissingAndMalformedFiles) {
  const fs::path d = temp_dir("files");
  try {
    read_suite_json((d / "none.json").string());
    FAIL();
  } catch (const SuiteError& e) {
    EXPECT_EQ(std::string(e.what()), (d / "none.json").string() + ": not found (no suite.json: did that shard run?)");
  }
  std::ofstream(d / "bad.json") << "{\"format\": \"hyperdog-suite-2\", ";
  try {
    read_suite_json((d / "bad.json").string());
    FAIL();
  } catch (const SuiteError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((d / "bad.json").string() + ": malformed JSON: ", 0), 0u) << e.what();
  }
  std::ofstream(d / "array.json") << "[]";
  try {
    read_suite_json((d / "array.json").string());
    FAIL();
  } catch (const SuiteError& e) {
    EXPECT_EQ(std::string(e.what()),
              (d / "array.json").string() + ": must be an object (not a suite.json written by `hyperdog suite`?)");
  }
}

// A seed sweep's shard: seeds 7..9 of two scenarios, with their expectations' values.
SuiteReport sweep_report() {
  SuiteReport r = report_with("x");
  r.seeds = 3;
  r.seed_base = 7;
  r.selection_size = 6;
  r.shard_count = 1;
  r.shard_index = 1;
  r.rows.resize(1);
  r.rows[0].metrics = {{"walks", "distance", "m", 0.75}, {"level", "max_tilt", "deg", 2.5}};
  for (int k = 0; k < 3; ++k) {
    SuiteRow row = r.rows[0];
    row.index = k;
    row.name = "trot";
    row.seed = 7 + k;
    row.metrics[0].value = 0.75 + 0.25 * k;
    if (k == 1) {
      row.outcome = Outcome::kFail;
      row.exit_code = 1;
      row.failures = {{"level", "tilt 9 deg > 8 deg"}};
      row.metrics[1].value = std::numeric_limits<double>::quiet_NaN();  // none measured: null
    }
    r.rows.push_back(row);
  }
  SuiteRow bad = r.rows[0];
  bad.index = 3;
  bad.name = "broken";
  bad.outcome = Outcome::kError;
  bad.exit_code = -1;
  bad.seed = 7;
  bad.metrics.clear();
  bad.error = "broken.yaml:3: unknown key";
  r.rows.erase(r.rows.begin());
  r.rows.push_back(bad);
  return r;
}

TEST(SuiteJson, SweepRowsKeepTheirSeedsAndValuesAndEachScenarioItsStatistics) {
  const fs::path d = temp_dir("sweep");
  const std::string path = (d / "suite.json").string();
  const SuiteReport r = sweep_report();
  write_suite_json(r, path);
  expect_equal(read_suite_json(path), r);
  write_suite_json(read_suite_json(path), (d / "again.json").string());
  EXPECT_EQ(read_file(d / "again.json"), read_file(path));
  const nlohmann::json j = nlohmann::json::parse(read_file(path));
  EXPECT_EQ(j["seeds"], nlohmann::json::parse(R"({"count": 3, "base": 7})"));
  EXPECT_EQ(j["results"][1]["seed"], 8);
  EXPECT_TRUE(j["results"][1]["metrics"][1]["value"].is_null());
  ASSERT_EQ(j["scenarios"].size(), 2u);
  const nlohmann::json& trot = j["scenarios"][0];
  EXPECT_EQ(trot["name"], "trot");
  EXPECT_EQ(trot["runs"], 3);
  EXPECT_EQ(trot["passed"], 2);
  EXPECT_EQ(trot["failed"], 1);
  EXPECT_DOUBLE_EQ(trot["pass_rate"].get<double>(), 2.0 / 3.0);
  // distance 0.75, 1, 1.25: mean 1, sd 0.25, half width t(0.975, 2) 0.25 / sqrt(3) = 0.621034.
  const nlohmann::json& walks = trot["metrics"][0];
  EXPECT_EQ(walks["n"], 3);
  EXPECT_EQ(walks["mean"], 1);
  EXPECT_DOUBLE_EQ(walks["sd"].get<double>(), 0.25);
  EXPECT_NEAR(walks["ci95"][0].get<double>(), 1 - 0.621034, 1e-6);
  EXPECT_NEAR(walks["ci95"][1].get<double>(), 1 + 0.621034, 1e-6);
  // tilt measured twice, both 2.5: no spread.
  EXPECT_EQ(trot["metrics"][1]["n"], 2);
  EXPECT_EQ(trot["metrics"][1]["sd"], 0);
  const nlohmann::json& broken = j["scenarios"][1];
  EXPECT_EQ(broken["errors"], 1);
  EXPECT_EQ(broken["pass_rate"], 0);
  EXPECT_TRUE(broken["metrics"].empty());
  // The table: each run with its seed, then the scenarios' statistics.
  char* buf = nullptr;
  size_t size = 0;
  FILE* out = open_memstream(&buf, &size);
  print_table(r, out);
  std::fclose(out);
  const std::string table(buf, size);
  std::free(buf);
  for (const char* line : {"trot[seed=8]    FAIL ", "broken[seed=7]  ERROR", "per scenario, seeds 7..9",
                           "trot          3      2      0.67  -", "broken        1      0      0.00  1 error",
                           "  walks (distance [m]): n 3, mean 1, sd 0.25, 95 % CI [0.378966, 1.62103]",
                           "  level (max_tilt [deg]): n 2, mean 2.5, sd 0, 95 % CI [2.5, 2.5]"})
    EXPECT_NE(table.find(line), std::string::npos) << line << "\n" << table;
}

TEST(SuiteJson, AFileOfTheFormatBeforeSweepsStillReads) {
  const fs::path d = temp_dir("format1");
  const std::string path = (d / "suite.json").string();
  write_suite_json(report_with("x"), path);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_file(path));
  j["format"] = "hyperdog-suite-1";
  j.erase("seeds");
  j.erase("scenarios");
  for (auto& row : j["results"]) {
    row.erase("seed");
    row.erase("metrics");
  }
  std::ofstream(path, std::ios::trunc) << j.dump(2);
  const SuiteReport r = read_suite_json(path);
  EXPECT_EQ(r.seeds, 0);
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_FALSE(r.rows[0].seed);
  EXPECT_TRUE(r.rows[0].metrics.empty());
  // The same file labelled with the current format lacks its keys.
  j["format"] = "hyperdog-suite-2";
  std::ofstream(path, std::ios::trunc) << j.dump(2);
  try {
    read_suite_json(path);
    FAIL();
  } catch (const SuiteError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": seeds: missing (not a suite.json written by `hyperdog suite`?)");
  }
}

TEST(SuiteJson, AFileOfTheFormatBeforeProvenanceStillReads) {
  // hyperdog-suite-2: no provenance, no events, metrics without verdicts (taken from the failures).
  const fs::path d = temp_dir("format2");
  const std::string path = (d / "suite.json").string();
  write_suite_json(report_with("x"), path);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_file(path));
  j["format"] = "hyperdog-suite-2";
  j.erase("provenance");
  for (auto& row : j["results"]) {
    for (const char* k : {"model", "model_sha256", "drive", "events", "first_event"}) row.erase(k);
    for (auto& m : row["metrics"]) m.erase("passed");
  }
  j["results"][1]["failures"][0]["name"] = "walks";
  std::ofstream(path, std::ios::trunc) << j.dump(2);
  const SuiteReport r = read_suite_json(path);
  EXPECT_EQ(r.provenance.git_commit, "unknown");
  EXPECT_FALSE(r.provenance.firmware);
  EXPECT_EQ(r.rows[1].model_sha256, "");
  ASSERT_EQ(r.rows[1].metrics.size(), 2u);
  EXPECT_FALSE(r.rows[1].metrics[0].passed);  // "walks" is among the failures
  EXPECT_TRUE(r.rows[1].metrics[1].passed);
  // The same file labelled with the current format lacks its keys.
  j["format"] = "hyperdog-suite-3";
  std::ofstream(path, std::ios::trunc) << j.dump(2);
  try {
    read_suite_json(path);
    FAIL();
  } catch (const SuiteError& e) {
    EXPECT_EQ(std::string(e.what()), path + ": provenance: missing (not a suite.json written by `hyperdog suite`?)");
  }
}

TEST(SuiteTable, AFailingRunsReasonStartsWithItsFirstProtectionEvent) {
  const SuiteReport r = report_with("x");
  EXPECT_EQ(first_reason(r.rows[1]), "firmware latched x (servo 2) over-current at t = 1.230 s; x: x");
  SuiteRow no_event = r.rows[1];
  no_event.first_event.clear();
  EXPECT_EQ(first_reason(no_event), "x: x");
  SuiteRow pass = r.rows[0];
  pass.first_event = "controller entered the link-hold failsafe at t = 4.5 s";
  EXPECT_EQ(first_reason(pass), "");  // a passing run has no reason
  // Skipped is an outcome of its own: counted, labelled, not an error.
  SuiteReport s = r;
  s.rows[2].outcome = Outcome::kSkipped;
  s.rows[2].error = "skipped: the firmware runs only the controller drive";
  EXPECT_EQ(totals(s).skipped, 1);
  EXPECT_EQ(totals(s).errors, 0);
  EXPECT_EQ(exit_code_of(s), 1);  // the failure; the skip adds nothing
  char* buf = nullptr;
  size_t size = 0;
  FILE* out = open_memstream(&buf, &size);
  print_table(s, out);
  std::fclose(out);
  const std::string table(buf, size);
  std::free(buf);
  for (const char* line : {"SKIPPED ", "1 passed, 1 failed, 0 errors, 1 skipped of 3",
                           "drive: firmware in the loop; build: commit 0123456789abcdef0123456789abcdef01234567 (tree "
                           "dirty), firmware sources sha256 eeee"})
    EXPECT_NE(table.find(line), std::string::npos) << line << "\n" << table;
}

// The error of reading sweep_report()'s suite.json changed by `edit`.
template <class Edit>
std::string sweep_error(Edit edit) {
  const fs::path d = temp_dir("sweep_strict");
  const std::string path = (d / "suite.json").string();
  write_suite_json(sweep_report(), path);
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_file(path));
  edit(j);
  std::ofstream(path, std::ios::trunc) << j.dump(2);
  try {
    read_suite_json(path);
  } catch (const SuiteError& e) {
    const std::string what = e.what();
    return what.substr(path.size() + 2, what.find(" (not a suite.json") - path.size() - 2);
  }
  return "no error";
}

TEST(SuiteJson, SweepFieldsAreStrict) {
  using J = nlohmann::ordered_json;
  EXPECT_EQ(sweep_error([](J& j) { j["results"][0]["seed"] = 6; }),
            "results[0].seed: must be one of the sweep's seeds");
  EXPECT_EQ(sweep_error([](J& j) { j["results"][0]["seed"] = 10; }),
            "results[0].seed: must be one of the sweep's seeds");
  EXPECT_EQ(sweep_error([](J& j) { j["results"][0]["seed"] = nullptr; }),
            "results[0].seed: must be one of the sweep's seeds");
  EXPECT_EQ(sweep_error([](J& j) { j["results"][0]["seed"] = -1; }), "results[0].seed: must be a non-negative integer");
  EXPECT_EQ(sweep_error([](J& j) { j["results"][0].erase("seed"); }), "results[0].seed: missing");
  EXPECT_EQ(sweep_error([](J& j) { j["results"][0]["metrics"][0]["value"] = "1"; }),
            "results[0].metrics[0].value: must be a number or null");
  EXPECT_EQ(sweep_error([](J& j) { j["results"][0]["metrics"][0].erase("unit"); }),
            "results[0].metrics[0].unit: missing");
  EXPECT_EQ(sweep_error([](J& j) { j["seeds"]["count"] = 0; }), "seeds.count: must be at least 1");
  EXPECT_EQ(sweep_error([](J& j) { j["seeds"]["base"] = 18446744073709551615ull; }),
            "seeds.base: base + count - 1 must fit 64 bits");
  EXPECT_EQ(sweep_error([](J& j) { j.erase("scenarios"); }), "scenarios: missing");
  EXPECT_EQ(sweep_error([](J&) {}), "no error");
}

}  // namespace
}  // namespace hyperdog::sim
