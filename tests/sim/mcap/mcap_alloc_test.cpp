// write_message allocates nothing once the chunk's buffers have grown: none while a chunk
// fills, and a bounded few per chunk closed (its index entry), with and without zstd.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "sim/mcap/mcap_writer.hpp"
#include "tests/common/alloc_guard.hpp"
#include "tests/sim/mcap/mcap_test_files.hpp"

namespace hyperdog::mcap {
namespace {

using hyperdog::test::LimitMalloc;
namespace fs = std::filesystem;

void check_allocations(Compression compression) {
  const fs::path path = fs::temp_directory_path() / ("hyperdog_mcap_alloc_" + std::to_string(::getpid()) + ".mcap");
  McapWriter w;
  WriterOptions o;
  o.compression = compression;
  o.chunk_size_bytes = 16 * 1024;
  w.open(path.string(), o);
  const uint16_t schema = w.add_schema("std_msgs/msg/String", "ros2msg", test::kStringSchema);
  const uint16_t a = w.add_channel(schema, "/a", "cdr"), b = w.add_channel(schema, "/b", "cdr");
  const std::string payload = test::Cdr().str(std::string(100, 'x')).bytes();  // 112 bytes
  uint64_t t = 0;
  auto write = [&](int n) {
    for (int i = 0; i < n; ++i, ++t) {
      w.write_message(a, 0, t, t, payload.data(), payload.size());
      w.write_message(b, 0, t, t, payload.data(), payload.size());
    }
  };
  // Warm-up: two chunks, so every buffer has held a full chunk.
  while (w.chunks() < 2) write(1);
  write(1);  // the third chunk started
  {
    LimitMalloc none;  // 10 of the ~60 steps a chunk holds: no chunk closes
    write(10);
  }
  EXPECT_EQ(w.chunks(), 2u);
  const uint64_t before = w.chunks();
  {
    LimitMalloc per_chunk({.max_num_allocations = 2 * 20});  // the chunk index and its map, ~20 chunks
    write(1200);
  }
  EXPECT_GE(w.chunks() - before, 15u);
  w.close();
  fs::remove(path);
}

TEST(McapAlloc, WriteMessageAllocatesNothingPerMessage) {
  check_allocations(Compression::kNone);
}
TEST(McapAlloc, WriteMessageAllocatesNothingPerMessageWithZstd) {
  check_allocations(Compression::kZstd);
}

}  // namespace
}  // namespace hyperdog::mcap
