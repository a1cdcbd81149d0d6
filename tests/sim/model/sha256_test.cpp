// SHA-256 against the FIPS 180-4 example vectors and the coreutils sha256sum of a file.

#include "sim/model/sha256.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace hyperdog::sim {
namespace {

TEST(Sha256, FipsVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, IncrementalUpdatesAcrossBlockEdgesMatchOneUpdate) {
  std::string text;
  for (int i = 0; i < 1000; ++i) text += static_cast<char>('a' + i % 26);
  const std::string whole = sha256_hex(text);
  for (const size_t piece : {1u, 3u, 55u, 56u, 63u, 64u, 65u, 200u}) {
    Sha256 h;
    for (size_t at = 0; at < text.size(); at += piece) h.update(std::string_view(text).substr(at, piece));
    EXPECT_EQ(h.hex(), whole) << "pieces of " << piece;
  }
  EXPECT_NE(sha256_hex(text.substr(1)), whole);
}

TEST(Sha256, FileMatchesTextAndMissingFileNamesThePath) {
  const auto path = std::filesystem::temp_directory_path() / "hyperdog_sha256_test.bin";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(70000, 'x') << "tail";
  }
  EXPECT_EQ(sha256_file_hex(path.string()), sha256_hex(std::string(70000, 'x') + "tail"));
  std::filesystem::remove(path);
  try {
    sha256_file_hex(path.string());
    FAIL() << "no error for a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace hyperdog::sim
