#pragma once
// The independent MCAP reader for tests: tools/mcap-reader/mcap_dump.mjs (the MCAP project's
// @mcap/core and Foxglove's ROS 2 CDR decoder under nodejs) run on a file, its JSON parsed.
//
//   const McapDump d = hyperdog::test::mcap_dump(path);            // McapIndexedReader + checks
//   ASSERT_TRUE(d.ok()) << d.err;
//   EXPECT_EQ(d.json["statistics"]["message_count"], 42);
//   const McapDump s = hyperdog::test::mcap_dump(path, {.stream = true});  // a file cut short
//
// The JSON's shape is in tools/mcap-reader/README.md. Node and the reader's npm modules come
// from tools/install-deps.sh; without them mcap_dump() fails the test saying so (never skips).

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace hyperdog::test {

struct McapDumpOptions {
  bool stream = false;                   // --stream: McapStreamReader only (recovers a truncated file)
  bool summary_only = false;             // --summary-only: no messages in the JSON
  std::vector<std::string> topics = {};  // --topic T for each: only these topics' messages in the JSON
};

struct McapDump {
  int exit_code = -1;   // mcap_dump.mjs's: 0 read and checked, 2 a bad file or a failed check
  std::string err;      // its stderr: the reason when exit_code != 0
  nlohmann::json json;  // its stdout parsed, when exit_code == 0
  bool ok() const { return exit_code == 0; }
};

/// Runs the reader on PATH. ADD_FAILURE (naming tools/install-deps.sh) when node or the modules
/// are missing; exit_code is then -1.
McapDump mcap_dump(const std::string& path, McapDumpOptions options = {});

/// The messages of `dump.json` on TOPIC, in the order the reader gave them.
std::vector<nlohmann::json> mcap_messages_on(const McapDump& dump, const std::string& topic);

}  // namespace hyperdog::test
