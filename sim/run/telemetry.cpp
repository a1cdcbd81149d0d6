// CSV telemetry writer.

#include "sim/run/telemetry.hpp"

#include <stdexcept>

namespace hyperdog::sim {

bool CsvWriter::open(const std::string& path, const std::vector<std::string>& columns) {
  out_.open(path, std::ios::binary | std::ios::trunc);
  if (!out_) return false;
  columns_ = columns.size();
  for (size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
  line_.reserve(32 * columns_);
  return static_cast<bool>(out_);
}

void CsvWriter::end_row() {
  if (col_ != columns_)
    throw std::logic_error("telemetry row has " + std::to_string(col_) + " values for " + std::to_string(columns_) + " columns");
  line_ += '\n';
  out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  line_.clear();
  col_ = 0;
  ++rows_;
  // Keep what is written on disk at a steady pace, so a crash loses little.
  if (rows_ % 256 == 0) out_.flush();
}

}  // namespace hyperdog::sim
