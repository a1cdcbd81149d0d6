// McapWriter: records encoded into reused buffers, chunks compressed with zstd's one-shot API,
// the file written with POSIX write(2) through a buffer, synced and renamed at close().

#include "sim/mcap/mcap_writer.hpp"

#include <fcntl.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include "sim/mcap/crc32.hpp"
#include "sim/mcap/records.hpp"

namespace hyperdog::mcap {
namespace {

// Little-endian appenders onto a byte buffer.
void put_u8(std::string& b, uint8_t v) {
  b.push_back(static_cast<char>(v));
}
void put_u16(std::string& b, uint16_t v) {
  const char bytes[2] = {static_cast<char>(v), static_cast<char>(v >> 8)};
  b.append(bytes, 2);
}
void put_u32(std::string& b, uint32_t v) {
  char bytes[4];
  for (int i = 0; i < 4; ++i) bytes[i] = static_cast<char>(v >> (8 * i));
  b.append(bytes, 4);
}
void put_u64(std::string& b, uint64_t v) {
  char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>(v >> (8 * i));
  b.append(bytes, 8);
}
void put_string(std::string& b, std::string_view s) {
  put_u32(b, static_cast<uint32_t>(s.size()));
  b.append(s);
}
void put_string_map(std::string& b, const std::map<std::string, std::string>& m) {
  uint64_t bytes = 0;
  for (const auto& [k, v] : m) bytes += 8 + k.size() + v.size();
  put_u32(b, static_cast<uint32_t>(bytes));
  for (const auto& [k, v] : m) {
    put_string(b, k);
    put_string(b, v);
  }
}
// Overwrites 8 bytes at AT with V (a record's content length, known once its content is in).
void patch_u64(std::string& b, size_t at, uint64_t v) {
  for (int i = 0; i < 8; ++i) b[at + i] = static_cast<char>(v >> (8 * i));
}

// A record into B: begin_record writes the opcode and a length placeholder, end_record fills it.
size_t begin_record(std::string& b, Opcode op) {
  put_u8(b, static_cast<uint8_t>(op));
  const size_t at = b.size();
  put_u64(b, 0);
  return at;
}
void end_record(std::string& b, size_t length_at) {
  patch_u64(b, length_at, b.size() - length_at - 8);
}

// A 32-bit length field (a string, map, schema data): more than 4 GiB cannot be written.
void check_u32_length(const std::string& file, const char* what, size_t size) {
  if (size > UINT32_MAX) throw McapError(file + ": " + what + " of " + std::to_string(size) + " bytes is over 4 GiB");
}

}  // namespace

struct McapWriter::Impl {
  struct Schema {
    std::string name, encoding, data;
  };
  struct Channel {
    uint16_t schema_id = 0;
    std::string topic, message_encoding;
    std::map<std::string, std::string> metadata;
    uint64_t messages = 0;
    uint64_t last_log_time_ns = 0;
    std::vector<uint64_t> index;  // this chunk's (log time, offset in the chunk's records) pairs
  };
  struct ChunkIndex {
    uint64_t start_ns, end_ns, offset, length;  // length: the whole chunk record
    std::vector<std::pair<uint16_t, uint64_t>> message_index_offsets;
    uint64_t message_index_length, compressed_size, uncompressed_size;
  };
  struct MetadataIndex {
    uint64_t offset, length;
    std::string name;
  };

  static constexpr size_t kWriteBufferBytes = 64 * 1024;
  static constexpr size_t kMaxIds = 65535;  // schema ids 1..65535, channel ids 0..65534

  std::string path;
  WriterOptions options;
  int fd = -1;
  bool failed = false;  // a write failed: the file is cut short, nothing more is written

  // The file: bytes emitted so far (offset of the next), the write buffer, the running CRCs.
  uint64_t offset = 0;
  std::string out;
  uint32_t data_crc = 0;
  uint32_t summary_crc = 0;
  bool in_summary = false;

  std::vector<Schema> schemas;    // id i + 1
  std::vector<Channel> channels;  // id i
  std::vector<ChunkIndex> chunk_indexes;
  std::vector<MetadataIndex> metadata_indexes;
  uint64_t messages = 0;
  uint64_t start_ns = 0, end_ns = 0;  // over every message

  // The current chunk: its uncompressed records, message time range, channels with messages.
  std::string chunk;
  uint64_t chunk_start_ns = 0, chunk_end_ns = 0;
  bool chunk_has_messages = false;
  std::vector<uint16_t> chunk_channels;
  std::string compressed;  // zstd's output, reused
  ZSTD_CCtx* zstd = nullptr;
  std::string record;  // a record written outside a chunk, reused

  ~Impl() {
    if (zstd != nullptr) ZSTD_freeCCtx(zstd);
  }

  [[noreturn]] void fail(const std::string& what, int error) {
    failed = true;
    out.clear();
    throw McapError(path + ".partial: " + what + ": " + std::strerror(error));
  }

  void require_open(const char* call) const {
    if (fd >= 0 && !failed) return;
    if (path.empty()) throw McapError(std::string("McapWriter: ") + call + " before open()");
    if (failed) throw McapError(path + ": " + call + " after a failed write");
    throw McapError(path + ": " + call + " after close()");
  }

  // Appends bytes to the file (through the buffer), into the CRC of the section they belong to.
  void emit(const void* data, size_t size) {
    if (in_summary)
      summary_crc = crc32_update(summary_crc, data, size);
    else
      data_crc = crc32_update(data_crc, data, size);
    offset += size;
    if (out.size() + size > kWriteBufferBytes) {
      write_out();
      if (size >= kWriteBufferBytes) {
        write_fd(static_cast<const char*>(data), size);
        return;
      }
    }
    out.append(static_cast<const char*>(data), size);
  }
  void emit(const std::string& bytes) { emit(bytes.data(), bytes.size()); }

  void write_out() {
    if (out.empty()) return;
    write_fd(out.data(), out.size());
    out.clear();
  }

  void write_fd(const char* data, size_t size) {
    while (size > 0) {
      const ssize_t n = ::write(fd, data, size);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) fail("write failed", n < 0 ? errno : ENOSPC);  // a write of 0 bytes: no room
      data += n;
      size -= static_cast<size_t>(n);
    }
  }

  // The current chunk as a Chunk record, then one MessageIndex per channel with messages in it.
  void close_chunk() {
    if (chunk.empty()) return;
    const uint32_t crc = crc32_update(0, chunk.data(), chunk.size());
    const char* records = chunk.data();
    size_t records_size = chunk.size();
    std::string_view compression;
    if (options.compression == Compression::kZstd) {
      if (zstd == nullptr) zstd = ZSTD_createCCtx();
      if (zstd == nullptr) throw McapError(path + ": zstd cannot allocate a compression context");
      compressed.resize(ZSTD_compressBound(chunk.size()));
      const size_t n =
          ZSTD_compressCCtx(zstd, compressed.data(), compressed.size(), chunk.data(), chunk.size(), options.zstd_level);
      if (ZSTD_isError(n)) throw McapError(path + ": zstd compression failed: " + ZSTD_getErrorName(n));
      records = compressed.data();
      records_size = n;
      compression = "zstd";
    }

    ChunkIndex index{};
    index.start_ns = chunk_has_messages ? chunk_start_ns : 0;
    index.end_ns = chunk_has_messages ? chunk_end_ns : 0;
    index.offset = offset;
    index.compressed_size = records_size;
    index.uncompressed_size = chunk.size();
    record.clear();
    const size_t length_at = begin_record(record, Opcode::kChunk);
    put_u64(record, index.start_ns);
    put_u64(record, index.end_ns);
    put_u64(record, chunk.size());
    put_u32(record, crc);
    put_string(record, compression);
    put_u64(record, records_size);
    patch_u64(record, length_at, record.size() - length_at - 8 + records_size);
    emit(record);
    emit(records, records_size);
    index.length = offset - index.offset;

    // Message indexes in channel id order, each pair (log time, offset) in the order written.
    std::sort(chunk_channels.begin(), chunk_channels.end());
    const uint64_t indexes_start = offset;
    index.message_index_offsets.reserve(chunk_channels.size());
    for (const uint16_t id : chunk_channels) {
      Channel& c = channels[id];
      index.message_index_offsets.emplace_back(id, offset);
      record.clear();
      const size_t at = begin_record(record, Opcode::kMessageIndex);
      put_u16(record, id);
      put_u32(record, static_cast<uint32_t>(c.index.size() * 8));
      for (const uint64_t v : c.index) put_u64(record, v);
      end_record(record, at);
      emit(record);
      c.index.clear();
    }
    index.message_index_length = offset - indexes_start;
    chunk_indexes.push_back(std::move(index));

    chunk.clear();
    chunk_channels.clear();
    chunk_has_messages = false;
  }
};

McapWriter::McapWriter() : impl_(std::make_unique<Impl>()) {}

McapWriter::~McapWriter() {
  Impl& w = *impl_;
  if (w.fd < 0) return;
  // Keep what can still be written: complete chunks, readable by a streaming reader.
  try {
    if (!w.failed) {
      w.close_chunk();
      w.write_out();
    }
  } catch (const McapError&) {
  }
  ::close(w.fd);
}

void McapWriter::open(const std::string& path, const WriterOptions& options) {
  if (is_open()) throw McapError(impl_->path + ": open(" + path + ") while it is still open");
  if (options.chunk_size_bytes == 0) throw McapError(path + ": chunk size of 0 bytes");
  if (options.compression == Compression::kZstd &&
      (options.zstd_level < ZSTD_minCLevel() || options.zstd_level > ZSTD_maxCLevel()))
    throw McapError(path + ": zstd level " + std::to_string(options.zstd_level) + " is outside " +
                    std::to_string(ZSTD_minCLevel()) + ".." + std::to_string(ZSTD_maxCLevel()));
  if (impl_->fd >= 0) ::close(impl_->fd);  // a writer left after a failed write
  impl_ = std::make_unique<Impl>();
  Impl& w = *impl_;
  w.path = path;
  w.options = options;
  // Room for a full chunk and its largest message without growing while it fills.
  w.chunk.reserve(std::min<uint64_t>(options.chunk_size_bytes, 64u << 20) + 4096);
  w.out.reserve(Impl::kWriteBufferBytes);

  const std::string partial = path + ".partial";
  w.fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (w.fd < 0) throw McapError(partial + ": cannot create: " + std::strerror(errno));

  w.emit(kMagic.data(), kMagic.size());
  check_u32_length(path, "header profile", options.profile.size());
  check_u32_length(path, "header library", options.library.size());
  w.record.clear();
  const size_t at = begin_record(w.record, Opcode::kHeader);
  put_string(w.record, options.profile);
  put_string(w.record, options.library);
  end_record(w.record, at);
  w.emit(w.record);
}

bool McapWriter::is_open() const {
  return impl_->fd >= 0 && !impl_->failed;
}

uint16_t McapWriter::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  Impl& w = *impl_;
  w.require_open("add_schema");
  if (w.schemas.size() >= Impl::kMaxIds) throw McapError(w.path + ": schema " + name + ": more than 65535 schemas");
  check_u32_length(w.path, "schema data", data.size());
  w.schemas.push_back({name, encoding, data});
  const auto id = static_cast<uint16_t>(w.schemas.size());
  // In the data section before any channel that uses it.
  const size_t at = begin_record(w.chunk, Opcode::kSchema);
  put_u16(w.chunk, id);
  put_string(w.chunk, name);
  put_string(w.chunk, encoding);
  put_string(w.chunk, data);
  end_record(w.chunk, at);
  return id;
}

uint16_t McapWriter::add_channel(uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                 const std::map<std::string, std::string>& metadata) {
  Impl& w = *impl_;
  w.require_open("add_channel");
  if (schema_id > w.schemas.size())
    throw McapError(w.path + ": channel " + topic + ": unknown schema id " + std::to_string(schema_id) + " (" +
                    std::to_string(w.schemas.size()) + " schemas)");
  if (w.channels.size() >= Impl::kMaxIds) throw McapError(w.path + ": channel " + topic + ": more than 65535 channels");
  Impl::Channel c;
  c.schema_id = schema_id;
  c.topic = topic;
  c.message_encoding = message_encoding;
  c.metadata = metadata;
  w.channels.push_back(std::move(c));
  const auto id = static_cast<uint16_t>(w.channels.size() - 1);
  // In the data section (the current chunk) before the channel's first message.
  const size_t at = begin_record(w.chunk, Opcode::kChannel);
  put_u16(w.chunk, id);
  put_u16(w.chunk, schema_id);
  put_string(w.chunk, topic);
  put_string(w.chunk, message_encoding);
  put_string_map(w.chunk, metadata);
  end_record(w.chunk, at);
  return id;
}

void McapWriter::write_message(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns, uint64_t publish_time_ns,
                               const void* data, size_t size) {
  Impl& w = *impl_;
  w.require_open("write_message");
  if (channel_id >= w.channels.size())
    throw McapError(w.path + ": message on unknown channel id " + std::to_string(channel_id) + " (" +
                    std::to_string(w.channels.size()) + " channels)");
  Impl::Channel& c = w.channels[channel_id];
  if (c.messages > 0 && log_time_ns < c.last_log_time_ns)
    throw McapError(w.path + ": channel " + c.topic + ": log time " + std::to_string(log_time_ns) +
                    " ns is before the previous message's " + std::to_string(c.last_log_time_ns) + " ns");

  // The message record into the chunk, and its place into the channel's message index.
  if (c.index.empty()) w.chunk_channels.push_back(channel_id);
  c.index.push_back(log_time_ns);
  c.index.push_back(w.chunk.size());
  put_u8(w.chunk, static_cast<uint8_t>(Opcode::kMessage));
  put_u64(w.chunk, 2 + 4 + 8 + 8 + size);
  put_u16(w.chunk, channel_id);
  put_u32(w.chunk, sequence);
  put_u64(w.chunk, log_time_ns);
  put_u64(w.chunk, publish_time_ns);
  w.chunk.append(static_cast<const char*>(data), size);

  // Time ranges and counts: of the chunk, the channel, the file.
  if (!w.chunk_has_messages) {
    w.chunk_start_ns = w.chunk_end_ns = log_time_ns;
    w.chunk_has_messages = true;
  }
  w.chunk_start_ns = std::min(w.chunk_start_ns, log_time_ns);
  w.chunk_end_ns = std::max(w.chunk_end_ns, log_time_ns);
  if (w.messages == 0) w.start_ns = w.end_ns = log_time_ns;
  w.start_ns = std::min(w.start_ns, log_time_ns);
  w.end_ns = std::max(w.end_ns, log_time_ns);
  c.last_log_time_ns = log_time_ns;
  ++c.messages;
  ++w.messages;

  if (w.chunk.size() >= w.options.chunk_size_bytes) w.close_chunk();
}

void McapWriter::write_metadata(const std::string& name, const std::map<std::string, std::string>& entries) {
  Impl& w = *impl_;
  w.require_open("write_metadata");
  // Outside any chunk (the format allows no metadata inside one), indexed from the summary.
  w.record.clear();
  const size_t at = begin_record(w.record, Opcode::kMetadata);
  put_string(w.record, name);
  put_string_map(w.record, entries);
  end_record(w.record, at);
  w.metadata_indexes.push_back({w.offset, w.record.size(), name});
  w.emit(w.record);
}

void McapWriter::flush() {
  Impl& w = *impl_;
  w.require_open("flush");
  w.close_chunk();
  w.write_out();
}

void McapWriter::close() {
  Impl& w = *impl_;
  w.require_open("close");
  w.close_chunk();

  // Data end: the CRC of every byte before it, magic included.
  std::string& r = w.record;
  r.clear();
  size_t at = begin_record(r, Opcode::kDataEnd);
  put_u32(r, w.data_crc);
  end_record(r, at);
  w.emit(r);

  // The summary, one group of records per opcode, each group's place kept for its offset.
  const uint64_t summary_start = w.offset;
  w.in_summary = true;
  struct Group {
    Opcode op;
    uint64_t start, length;
  };
  std::vector<Group> groups;
  auto emit_group = [&](Opcode op, const std::string& bytes) {
    if (bytes.empty()) return;
    groups.push_back({op, w.offset, bytes.size()});
    w.emit(bytes);
  };

  r.clear();
  for (size_t i = 0; i < w.schemas.size(); ++i) {
    const Impl::Schema& s = w.schemas[i];
    at = begin_record(r, Opcode::kSchema);
    put_u16(r, static_cast<uint16_t>(i + 1));
    put_string(r, s.name);
    put_string(r, s.encoding);
    put_string(r, s.data);
    end_record(r, at);
  }
  emit_group(Opcode::kSchema, r);

  r.clear();
  for (size_t i = 0; i < w.channels.size(); ++i) {
    const Impl::Channel& c = w.channels[i];
    at = begin_record(r, Opcode::kChannel);
    put_u16(r, static_cast<uint16_t>(i));
    put_u16(r, c.schema_id);
    put_string(r, c.topic);
    put_string(r, c.message_encoding);
    put_string_map(r, c.metadata);
    end_record(r, at);
  }
  emit_group(Opcode::kChannel, r);

  r.clear();
  at = begin_record(r, Opcode::kStatistics);
  put_u64(r, w.messages);
  put_u16(r, static_cast<uint16_t>(w.schemas.size()));
  put_u32(r, static_cast<uint32_t>(w.channels.size()));
  put_u32(r, 0);  // attachments
  put_u32(r, static_cast<uint32_t>(w.metadata_indexes.size()));
  put_u32(r, static_cast<uint32_t>(w.chunk_indexes.size()));
  put_u64(r, w.start_ns);
  put_u64(r, w.end_ns);
  put_u32(r, static_cast<uint32_t>(w.channels.size() * (2 + 8)));
  for (size_t i = 0; i < w.channels.size(); ++i) {
    put_u16(r, static_cast<uint16_t>(i));
    put_u64(r, w.channels[i].messages);
  }
  end_record(r, at);
  emit_group(Opcode::kStatistics, r);

  r.clear();
  for (const Impl::ChunkIndex& c : w.chunk_indexes) {
    at = begin_record(r, Opcode::kChunkIndex);
    put_u64(r, c.start_ns);
    put_u64(r, c.end_ns);
    put_u64(r, c.offset);
    put_u64(r, c.length);
    put_u32(r, static_cast<uint32_t>(c.message_index_offsets.size() * (2 + 8)));
    for (const auto& [id, offset] : c.message_index_offsets) {
      put_u16(r, id);
      put_u64(r, offset);
    }
    put_u64(r, c.message_index_length);
    put_string(r, w.options.compression == Compression::kZstd ? "zstd" : "");
    put_u64(r, c.compressed_size);
    put_u64(r, c.uncompressed_size);
    end_record(r, at);
  }
  emit_group(Opcode::kChunkIndex, r);

  r.clear();
  for (const Impl::MetadataIndex& m : w.metadata_indexes) {
    at = begin_record(r, Opcode::kMetadataIndex);
    put_u64(r, m.offset);
    put_u64(r, m.length);
    put_string(r, m.name);
    end_record(r, at);
  }
  emit_group(Opcode::kMetadataIndex, r);

  // Summary offsets, then the footer: its CRC covers the summary and the footer up to itself.
  const uint64_t summary_offset_start = w.offset;
  r.clear();
  for (const Group& g : groups) {
    at = begin_record(r, Opcode::kSummaryOffset);
    put_u8(r, static_cast<uint8_t>(g.op));
    put_u64(r, g.start);
    put_u64(r, g.length);
    end_record(r, at);
  }
  w.emit(r);
  r.clear();
  at = begin_record(r, Opcode::kFooter);
  put_u64(r, summary_start);
  put_u64(r, summary_offset_start);
  patch_u64(r, at, kFooterContentBytes);
  w.emit(r);
  r.clear();
  put_u32(r, w.summary_crc);
  r.append(kMagic);
  w.emit(r);
  w.write_out();

  // Synced, closed, renamed: PATH appears only complete.
  if (::fsync(w.fd) != 0 && errno != EINVAL) w.fail("write failed (fsync)", errno);
  const int fd = w.fd;
  w.fd = -1;
  if (::close(fd) != 0) {
    w.failed = true;
    throw McapError(w.path + ".partial: write failed (close): " + std::strerror(errno));
  }
  const std::string partial = w.path + ".partial";
  if (std::rename(partial.c_str(), w.path.c_str()) != 0)
    throw McapError(w.path + ": cannot rename " + partial + " to it: " + std::strerror(errno));
}

uint64_t McapWriter::messages() const {
  return impl_->messages;
}
uint64_t McapWriter::chunks() const {
  return impl_->chunk_indexes.size();
}
uint64_t McapWriter::bytes_written() const {
  return impl_->offset;
}
const std::string& McapWriter::path() const {
  return impl_->path;
}

}  // namespace hyperdog::mcap
