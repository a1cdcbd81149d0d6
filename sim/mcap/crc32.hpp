#pragma once
// CRC-32 as MCAP (and zlib, PNG, Ethernet) use it: reflected polynomial 0xEDB88320, initial
// value and final XOR 0xFFFFFFFF. "123456789" gives 0xCBF43926.

#include <cstddef>
#include <cstdint>

namespace hyperdog::mcap {

/// The CRC-32 of `crc`'s bytes followed by SIZE bytes at DATA: crc32_update(0, ...) starts a
/// new one, and crc32_update(crc32_update(0, a), b) is the CRC of a then b.
uint32_t crc32_update(uint32_t crc, const void* data, size_t size);

}  // namespace hyperdog::mcap
