// CDR (XCDR1, little-endian) serializer.

#include "sim/mcap/cdr.hpp"

#include <limits>
#include <stdexcept>

namespace hyperdog::mcap {

void CdrWriter::begin() {
  // Encapsulation: CDR_LE (0x0001), options 0.
  buf_.assign(kHeaderBytes, 0);
  buf_[1] = 0x01;
}

void CdrWriter::write_count(size_t n) {
  if (n > std::numeric_limits<uint32_t>::max()) throw std::length_error("CDR sequence longer than 2^32 - 1");
  write_u32(static_cast<uint32_t>(n));
}

void CdrWriter::write_string(std::string_view s) {
  write_count(s.size() + 1);
  const size_t at = buf_.size();
  buf_.resize(at + s.size() + 1);  // the NUL is the resize's zero
  if (!s.empty()) std::memcpy(buf_.data() + at, s.data(), s.size());
}

void CdrWriter::write_f32_sequence(std::span<const float> v) {
  write_count(v.size());
  for (float x : v) write_f32(x);
}

void CdrWriter::write_f64_sequence(std::span<const double> v) {
  write_count(v.size());
  for (double x : v) write_f64(x);
}

void CdrWriter::write_i32_sequence(std::span<const int32_t> v) {
  write_count(v.size());
  for (int32_t x : v) write_i32(x);
}

void CdrWriter::write_f64_array(std::span<const double> v) {
  for (double x : v) write_f64(x);
}

}  // namespace hyperdog::mcap
