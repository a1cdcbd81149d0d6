// OutputFile: POSIX write(2) with a buffer, fsync and rename(2); every failure names the file.

#include "sim/run/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace hyperdog::sim {

OutputFile::~OutputFile() {
  if (fd_ < 0) return;
  // Keep what can still be written: the .partial file holds every row up to here.
  if (!buffer_.empty()) (void)::write(fd_, buffer_.data(), buffer_.size());
  ::close(fd_);
}

void OutputFile::open(std::string path) {
  if (fd_ >= 0) discard();
  path_ = std::move(path);
  written_ = 0;
  buffer_.clear();
  buffer_.reserve(kBufferBytes);
  const std::string partial = partial_path();
  fd_ = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail(partial + ": cannot create", errno);
}

void OutputFile::write(std::string_view bytes) {
  if (fd_ < 0) throw OutputError(path_ + ": write to a file that is not open");
  if (buffer_.size() + bytes.size() > kBufferBytes) {
    flush();
    if (bytes.size() >= kBufferBytes) {
      write_out(bytes.data(), bytes.size());
      return;
    }
  }
  buffer_.append(bytes);
}

void OutputFile::flush() {
  if (fd_ < 0 || buffer_.empty()) return;
  write_out(buffer_.data(), buffer_.size());
  buffer_.clear();
}

void OutputFile::write_out(const char* data, size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd_, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;  // a write of 0 bytes: no room
      buffer_.clear();                           // what failed is not written again by the destructor
      fail(path_ + ": write failed", error);
    }
    data += n;
    size -= static_cast<size_t>(n);
    written_ += static_cast<size_t>(n);
  }
}

void OutputFile::commit() {
  if (fd_ < 0) throw OutputError(path_ + ": commit of a file that is not open");
  flush();
  // A file system without fsync (EINVAL) has nothing more to write out.
  if (::fsync(fd_) != 0 && errno != EINVAL) fail(path_ + ": write failed (fsync)", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(path_ + ": write failed (close)", errno);
  if (std::rename(partial_path().c_str(), path_.c_str()) != 0)
    fail(path_ + ": cannot rename " + partial_path() + " to it", errno);
}

void OutputFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
  ::unlink(partial_path().c_str());
}

void OutputFile::fail(const std::string& what, int error) {
  std::string msg = what + ": " + std::strerror(error);
  if (written_ > 0) msg += " (the " + std::to_string(written_) + " bytes written before are in " + partial_path() + ")";
  throw OutputError(msg);
}

void write_file_atomically(const std::string& path, std::string_view text) {
  OutputFile f(path);
  try {
    f.write(text);
    f.commit();
  } catch (const OutputError&) {
    f.discard();  // a cut-off copy of text kept in memory is of no use
    throw;
  }
}

}  // namespace hyperdog::sim
