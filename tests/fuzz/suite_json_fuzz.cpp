// libFuzzer target: a shard's suite.json as `hyperdog merge` reads it. Any file is a report or
// a SuiteError; any other exception, a crash or a sanitizer report is a finding. A report read
// is written back and read again: the writer's output is always readable and keeps the rows.

#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/app/suite_report.hpp"
#include "tests/fuzz/fuzz_input.hpp"

using namespace hyperdog::sim;
using hyperdog::fuzz::broken;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = hyperdog::fuzz::input_file(data, size, ".json");
  SuiteReport r;
  try {
    r = read_suite_json(path);
  } catch (const SuiteError& e) {
    if (std::string(e.what()).find(path) == std::string::npos) broken("a SuiteError that does not name the file");
    return 0;
  }
  if (r.shard_index < 1 || r.shard_index > r.shard_count) broken("a shard outside 1..count");
  for (const SuiteRow& row : r.rows)
    if (row.index < 0 || row.index >= r.selection_size) broken("a row outside the selection");
  write_suite_json(r, path);
  const SuiteReport again = read_suite_json(path);
  if (again.rows.size() != r.rows.size()) broken("write_suite_json and read_suite_json disagree on the rows");
  for (size_t i = 0; i < r.rows.size(); ++i)
    if (again.rows[i].name != r.rows[i].name || again.rows[i].index != r.rows[i].index)
      broken("a row changed in the round trip");
  return 0;
}
