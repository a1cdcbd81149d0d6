// The writer's files read by an independent reader: the MCAP project's @mcap/core with Foxglove's
// ROS 2 CDR decoder (tests/common/mcap_reader.hpp). Every message decoded back to the values the
// test encoded; statistics, summary offsets, message indexes and CRCs checked; each check shown
// failing on a file with that one thing wrong; files cut short recovered up to their last
// complete chunk.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "sim/mcap/crc32.hpp"
#include "sim/mcap/mcap_writer.hpp"
#include "sim/mcap/records.hpp"
#include "tests/common/mcap_reader.hpp"
#include "tests/sim/mcap/mcap_test_files.hpp"

namespace hyperdog::mcap {
namespace {

using namespace hyperdog::mcap::test;
using hyperdog::test::mcap_dump;
using hyperdog::test::mcap_messages_on;
using hyperdog::test::McapDump;
using nlohmann::json;
namespace fs = std::filesystem;

class McapReaderTest : public ::testing::Test {
 public:
  std::string file(const std::string& name) const { return (dir_ / name).string(); }

 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hyperdog_mcap_reader_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }
  fs::path dir_;
};

constexpr int kSteps = 300;

// The reader's view of write_sample(kSteps): every message's time, sequence and fields.
void expect_sample(const McapDump& d, int steps) {
  const json& j = d.json;
  EXPECT_EQ(j["header"]["profile"], "ros2");
  EXPECT_EQ(j["header"]["library"], "hyperdog-twin");

  // Schemas and channels, as registered.
  ASSERT_EQ(j["schemas"].size(), 3u);
  EXPECT_EQ(j["schemas"][0]["name"], "std_msgs/msg/String");
  EXPECT_EQ(j["schemas"][1]["name"], "sensor_msgs/msg/JointState");
  EXPECT_EQ(j["schemas"][1]["data"], kJointStateSchema);
  EXPECT_EQ(j["schemas"][2]["encoding"], "ros2msg");
  ASSERT_EQ(j["channels"].size(), 5u);
  const char* topics[] = {"/chatter", "/joint_states", "/mixed", "/robot_description", "/unused"};
  const int schemas[] = {1, 2, 3, 1, 1};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(j["channels"][i]["id"], i);
    EXPECT_EQ(j["channels"][i]["topic"], topics[i]);
    EXPECT_EQ(j["channels"][i]["schema_id"], schemas[i]);
    EXPECT_EQ(j["channels"][i]["message_encoding"], "cdr");
  }
  EXPECT_EQ(j["channels"][1]["metadata"], json({{"offered_qos_profiles", "- depth: 10"}}));
  ASSERT_EQ(j["metadata"].size(), 1u);
  EXPECT_EQ(j["metadata"][0]["name"], "hyperdog");
  EXPECT_EQ(j["metadata"][0]["metadata"], json({{"scenario", "sample"}, {"seed", "7"}}));

  // Statistics.
  const SampleCounts n = sample_counts(steps);
  const json& s = j["statistics"];
  EXPECT_EQ(s["message_count"], n.chatter + n.joint_states + n.mixed + n.robot_description);
  EXPECT_EQ(s["schema_count"], 3);
  EXPECT_EQ(s["channel_count"], 5);
  EXPECT_EQ(s["metadata_count"], 1);
  EXPECT_EQ(s["message_start_time"], 0);
  EXPECT_EQ(s["message_end_time"], kStepNs * (steps - 1));
  EXPECT_EQ(s["channel_message_counts"],
            json({{"0", n.chatter}, {"1", n.joint_states}, {"2", n.mixed}, {"3", n.robot_description}, {"4", 0}}));

  // Messages: /chatter and /joint_states every step, /mixed every second, one URDF.
  const auto chatter = mcap_messages_on(d, "/chatter");
  const auto joints = mcap_messages_on(d, "/joint_states");
  const auto mixed = mcap_messages_on(d, "/mixed");
  const auto description = mcap_messages_on(d, "/robot_description");
  ASSERT_EQ(chatter.size(), static_cast<size_t>(n.chatter));
  ASSERT_EQ(joints.size(), static_cast<size_t>(n.joint_states));
  ASSERT_EQ(mixed.size(), static_cast<size_t>(n.mixed));
  ASSERT_EQ(description.size(), 1u);
  EXPECT_TRUE(mcap_messages_on(d, "/unused").empty());
  EXPECT_EQ(description[0]["data"]["data"], kUrdfText);
  for (int i = 0; i < steps; ++i) {
    const uint64_t t = kStepNs * i;
    const json& c = chatter[i];
    ASSERT_EQ(c["log_time"], t) << "step " << i;
    EXPECT_EQ(c["publish_time"], t + kPublishDelayNs);
    EXPECT_EQ(c["sequence"], i);
    EXPECT_EQ(c["data"]["data"], chatter_text(i));

    const json& js = joints[i]["data"];
    ASSERT_EQ(joints[i]["log_time"], t);
    EXPECT_EQ(js["header"]["stamp"]["sec"], i / 1000);
    EXPECT_EQ(js["header"]["stamp"]["nanosec"], (i % 1000) * 1000000);
    EXPECT_EQ(js["header"]["frame_id"], "base_link");
    EXPECT_EQ(js["name"], json::array({"FR_hip", "FR_knee"}));
    EXPECT_EQ(js["position"], json({joint_position(i, 0), joint_position(i, 1)}));
    EXPECT_EQ(js["velocity"], json({1.0 * i, 2.0 * i}));
    EXPECT_EQ(js["effort"], json::array());

    if (i % 2 != 0) continue;
    const json& m = mixed[i / 2];
    ASSERT_EQ(m["log_time"], t);
    EXPECT_EQ(m["sequence"], i / 2);
    EXPECT_EQ(m["data"]["flag"], i % 256);
    ASSERT_EQ(m["data"]["xyz"].size(), 3u);
    EXPECT_EQ(m["data"]["xyz"][0].get<float>(), mixed_x(i));
    EXPECT_EQ(m["data"]["xyz"][1].get<float>(), -1.25f);
    EXPECT_EQ(m["data"]["level"], -i);
    EXPECT_EQ(m["data"]["value"].get<double>(), 1e-3 * i);
    EXPECT_EQ(m["data"]["bits"], json({i % 2 == 0, true, false}));
  }
}

void expect_checks_ok(const McapDump& d) {
  for (const char* check : {"data_section_crc", "summary_crc", "chunk_crcs", "summary_offsets", "message_indexes",
                            "statistics", "stream_pass"})
    EXPECT_EQ(d.json["checks"][check], "ok") << check;
}

// The summary offsets, checked on the file's bytes: each group starts with a record of its opcode.
void expect_summary_offsets_point_at_their_groups(const McapDump& d, const std::string& bytes) {
  std::vector<std::string> groups;
  for (const json& g : d.json["summary_offsets"]) {
    groups.push_back(g["group"]);
    const auto at = g["group_start"].get<size_t>();
    ASSERT_LT(at, bytes.size());
    EXPECT_EQ(static_cast<uint8_t>(bytes[at]), g["group_opcode"].get<int>()) << g["group"];
  }
  EXPECT_EQ(groups, (std::vector<std::string>{"Schema", "Channel", "Statistics", "ChunkIndex", "MetadataIndex"}));
}

TEST_F(McapReaderTest, UncompressedRecordingReadsBackThroughTheIndexes) {
  WriterOptions o;
  o.chunk_size_bytes = 8000;
  write_sample(file("a.mcap"), o, kSteps);
  const McapDump d = mcap_dump(file("a.mcap"));
  ASSERT_TRUE(d.ok()) << d.err;
  EXPECT_EQ(d.json["reader"], "indexed");
  expect_sample(d, kSteps);
  expect_checks_ok(d);
  expect_summary_offsets_point_at_their_groups(d, read_file(file("a.mcap")));
  EXPECT_GT(d.json["chunk_indexes"].size(), 5u);
  EXPECT_EQ(d.json["statistics"]["chunk_count"], d.json["chunk_indexes"].size());
  for (const json& c : d.json["chunk_indexes"]) {
    EXPECT_EQ(c["compression"], "");
    EXPECT_EQ(c["compressed_size"], c["uncompressed_size"]);
  }
}

TEST_F(McapReaderTest, ZstdRecordingReadsBackThroughTheIndexes) {
  WriterOptions o;
  o.compression = Compression::kZstd;
  o.chunk_size_bytes = 8000;
  write_sample(file("z.mcap"), o, kSteps);
  const McapDump d = mcap_dump(file("z.mcap"));
  ASSERT_TRUE(d.ok()) << d.err;
  expect_sample(d, kSteps);
  expect_checks_ok(d);
  expect_summary_offsets_point_at_their_groups(d, read_file(file("z.mcap")));
  EXPECT_GT(d.json["chunk_indexes"].size(), 5u);
  for (const json& c : d.json["chunk_indexes"]) {
    EXPECT_EQ(c["compression"], "zstd");
    EXPECT_LT(c["compressed_size"], c["uncompressed_size"]);
  }
}

TEST_F(McapReaderTest, StreamReaderReadsACompleteFileToItsFooter) {
  write_sample(file("a.mcap"), {}, kSteps);  // one chunk of 1 MiB: everything in it
  const McapDump d = mcap_dump(file("a.mcap"), {.stream = true});
  ASSERT_TRUE(d.ok()) << d.err;
  EXPECT_EQ(d.json["reader"], "stream");
  EXPECT_EQ(d.json["complete"], true);
  EXPECT_EQ(d.json["stopped_at_byte"], fs::file_size(file("a.mcap")));
  EXPECT_EQ(d.json["chunks"], 1);
  EXPECT_EQ(d.json["data_end"], true);
  expect_sample(d, kSteps);
}

// Changes a file's bytes and rewrites the footer's summary CRC, so that only the check of what
// was changed can catch it.
void patch_and_fix_summary_crc(std::string& b, const std::function<void(std::string&)>& change) {
  change(b);
  const size_t f = b.size() - 8 - 29;
  const size_t summary_start = get_u64(b, f + 9);
  set_u32(b, f + 25, crc32_update(0, b.data() + summary_start, f + 25 - summary_start));
}

class McapCorruptionTest : public McapReaderTest {
 protected:
  void SetUp() override {
    McapReaderTest::SetUp();
    WriterOptions o;
    o.chunk_size_bytes = 4000;
    write_sample(file("good.mcap"), o, 100);
    good_ = mcap_dump(file("good.mcap"), {.summary_only = true});
    ASSERT_TRUE(good_.ok()) << good_.err;
    bytes_ = read_file(file("good.mcap"));
  }
  // The reader's verdict on the sample with CHANGE applied.
  McapDump dump_changed(const std::function<void(std::string&)>& change, bool fix_summary_crc,
                        hyperdog::test::McapDumpOptions options = {}) {
    std::string b = bytes_;
    if (fix_summary_crc)
      patch_and_fix_summary_crc(b, change);
    else
      change(b);
    write_file(file("bad.mcap"), b);
    return mcap_dump(file("bad.mcap"), options);
  }
  size_t summary_offset_of(const std::string& group) const {
    const size_t offsets_start = get_u64(bytes_, bytes_.size() - 8 - 29 + 17);
    for (const Record& r : walk_records(bytes_, offsets_start, bytes_.size() - 8 - 29))
      if (static_cast<uint8_t>(bytes_[r.content]) == summary_opcode(group)) return r.content;
    ADD_FAILURE() << "no summary offset for " << group;
    return 0;
  }
  static uint8_t summary_opcode(const std::string& group) {
    return group == "Schema" ? 3 : group == "Channel" ? 4 : group == "Statistics" ? 11 : group == "ChunkIndex" ? 8 : 13;
  }
  McapDump good_;
  std::string bytes_;
};

void expect_failure(const McapDump& d, const std::string& reason) {
  EXPECT_EQ(d.exit_code, 2) << d.err;
  EXPECT_NE(d.err.find(reason), std::string::npos) << "expected \"" << reason << "\" in: " << d.err;
}

TEST_F(McapCorruptionTest, AByteChangedInAChunkFailsItsCrc) {
  const json& chunk = good_.json["chunk_indexes"][2];
  const auto records_at = chunk["chunk_start_offset"].get<size_t>() + 9 + 40;
  const auto flip = [&](std::string& b) { b[records_at + 100] ^= 0x10; };
  const McapDump d = dump_changed(flip, false);
  expect_failure(d, "Incorrect chunk CRC");
  expect_failure(d, "(the chunk at byte " + std::to_string(chunk["chunk_start_offset"].get<size_t>()) + ")");
  expect_failure(dump_changed(flip, false, {.stream = true}), "Incorrect chunk CRC");
}

TEST_F(McapCorruptionTest, AByteChangedInAZstdChunkFails) {
  WriterOptions o;
  o.compression = Compression::kZstd;
  o.chunk_size_bytes = 4000;
  write_sample(file("z.mcap"), o, 100);
  std::string b = read_file(file("z.mcap"));
  const McapDump z = mcap_dump(file("z.mcap"), {.summary_only = true});
  ASSERT_TRUE(z.ok()) << z.err;
  const auto records_at = z.json["chunk_indexes"][1]["chunk_start_offset"].get<size_t>() + 9 + 44;
  b[records_at + 200] ^= 0x01;
  write_file(file("bad.mcap"), b);
  const McapDump d = mcap_dump(file("bad.mcap"));
  EXPECT_EQ(d.exit_code, 2) << d.err;
  EXPECT_FALSE(d.err.empty());
}

TEST_F(McapCorruptionTest, AWrongChunkCrcFails) {
  const auto crc_at = good_.json["chunk_indexes"][0]["chunk_start_offset"].get<size_t>() + 9 + 24;
  expect_failure(dump_changed([&](std::string& b) { b[crc_at] ^= 0x01; }, false), "Incorrect chunk CRC");
}

TEST_F(McapCorruptionTest, AWrongDataSectionCrcFails) {
  // The header's library renamed: only the data section CRC covers the header.
  const auto rename = [](std::string& b) { b[8 + 9 + 8 + 4] = 'H'; };
  expect_failure(dump_changed(rename, false), "Incorrect data section CRC");
  const size_t summary_start = get_u64(bytes_, bytes_.size() - 8 - 29 + 9);
  expect_failure(dump_changed([&](std::string& b) { b[summary_start - 4] ^= 0x01; }, false),
                 "Incorrect data section CRC");
}

TEST_F(McapCorruptionTest, AWrongSummaryCrcFails) {
  expect_failure(dump_changed([&](std::string& b) { b[b.size() - 8 - 4] ^= 0x01; }, false), "Incorrect summary CRC");
  // A summary record changed, its CRC not: caught by the summary CRC.
  const size_t at = get_u64(bytes_, summary_offset_of("Statistics") + 1);
  expect_failure(dump_changed([&](std::string& b) { b[at + 9] ^= 0x01; }, false), "Incorrect summary CRC");
}

TEST_F(McapCorruptionTest, AWrongSummaryOffsetFails) {
  // A group's start one byte off; a group pointing at another group; a wrong group length.
  const size_t channel = summary_offset_of("Channel"), schema = summary_offset_of("Schema");
  const auto start_off_by_one = [&](std::string& b) { set_u64(b, channel + 1, get_u64(b, channel + 1) + 1); };
  expect_failure(dump_changed(start_off_by_one, true), "summary offset of the Channel group");
  const auto points_at_schemas = [&](std::string& b) {
    set_u64(b, channel + 1, get_u64(b, schema + 1));
    set_u64(b, channel + 9, get_u64(b, schema + 9));
  };
  expect_failure(dump_changed(points_at_schemas, true), "summary offset of the");
  const size_t chunks = summary_offset_of("ChunkIndex");
  const auto length_short = [&](std::string& b) { set_u64(b, chunks + 9, get_u64(b, chunks + 9) - 1); };
  expect_failure(dump_changed(length_short, true), "ChunkIndex group");
  // The footer's summary offset start moved.
  const auto footer_points_wrong = [&](std::string& b) {
    const size_t f = b.size() - 8 - 29;
    set_u64(b, f + 17, get_u64(b, f + 17) - 1);
  };
  EXPECT_EQ(dump_changed(footer_points_wrong, true).exit_code, 2);
}

TEST_F(McapCorruptionTest, AWrongMessageIndexOffsetFails) {
  // The first chunk index's offset of channel 0's message index moved onto channel 1's.
  const size_t chunk_index = get_u64(bytes_, summary_offset_of("ChunkIndex") + 1);
  const auto swap = [&](std::string& b) {
    const size_t map = chunk_index + 9 + 32;
    ASSERT_GE(get_u32(b, map), 20u);
    set_u64(b, map + 4 + 2, get_u64(b, map + 4 + 10 + 2));
  };
  expect_failure(dump_changed(swap, true), "message index");
}

TEST_F(McapCorruptionTest, WrongStatisticsFail) {
  const size_t stats = get_u64(bytes_, summary_offset_of("Statistics") + 1);
  const auto one_more = [&](std::string& b) { set_u64(b, stats + 9, get_u64(b, stats + 9) + 1); };
  expect_failure(dump_changed(one_more, true), "statistics: message_count");
  const auto channel_count = [&](std::string& b) {
    const size_t counts = stats + 9 + 46;  // channel 0's id, then its count
    set_u64(b, counts + 2, get_u64(b, counts + 2) - 1);
  };
  expect_failure(dump_changed(channel_count, true), "statistics: channel_message_counts[0]");
}

TEST_F(McapCorruptionTest, TheUncorruptedFilePassesEveryCheck) {
  expect_checks_ok(good_);
}

// A recording flushed every 10 steps: one chunk per 10 steps, 25 messages each (+1 in the first).
constexpr int kFlushEvery = 10;
constexpr int kMessagesPerChunk = 10 + 10 + 5;

void expect_recovered(const McapDump& d, int chunks) {
  ASSERT_TRUE(d.ok()) << d.err;
  EXPECT_EQ(d.json["complete"], false);
  EXPECT_EQ(d.json["chunks"], chunks);
  EXPECT_EQ(d.json["statistics"], nullptr);
  const int steps = chunks * kFlushEvery;
  EXPECT_EQ(d.json["messages"].size(), static_cast<size_t>(1 + chunks * kMessagesPerChunk));
  EXPECT_EQ(d.json["message_counts"], json({{"/chatter", steps},
                                            {"/joint_states", steps},
                                            {"/mixed", steps / 2},
                                            {"/robot_description", 1},
                                            {"/unused", 0}}));
  const auto chatter = mcap_messages_on(d, "/chatter");
  ASSERT_EQ(chatter.size(), static_cast<size_t>(steps));
  EXPECT_EQ(chatter.back()["log_time"], kStepNs * (steps - 1));
  EXPECT_EQ(chatter.back()["data"]["data"], chatter_text(steps - 1));
}

void expect_truncated_recovery(McapReaderTest& t, const std::string& name, const WriterOptions& o) {
  const std::string path = t.file(name);
  {
    McapWriter w;
    w.open(path, o);
    write_sample_steps(w, 100, kFlushEvery);
    w.close();
  }
  const McapDump full = mcap_dump(path, {.summary_only = true});
  ASSERT_TRUE(full.ok()) << full.err;
  ASSERT_EQ(full.json["chunk_indexes"].size(), 10u);
  const std::string bytes = read_file(path);
  const json& chunk4 = full.json["chunk_indexes"][4];
  const auto start = chunk4["chunk_start_offset"].get<size_t>(), length = chunk4["chunk_length"].get<size_t>();

  // Cut inside chunk 4's prefix, its middle, its last byte: chunks 0..3 come back; cut inside
  // its message indexes: chunk 4 too.
  struct Cut {
    size_t at;
    int chunks;
  };
  for (const Cut cut :
       {Cut{start + 5, 4}, Cut{start + length / 2, 4}, Cut{start + length - 1, 4}, Cut{start + length + 3, 5}}) {
    SCOPED_TRACE("cut at byte " + std::to_string(cut.at));
    write_file(t.file("cut.mcap"), bytes.substr(0, cut.at));
    const McapDump indexed = mcap_dump(t.file("cut.mcap"));
    EXPECT_EQ(indexed.exit_code, 2);
    EXPECT_NE(indexed.err.find("--stream"), std::string::npos) << indexed.err;
    const McapDump d = mcap_dump(t.file("cut.mcap"), {.stream = true});
    expect_recovered(d, cut.chunks);
    const size_t stopped = cut.chunks == 4 ? start : start + length;
    EXPECT_EQ(d.json["stopped_at_byte"], stopped);
  }
}

TEST_F(McapReaderTest, AFileCutMidChunkRecoversItsCompleteChunks) {
  expect_truncated_recovery(*this, "a.mcap", {});
}

TEST_F(McapReaderTest, AZstdFileCutMidChunkRecoversItsCompleteChunks) {
  WriterOptions o;
  o.compression = Compression::kZstd;
  expect_truncated_recovery(*this, "z.mcap", o);
}

// A recorder killed after flush(): no summary, no rename; PATH.partial holds the chunks up to
// the last flush, which the streaming reader recovers to the byte.
TEST_F(McapReaderTest, APartialFileOfAKilledWriterRecoversUpToItsLastFlush) {
  const std::string path = file("killed.mcap");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    McapWriter w;
    w.open(path);
    write_sample_steps(w, 57, kFlushEvery);  // flushed after step 49; 50..56 still in the chunk
    std::raise(SIGKILL);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(fs::exists(path));
  ASSERT_TRUE(fs::exists(path + ".partial"));
  const McapDump d = mcap_dump(path + ".partial", {.stream = true});
  expect_recovered(d, 5);
  EXPECT_EQ(d.json["stopped_at_byte"], fs::file_size(path + ".partial"));
  EXPECT_EQ(mcap_dump(path + ".partial").exit_code, 2);
}

// A writer destroyed without close() (an exception on the way out) keeps its last chunk too.
TEST_F(McapReaderTest, AWriterDestroyedWithoutCloseKeepsItsLastChunk) {
  const std::string path = file("dropped.mcap");
  {
    McapWriter w;
    w.open(path);
    write_sample_steps(w, 57, kFlushEvery);
  }
  EXPECT_FALSE(fs::exists(path));
  const McapDump d = mcap_dump(path + ".partial", {.stream = true});
  ASSERT_TRUE(d.ok()) << d.err;
  EXPECT_EQ(d.json["complete"], false);
  EXPECT_EQ(d.json["chunks"], 6);
  EXPECT_EQ(mcap_messages_on(d, "/chatter").size(), 57u);
}

// --topic: the messages of the topics asked for, in full; an unknown topic is an error.
TEST_F(McapReaderTest, TopicsSelectTheMessagesPrinted) {
  write_sample(file("a.mcap"), {}, 20);
  const McapDump d = mcap_dump(file("a.mcap"), {.topics = {"/mixed", "/robot_description"}});
  ASSERT_TRUE(d.ok()) << d.err;
  EXPECT_EQ(d.json["messages"].size(), 10u + 1);
  EXPECT_EQ(mcap_messages_on(d, "/mixed").size(), 10u);
  EXPECT_TRUE(mcap_messages_on(d, "/chatter").empty());
  EXPECT_EQ(d.json["statistics"]["message_count"], 20 + 20 + 10 + 1);
  expect_failure(mcap_dump(file("a.mcap"), {.topics = {"/nope"}}), "--topic /nope: no channel on that topic");
}

// The reader's own errors: a file that is missing, empty or not MCAP, and bad options (exit 2).
TEST_F(McapReaderTest, BadFilesAndOptionsExit2) {
  const McapDump missing = mcap_dump(file("none.mcap"));
  expect_failure(missing, "none.mcap: cannot read");
  write_file(file("text.mcap"), "not an MCAP file at all, but long enough to hold a header and a footer\n");
  expect_failure(mcap_dump(file("text.mcap")), "text.mcap");
  expect_failure(mcap_dump(file("text.mcap"), {.stream = true}), "text.mcap");
  write_file(file("empty.mcap"), "");
  expect_failure(mcap_dump(file("empty.mcap")), "empty.mcap");
  const std::string node = HYPERDOG_NODE, script = HYPERDOG_MCAP_DUMP;
  const std::string err = file("err.txt");
  for (const std::string& args : {std::string("--bogus x.mcap"), std::string(""), std::string("a.mcap b.mcap")}) {
    const int status = std::system((node + " " + script + " " + args + " >/dev/null 2>" + err).c_str());
    EXPECT_EQ(WEXITSTATUS(status), 2) << args;
    EXPECT_NE(read_file(err).find("usage: mcap_dump.mjs"), std::string::npos) << args << ": " << read_file(err);
  }
}

// Without its npm modules (a copy of the script and its lock file elsewhere) the reader stops
// and says what to run: the tests that use it then fail, never pass on another reader.
TEST_F(McapReaderTest, WithoutItsModulesTheReaderSaysToRunInstallDeps) {
  write_sample(file("a.mcap"), {}, 10);
  const fs::path reader = fs::path(HYPERDOG_MCAP_DUMP).parent_path();
  fs::copy_file(reader / "mcap_dump.mjs", dir_ / "mcap_dump.mjs");
  fs::copy_file(reader / "package-lock.json", dir_ / "package-lock.json");
  const std::string err = file("err.txt");
  const int status = std::system((std::string(HYPERDOG_NODE) + " " + (dir_ / "mcap_dump.mjs").string() + " " +
                                  file("a.mcap") + " >/dev/null 2>" + err)
                                     .c_str());
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_NE(read_file(err).find("are not installed: run tools/install-deps.sh"), std::string::npos) << read_file(err);
}

}  // namespace
}  // namespace hyperdog::mcap
