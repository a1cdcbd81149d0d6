#pragma once
// An MCAP file writer (the log format Foxglove and `ros2 bag` read): header, schemas,
// channels and messages in chunks (optionally zstd-compressed), each chunk followed by its
// message indexes; then the summary section (schemas, channels, statistics, chunk indexes,
// metadata indexes), the summary offsets and the footer, with the CRC-32 of every chunk, of the
// data section and of the summary. Generic: it knows nothing of the robot; messages are opaque
// bytes. The file is PATH.partial until close() renames it to PATH (README.md: the layout).

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace hyperdog::mcap {

/// A file that could not be written, or a call out of order; the message names the file.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class Compression { kNone, kZstd };

struct WriterOptions {
  std::string profile = "ros2";           // the header's profile
  std::string library = "hyperdog-twin";  // the header's library
  Compression compression = Compression::kNone;
  int zstd_level = 3;  // zstd's compression level (1 fastest .. 19), for Compression::kZstd
  /// A chunk is closed once its uncompressed records reach this many bytes.
  uint64_t chunk_size_bytes = 1 << 20;
};

class McapWriter {
 public:
  McapWriter();
  /// An open writer writes its current chunk (errors are lost then) and leaves PATH.partial
  /// without a summary: readable by a streaming reader, never mistaken for a finished file.
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Creates PATH.partial and writes the magic and the header. Throws McapError.
  void open(const std::string& path, const WriterOptions& options = {});
  bool is_open() const;

  /// Registers a schema (e.g. name "sensor_msgs/msg/Imu", encoding "ros2msg", data the
  /// concatenated message definitions); returns its id (1, 2, ...). Throws McapError past 65535.
  uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// Registers a channel on a schema (e.g. topic "/imu/data", message encoding "cdr"; schema id 0:
  /// none); returns its id (0, 1, ...). Throws McapError for an unknown schema or past 65535.
  uint16_t add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                       const std::map<std::string, std::string>& metadata = {});
  /// Appends one message; log times of a channel never decrease (McapError if they do, or for an
  /// unknown channel). Allocates nothing once the chunk buffers have grown to their size.
  void write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                     const void* data, size_t size);
  /// A metadata record (name and key/value pairs), indexed in the summary.
  void write_metadata(const std::string& name, const std::map<std::string, std::string>& entries);
  /// Writes any records buffered in the current chunk as a chunk and flushes the file, so a crash
  /// later keeps everything written so far readable by a streaming reader.
  void flush();
  /// Closes the last chunk, writes the data end, the summary, the summary offsets and the
  /// footer, syncs, and renames PATH.partial to PATH. Throws McapError.
  void close();

  uint64_t messages() const;        // written so far
  uint64_t chunks() const;          // closed so far
  uint64_t bytes_written() const;   // reached the file or its write buffer so far
  const std::string& path() const;  // the final name (PATH), empty before open()

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::mcap
