// CRC-32: the check value of the standard, a bitwise reference over every length and alignment
// of the sliced loop, and composition of updates.

#include "sim/mcap/crc32.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

namespace hyperdog::mcap {
namespace {

// One bit at a time, straight from the definition (reflected 0xEDB88320, inverted in and out).
uint32_t crc32_bitwise(const std::string& s) {
  uint32_t c = 0xFFFFFFFFu;
  for (const char ch : s) {
    c ^= static_cast<unsigned char>(ch);
    for (int bit = 0; bit < 8; ++bit) c = (c & 1) ? (c >> 1) ^ 0xEDB88320u : c >> 1;
  }
  return ~c;
}

TEST(Crc32, CheckValueOfTheStandard) {
  EXPECT_EQ(crc32_update(0, "123456789", 9), 0xCBF43926u);
  EXPECT_EQ(crc32_update(0, "", 0), 0u);
  EXPECT_EQ(crc32_update(0, "a", 1), 0xE8B7BE43u);
}

TEST(Crc32, MatchesTheBitwiseDefinitionAtEveryLengthAndOffset) {
  std::mt19937 rng(16);
  std::string bytes(300, '\0');
  for (char& b : bytes) b = static_cast<char>(rng());
  for (size_t offset = 0; offset < 4; ++offset)
    for (size_t n = 0; n + offset <= bytes.size(); n += (n < 40 ? 1 : 37)) {
      const std::string part = bytes.substr(offset, n);
      ASSERT_EQ(crc32_update(0, part.data(), part.size()), crc32_bitwise(part))
          << "offset " << offset << " length " << n;
    }
}

TEST(Crc32, UpdatesCompose) {
  const std::string a = "\x89MCAP0\r\n", b = "the rest of a file";
  const std::string ab = a + b;
  EXPECT_EQ(crc32_update(crc32_update(0, a.data(), a.size()), b.data(), b.size()),
            crc32_update(0, ab.data(), ab.size()));
}

}  // namespace
}  // namespace hyperdog::mcap
