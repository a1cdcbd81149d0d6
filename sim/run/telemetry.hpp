#pragma once
// Telemetry: one CSV row per sample, written while the run goes into telemetry.csv.partial (a
// crash later keeps the rows there) and renamed to telemetry.csv when the run ends; the row
// layout (TelemetryLayout) says which columns a simulation has and fills them.

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/run/output_file.hpp"

namespace hyperdog::sim {

/// A CSV file with a fixed header, written as an OutputFile (PATH.partial until commit());
/// rows are filled column by column, then ended. Every write error is an OutputError.
class CsvWriter {
 public:
  CsvWriter() = default;
  /// Creates PATH.partial and writes the header. Throws OutputError if it cannot.
  void open(const std::string& path, const std::vector<std::string>& columns);
  bool is_open() const { return out_.is_open(); }
  size_t columns() const { return columns_; }
  /// Appends one value to the current row: its shortest round-trip decimal form (std::to_chars,
  /// "nan", "-nan", "inf", "-inf" for the non-finite). Each column keeps its last value's bits and
  /// text, so that a value as in the row before is copied, not formatted again.
  void add(double v) {
    if (col_ > 0) line_ += ',';
    if (col_ < cells_.size()) {
      Cell& c = cells_[col_];
      const auto bits = std::bit_cast<uint64_t>(v);
      if (c.size == 0 || c.bits != bits) {
        c.bits = bits;
        c.size = static_cast<uint8_t>(std::to_chars(c.text, c.text + sizeof c.text, v).ptr - c.text);
      }
      line_.append(c.text, c.size);
    } else {  // more values than columns: end_row() reports it
      char buf[32];
      line_.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
    }
    ++col_;
  }
  /// Writes the row; the number of values must match the header.
  void end_row();
  /// Writes the buffered rows to the file.
  void flush() { out_.flush(); }
  /// Flushes, syncs and renames PATH.partial to PATH: the file is complete.
  void commit() { out_.commit(); }
  /// Closes and removes PATH.partial: a run that could not start leaves no telemetry behind.
  void discard() { out_.discard(); }
  size_t rows() const { return rows_; }

 private:
  // One column's last value: its bits and text (at most 24 characters: "-2.2250738585072014e-308").
  struct Cell {
    uint64_t bits = 0;
    uint8_t size = 0;  // 0: no value yet
    char text[31] = {};
  };
  OutputFile out_;
  std::vector<Cell> cells_;  // per column
  std::string line_;
  size_t columns_ = 0;
  size_t col_ = 0;
  size_t rows_ = 0;
};

class ScenarioSim;

/// The telemetry columns of one simulation, fixed at its start: time, base pose and twist,
/// each moving joint's q, qd and tau, each foot's (ScenarioSim::feet()) position and contact force, and
/// with the twin its servos, paws and battery, with the controller its output, with an
/// external controller its protections (fw_current_latched, fw_rejected_commands,
/// fw_watchdog_resets, fw_thermal_load_max).
class TelemetryLayout {
 public:
  explicit TelemetryLayout(const ScenarioSim& sim);
  const std::vector<std::string>& columns() const { return columns_; }
  /// Appends one row: the simulation's state now, one value per column.
  void write(const ScenarioSim& sim, CsvWriter& csv) const;

 private:
  std::vector<std::string> columns_;
  std::vector<int> joints_;  // ModelSpec indices of the moving joints
  std::vector<int> feet_;    // ModelSpec indices of the feet
};

}  // namespace hyperdog::sim
