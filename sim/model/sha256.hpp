#pragma once
// SHA-256 (FIPS 180-4) of bytes, strings and files: the digests that tie a result to the model
// file, the parameter set and the firmware build it came from.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace hyperdog::sim {

/// Incremental SHA-256: update() any number of times, then hex() or digest() once.
class Sha256 {
 public:
  Sha256();
  void update(const void* data, size_t size);
  void update(std::string_view text) { update(text.data(), text.size()); }
  /// The 32-byte digest; the object is finished afterwards (no further update()).
  std::array<uint8_t, 32> digest();
  /// The digest as 64 lower-case hex digits.
  std::string hex();

 private:
  void block(const uint8_t* p);
  std::array<uint32_t, 8> h_{};
  std::array<uint8_t, 64> buf_{};
  size_t buf_len_ = 0;
  uint64_t total_bytes_ = 0;
};

/// SHA-256 of `text`, 64 hex digits.
std::string sha256_hex(std::string_view text);

/// SHA-256 of the file's bytes, 64 hex digits. Throws std::runtime_error naming the file when
/// it cannot be read.
std::string sha256_file_hex(const std::string& path);

}  // namespace hyperdog::sim
