#pragma once
// An output file written so that a crash never leaves one that looks complete: the bytes go to
// PATH.partial, and only commit() (flush, fsync, rename) makes PATH. A failed write (a full file
// system, EIO, a file size limit) is an OutputError naming the file, at the first write that fails.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hyperdog::sim {

/// A file that cannot be created, written or committed: bad output (exit code 2).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputFile {
 public:
  OutputFile() = default;
  /// Creates (truncates) PATH.partial. Throws OutputError if it cannot.
  explicit OutputFile(std::string path) { open(std::move(path)); }
  /// Closes the file; without commit() it stays PATH.partial, with what was written.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  /// Creates (truncates) PATH.partial. Throws OutputError if it cannot.
  void open(std::string path);
  bool is_open() const { return fd_ >= 0; }
  /// Appends bytes; they reach the file when the buffer fills, at flush() or commit(). Throws
  /// OutputError if a write fails.
  void write(std::string_view bytes);
  /// Writes the buffered bytes to the file. Throws OutputError if the write fails.
  void flush();
  /// Flushes, syncs to the disk, closes and renames PATH.partial to PATH (replacing an earlier
  /// PATH at once). Throws OutputError if any of them fails; PATH.partial is then kept.
  void commit();
  /// Closes and removes PATH.partial (a probe of a folder, or output no longer wanted).
  void discard();

  const std::string& path() const { return path_; }  // the final name
  std::string partial_path() const { return path_ + ".partial"; }
  size_t bytes_written() const { return written_; }  // reached the file so far

 private:
  [[noreturn]] void fail(const std::string& what, int error);  // "WHAT: strerror"
  void write_out(const char* data, size_t size);

  static constexpr size_t kBufferBytes = 64 * 1024;
  std::string path_;
  std::string buffer_;
  int fd_ = -1;
  size_t written_ = 0;
};

/// Writes `text` to PATH as one committed OutputFile. Throws OutputError, leaving no PATH.partial.
void write_file_atomically(const std::string& path, std::string_view text);

}  // namespace hyperdog::sim
