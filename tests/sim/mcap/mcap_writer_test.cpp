// The writer's bytes against the MCAP specification, record by record (magic, header, chunk,
// message, message index, data end, summary groups, summary offsets, footer, CRCs), and its
// errors. The independent reader's view of the same files is mcap_reader_test.cpp.

#include "sim/mcap/mcap_writer.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zstd.h>

#include <csignal>
#include <filesystem>
#include <functional>
#include <string>

#include "sim/mcap/crc32.hpp"
#include "sim/mcap/records.hpp"
#include "tests/sim/mcap/mcap_test_files.hpp"

namespace hyperdog::mcap {
namespace {

using namespace hyperdog::mcap::test;
namespace fs = std::filesystem;

class McapWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hyperdog_mcap_writer_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

uint8_t op(Opcode o) {
  return static_cast<uint8_t>(o);
}
std::string str_at(std::string_view b, size_t at) {
  return std::string(b.substr(at + 4, get_u32(b, at)));
}
uint32_t crc_of(std::string_view b, size_t from, size_t to) {
  return crc32_update(0, b.data() + from, to - from);
}

// Footer: the last 8 + 29 bytes; returns its offset.
size_t footer_offset(const std::string& b) {
  return b.size() - kMagic.size() - kRecordPrefixBytes - kFooterContentBytes;
}

TEST_F(McapWriterTest, MagicHeaderDataEndFooterAndCrcs) {
  McapWriter w;
  WriterOptions o;
  o.library = "lib-x";
  w.open(file("a.mcap"), o);
  EXPECT_TRUE(fs::exists(file("a.mcap.partial")));
  EXPECT_FALSE(fs::exists(file("a.mcap")));
  w.close();
  EXPECT_FALSE(fs::exists(file("a.mcap.partial")));
  const std::string b = read_file(file("a.mcap"));

  // Magic, then the header: profile and library strings.
  ASSERT_GT(b.size(), 2 * kMagic.size());
  EXPECT_EQ(b.substr(0, 8), std::string("\x89MCAP0\r\n", 8));
  EXPECT_EQ(b.substr(b.size() - 8), b.substr(0, 8));
  EXPECT_EQ(static_cast<uint8_t>(b[8]), op(Opcode::kHeader));
  EXPECT_EQ(get_u64(b, 9), 4u + 4 + 4 + 5);
  EXPECT_EQ(str_at(b, 17), "ros2");
  EXPECT_EQ(str_at(b, 25), "lib-x");

  // Footer: summary start, summary offset start, summary CRC over summary + footer prefix.
  const size_t f = footer_offset(b);
  EXPECT_EQ(static_cast<uint8_t>(b[f]), op(Opcode::kFooter));
  EXPECT_EQ(get_u64(b, f + 1), kFooterContentBytes);
  const uint64_t summary_start = get_u64(b, f + 9), offsets_start = get_u64(b, f + 17);
  EXPECT_LT(summary_start, offsets_start);
  EXPECT_LT(offsets_start, f);
  EXPECT_EQ(get_u32(b, f + 25), crc_of(b, summary_start, f + 25));

  // Data end right before the summary, with the CRC of everything before it.
  const size_t data_end = summary_start - 13;
  EXPECT_EQ(static_cast<uint8_t>(b[data_end]), op(Opcode::kDataEnd));
  EXPECT_EQ(get_u64(b, data_end + 1), 4u);
  EXPECT_EQ(get_u32(b, data_end + 9), crc_of(b, 0, data_end));
  // An empty file's data section: magic and header only; its summary: statistics only.
  EXPECT_EQ(data_end, 8u + 9 + 17);
  const auto summary = walk_records(b, summary_start, offsets_start);
  ASSERT_EQ(summary.size(), 1u);
  EXPECT_EQ(summary[0].opcode, op(Opcode::kStatistics));
}

TEST_F(McapWriterTest, ChunkHoldsSchemaChannelMessageAndIsFollowedByItsMessageIndex) {
  McapWriter w;
  w.open(file("a.mcap"));
  const uint16_t schema = w.add_schema("std_msgs/msg/String", "ros2msg", kStringSchema);
  EXPECT_EQ(schema, 1);
  const uint16_t channel = w.add_channel(schema, "/chatter", "cdr", {{"k", "v"}});
  EXPECT_EQ(channel, 0);
  const std::string m1 = chatter_cdr(1), m2 = chatter_cdr(22);
  w.write_message(channel, 5, 1000, 1001, m1.data(), m1.size());
  w.write_message(channel, 6, 3000, 2000, m2.data(), m2.size());
  w.close();
  EXPECT_EQ(w.messages(), 2u);
  EXPECT_EQ(w.chunks(), 1u);
  const std::string b = read_file(file("a.mcap"));

  const size_t summary_start = get_u64(b, footer_offset(b) + 9);
  const auto data = walk_records(b, 8, summary_start);
  ASSERT_EQ(data.size(), 4u);  // header, chunk, message index, data end
  EXPECT_EQ(data[0].opcode, op(Opcode::kHeader));
  ASSERT_EQ(data[1].opcode, op(Opcode::kChunk));
  EXPECT_EQ(data[2].opcode, op(Opcode::kMessageIndex));
  EXPECT_EQ(data[3].opcode, op(Opcode::kDataEnd));

  // Chunk: start and end time, uncompressed size and CRC, compression "", then its records.
  const size_t c = data[1].content;
  EXPECT_EQ(get_u64(b, c), 1000u);
  EXPECT_EQ(get_u64(b, c + 8), 3000u);
  const uint64_t size = get_u64(b, c + 16);
  EXPECT_EQ(get_u32(b, c + 28), 0u);  // compression: the empty string
  EXPECT_EQ(get_u64(b, c + 32), size);
  const size_t records = c + 40;
  EXPECT_EQ(data[1].length, 40 + size);
  EXPECT_EQ(get_u32(b, c + 24), crc_of(b, records, records + size));

  const std::string_view in(b.data() + records, size);
  const auto inner = walk_records(in, 0, in.size());
  ASSERT_EQ(inner.size(), 4u);
  EXPECT_EQ(inner[0].opcode, op(Opcode::kSchema));
  EXPECT_EQ(get_u16(in, inner[0].content), 1);
  EXPECT_EQ(str_at(in, inner[0].content + 2), "std_msgs/msg/String");
  EXPECT_EQ(str_at(in, inner[0].content + 2 + 4 + 19), "ros2msg");
  EXPECT_EQ(str_at(in, inner[0].content + 2 + 4 + 19 + 4 + 7), kStringSchema);
  EXPECT_EQ(inner[1].opcode, op(Opcode::kChannel));
  EXPECT_EQ(get_u16(in, inner[1].content), 0);      // id
  EXPECT_EQ(get_u16(in, inner[1].content + 2), 1);  // schema id
  EXPECT_EQ(str_at(in, inner[1].content + 4), "/chatter");
  EXPECT_EQ(str_at(in, inner[1].content + 4 + 12), "cdr");
  EXPECT_EQ(get_u32(in, inner[1].content + 4 + 12 + 7), 4u + 1 + 4 + 1);  // the map's bytes
  ASSERT_EQ(inner[2].opcode, op(Opcode::kMessage));
  EXPECT_EQ(inner[2].length, 2 + 4 + 8 + 8 + m1.size());
  EXPECT_EQ(get_u16(in, inner[2].content), 0);
  EXPECT_EQ(get_u32(in, inner[2].content + 2), 5u);
  EXPECT_EQ(get_u64(in, inner[2].content + 6), 1000u);
  EXPECT_EQ(get_u64(in, inner[2].content + 14), 1001u);
  EXPECT_EQ(in.substr(inner[2].content + 22, m1.size()), m1);
  EXPECT_EQ(inner[3].opcode, op(Opcode::kMessage));

  // Message index: channel 0, (log time, offset of the message in the chunk's records) pairs.
  const size_t mi = data[2].content;
  EXPECT_EQ(get_u16(b, mi), 0);
  ASSERT_EQ(get_u32(b, mi + 2), 32u);
  EXPECT_EQ(get_u64(b, mi + 6), 1000u);
  EXPECT_EQ(get_u64(b, mi + 14), inner[2].offset);
  EXPECT_EQ(get_u64(b, mi + 22), 3000u);
  EXPECT_EQ(get_u64(b, mi + 30), inner[3].offset);
}

TEST_F(McapWriterTest, SummaryGroupsAndTheirOffsets) {
  WriterOptions o;
  o.chunk_size_bytes = 2000;
  write_sample(file("a.mcap"), o, 100);
  const std::string b = read_file(file("a.mcap"));
  const size_t f = footer_offset(b);
  const size_t summary_start = get_u64(b, f + 9), offsets_start = get_u64(b, f + 17);

  // The groups in order: 3 schemas, 5 channels, statistics, the chunk indexes, 1 metadata index.
  const auto summary = walk_records(b, summary_start, offsets_start);
  std::vector<uint8_t> opcodes;
  for (const Record& r : summary) opcodes.push_back(r.opcode);
  const size_t chunks = summary.size() - 3 - 5 - 1 - 1;
  EXPECT_GT(chunks, 5u);
  std::vector<uint8_t> expected = {3, 3, 3, 4, 4, 4, 4, 4, 11};
  expected.insert(expected.end(), chunks, 8);
  expected.push_back(13);
  EXPECT_EQ(opcodes, expected);

  // One summary offset per group: its opcode, where it starts, how long it is.
  const auto offsets = walk_records(b, offsets_start, f);
  ASSERT_EQ(offsets.size(), 5u);
  const std::vector<std::pair<uint8_t, size_t>> groups = {{3, 0}, {4, 3}, {11, 8}, {8, 9}, {13, 9 + chunks}};
  for (size_t g = 0; g < groups.size(); ++g) {
    const auto [opcode, first] = groups[g];
    const size_t last = g + 1 < groups.size() ? groups[g + 1].second : summary.size();
    EXPECT_EQ(offsets[g].opcode, op(Opcode::kSummaryOffset));
    EXPECT_EQ(static_cast<uint8_t>(b[offsets[g].content]), opcode);
    EXPECT_EQ(get_u64(b, offsets[g].content + 1), summary[first].offset) << "group " << int(opcode);
    EXPECT_EQ(get_u64(b, offsets[g].content + 9),
              summary[last - 1].content + summary[last - 1].length - summary[first].offset);
  }

  // Statistics: 100 + 100 + 50 + 1 messages, 3 schemas, 5 channels, 1 metadata record.
  const size_t s = summary[8].content;
  EXPECT_EQ(get_u64(b, s), 251u);
  EXPECT_EQ(get_u16(b, s + 8), 3);
  EXPECT_EQ(get_u32(b, s + 10), 5u);
  EXPECT_EQ(get_u32(b, s + 14), 0u);
  EXPECT_EQ(get_u32(b, s + 18), 1u);
  EXPECT_EQ(get_u32(b, s + 22), chunks);
  EXPECT_EQ(get_u64(b, s + 26), 0u);
  EXPECT_EQ(get_u64(b, s + 34), 99 * kStepNs);
  ASSERT_EQ(get_u32(b, s + 42), 5u * 10);
  const uint64_t per_channel[] = {100, 100, 50, 1, 0};
  for (size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(get_u16(b, s + 46 + 10 * i), i);
    EXPECT_EQ(get_u64(b, s + 48 + 10 * i), per_channel[i]);
  }

  // Each chunk index points at its chunk and its message indexes.
  for (size_t i = 9; i < 9 + chunks; ++i) {
    const size_t c = summary[i].content;
    const size_t chunk_at = get_u64(b, c + 16), chunk_length = get_u64(b, c + 24);
    EXPECT_EQ(static_cast<uint8_t>(b[chunk_at]), op(Opcode::kChunk));
    EXPECT_EQ(chunk_length, 9 + get_u64(b, chunk_at + 1));
    const uint32_t map_bytes = get_u32(b, c + 32);
    for (size_t e = 0; e < map_bytes; e += 10) {
      const size_t index_at = get_u64(b, c + 36 + e + 2);
      EXPECT_EQ(static_cast<uint8_t>(b[index_at]), op(Opcode::kMessageIndex));
      EXPECT_EQ(get_u16(b, index_at + 9), get_u16(b, c + 36 + e));
    }
  }
}

TEST_F(McapWriterTest, ZstdChunksDecompressToTheirRecordsAndCrc) {
  WriterOptions o;
  o.compression = Compression::kZstd;
  o.chunk_size_bytes = 4000;
  write_sample(file("z.mcap"), o, 200);
  const std::string b = read_file(file("z.mcap"));
  const size_t summary_start = get_u64(b, footer_offset(b) + 9);
  int chunks = 0;
  for (const Record& r : walk_records(b, 8, summary_start)) {
    if (r.opcode != op(Opcode::kChunk)) continue;
    ++chunks;
    const size_t c = r.content;
    ASSERT_EQ(str_at(b, c + 28), "zstd");
    const uint64_t size = get_u64(b, c + 16), compressed = get_u64(b, c + 36);
    EXPECT_LT(compressed, size);
    std::string out(size, '\0');
    EXPECT_EQ(ZSTD_decompress(out.data(), out.size(), b.data() + c + 44, compressed), size);
    EXPECT_EQ(get_u32(b, c + 24), crc32_update(0, out.data(), out.size()));
    const auto inner = walk_records(out, 0, out.size());
    ASSERT_FALSE(inner.empty());
    EXPECT_EQ(inner.back().content + inner.back().length, size);  // whole records, nothing after
  }
  EXPECT_GT(chunks, 3);
}

TEST_F(McapWriterTest, FlushWritesTheChunkAndEveryCloseRenames) {
  McapWriter w;
  w.open(file("a.mcap"));
  const uint16_t ch = w.add_channel(0, "/raw", "application/octet-stream");
  w.write_message(ch, 0, 10, 10, "xyz", 3);
  EXPECT_EQ(fs::file_size(file("a.mcap.partial")), 0u);  // all still in the buffers
  w.flush();
  EXPECT_EQ(w.chunks(), 1u);
  const std::string b = read_file(file("a.mcap.partial"));
  EXPECT_EQ(b.size(), w.bytes_written());
  const auto records = walk_records(b, 8, b.size());
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[1].opcode, op(Opcode::kChunk));
  EXPECT_EQ(records[2].opcode, op(Opcode::kMessageIndex));
  w.flush();  // nothing buffered: no empty chunk
  EXPECT_EQ(w.chunks(), 1u);
  w.close();
  EXPECT_TRUE(fs::exists(file("a.mcap")));
}

TEST_F(McapWriterTest, DestructorLeavesAPartialFileWithItsLastChunk) {
  {
    McapWriter w;
    w.open(file("a.mcap"));
    const uint16_t ch = w.add_channel(0, "/raw", "application/octet-stream");
    w.write_message(ch, 0, 10, 10, "xyz", 3);
  }
  EXPECT_FALSE(fs::exists(file("a.mcap")));
  const std::string b = read_file(file("a.mcap.partial"));
  const auto records = walk_records(b, 8, b.size());
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[1].opcode, op(Opcode::kChunk));
}

// Errors: each a McapError whose message names the file.
void expect_error(const std::function<void()>& call, const std::string& part1, const std::string& part2) {
  try {
    call();
    ADD_FAILURE() << "no McapError (expected one with \"" << part1 << "\" and \"" << part2 << "\")";
  } catch (const McapError& e) {
    EXPECT_NE(std::string(e.what()).find(part1), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(part2), std::string::npos) << e.what();
  }
}

TEST_F(McapWriterTest, ErrorsNameTheFile) {
  McapWriter w;
  expect_error([&] { w.write_message(0, 0, 0, 0, "", 0); }, "McapWriter", "write_message before open()");
  expect_error([&] { w.add_schema("a", "ros2msg", ""); }, "McapWriter", "add_schema before open()");
  expect_error([&] { w.close(); }, "McapWriter", "close before open()");
  expect_error([&] { w.flush(); }, "McapWriter", "flush before open()");
  const std::string missing = file("no/such/dir/a.mcap");
  expect_error([&] { w.open(missing); }, missing + ".partial", "cannot create");
  EXPECT_FALSE(w.is_open());

  const std::string path = file("a.mcap");
  w.open(path);
  expect_error([&] { w.open(path); }, path, "still open");
  expect_error([&] { w.add_channel(1, "/a", "cdr"); }, path, "channel /a: unknown schema id 1");
  const uint16_t s = w.add_schema("std_msgs/msg/String", "ros2msg", kStringSchema);
  const uint16_t a = w.add_channel(s, "/a", "cdr");
  expect_error([&] { w.write_message(1, 0, 0, 0, "", 0); }, path, "unknown channel id 1");
  w.write_message(a, 0, 500, 500, "", 0);
  w.write_message(a, 1, 500, 500, "", 0);  // the same time again is fine
  expect_error([&] { w.write_message(a, 2, 499, 499, "", 0); }, path,
               "channel /a: log time 499 ns is before the previous message's 500 ns");
  w.close();
  expect_error([&] { w.write_message(a, 3, 600, 600, "", 0); }, path, "write_message after close()");
  expect_error([&] { w.close(); }, path, "close after close()");

  WriterOptions bad;
  bad.compression = Compression::kZstd;
  bad.zstd_level = 99;
  expect_error([&] { w.open(path, bad); }, path, "zstd level 99 is outside");
  bad = {};
  bad.chunk_size_bytes = 0;
  expect_error([&] { w.open(path, bad); }, path, "chunk size of 0 bytes");
}

TEST_F(McapWriterTest, AtMost65535ChannelsAndSchemas) {
  McapWriter w;
  const std::string path = file("a.mcap");
  w.open(path);
  for (int i = 0; i < 65535; ++i) EXPECT_EQ(w.add_channel(0, "/c", "cdr"), i);
  expect_error([&] { w.add_channel(0, "/one_more", "cdr"); }, path, "channel /one_more: more than 65535 channels");
  for (int i = 0; i < 65535; ++i) EXPECT_EQ(w.add_schema("s", "ros2msg", ""), i + 1);
  expect_error([&] { w.add_schema("one_more", "ros2msg", ""); }, path, "schema one_more: more than 65535 schemas");
  w.close();
}

// A write that fails (here the file size limit, EFBIG) is an McapError naming the file, from
// the call that wrote; the .partial file keeps what was written. In a child process, whose limit
// is its own.
TEST_F(McapWriterTest, AFailedWriteIsAnError) {
  const std::string path = file("a.mcap");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{100000, 100000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int code = 1;
    try {
      McapWriter w;
      WriterOptions o;
      o.chunk_size_bytes = 10000;
      w.open(path, o);
      const uint16_t ch = w.add_channel(0, "/raw", "application/octet-stream");
      const std::string payload(1000, 'x');
      for (uint64_t t = 0; t < 1000; ++t) w.write_message(ch, 0, t, t, payload.data(), payload.size());
      w.close();
    } catch (const McapError& e) {
      const std::string what = e.what();
      code = what.find(path + ".partial: write failed: File too large") != std::string::npos ? 0 : 3;
      if (code != 0) std::fprintf(stderr, "unexpected message: %s\n", e.what());
    }
    std::_Exit(code);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: no error; 3: another message";
  EXPECT_FALSE(fs::exists(path));
  EXPECT_TRUE(fs::exists(path + ".partial"));
}

}  // namespace
}  // namespace hyperdog::mcap
