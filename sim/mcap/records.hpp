#pragma once
// The MCAP format's constants (format version 0): the magic that opens and closes a file and
// the record opcodes. Every record is opcode (uint8), content length (uint64, little-endian),
// content; strings are a uint32 byte length then the bytes, maps a uint32 byte length then
// their entries, all integers little-endian.

#include <cstdint>
#include <string_view>

namespace hyperdog::mcap {

/// The 8 bytes at the start and at the end of every MCAP file.
inline constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};

enum class Opcode : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

/// Opcode and content length: the bytes before every record's content.
inline constexpr uint64_t kRecordPrefixBytes = 1 + 8;
/// The footer record's content: summary start, summary offset start (uint64 each), summary CRC.
inline constexpr uint64_t kFooterContentBytes = 8 + 8 + 4;

}  // namespace hyperdog::mcap
