// The telemetry CSV writer: every value as std::to_chars writes it (shortest round-trip), the
// same text whether or not the column's value repeats, and a row of the wrong width refused.

#include "sim/run/telemetry.hpp"
#include "tests/common/test_files.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace hyperdog::sim {
namespace {

using hyperdog::test::read_file;

namespace fs = std::filesystem;

std::string chars(double v) {
  char buf[64];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// Writes `rows` (each `width` values) and returns the file's text.
std::string write_csv(const std::string& name, const std::vector<std::vector<double>>& rows, size_t width) {
  const fs::path path = fs::temp_directory_path() / ("hyperdog_telemetry_test_" + name + ".csv");
  std::vector<std::string> columns;
  for (size_t i = 0; i < width; ++i) columns.push_back(std::string("c").append(std::to_string(i)));
  CsvWriter csv;
  csv.open(path.string(), columns);
  for (const std::vector<double>& row : rows) {
    for (double v : row) csv.add(v);
    csv.end_row();
  }
  csv.commit();
  const std::string text = read_file(path);
  fs::remove(path);
  return text;
}

// The text the rows must give: the header, then each value as std::to_chars writes it.
std::string expected(const std::vector<std::vector<double>>& rows, size_t width) {
  std::string s;
  for (size_t i = 0; i < width; ++i) {
    s += i ? ",c" : "c";
    s += std::to_string(i);
  }
  s += '\n';
  for (const std::vector<double>& row : rows) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) s += ',';
      s += chars(row[i]);
    }
    s += '\n';
  }
  return s;
}

const double kInf = std::numeric_limits<double>::infinity();
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// The edge cases of the format, each in a row of its own column and then repeated.
TEST(CsvWriter, EdgeCasesAsToChars) {
  const std::vector<double> edge = {0.0,
                                    -0.0,
                                    1.0,
                                    -1.0,
                                    0.1,
                                    1e-7,
                                    123456.0,
                                    1e5,
                                    9999.0,
                                    1e16,
                                    1e22,
                                    1e23,
                                    5e-324,
                                    std::numeric_limits<double>::min(),
                                    -std::numeric_limits<double>::max(),
                                    0.30000000000000004,
                                    kInf,
                                    -kInf,
                                    kNaN,
                                    -kNaN,
                                    9.290000000000001};
  const std::vector<std::vector<double>> rows = {edge, edge, edge};
  EXPECT_EQ(write_csv("edge", rows, edge.size()), expected(rows, edge.size()));
  // The format as the files have it: "-0", "nan", "-nan", "inf", "1e+05", "1e+16".
  EXPECT_EQ(chars(-0.0), "-0");
  EXPECT_EQ(chars(kNaN), "nan");
  EXPECT_EQ(chars(-kNaN), "-nan");
  EXPECT_EQ(chars(-kInf), "-inf");
  EXPECT_EQ(chars(1e5), "1e+05");
  EXPECT_EQ(chars(1e16), "1e+16");
  EXPECT_EQ(chars(9999.0), "9999");
}

// Random bit patterns (every exponent, subnormals, NaN payloads) and telemetry-like values, with
// columns that repeat, alternate and change: the same text as std::to_chars, and each value
// read back (strtod) to the same bits, against printf's %.17g as the independent oracle.
TEST(CsvWriter, RandomValuesRepeatedOrNotAsToCharsAndRoundTrip) {
  std::mt19937_64 g(7);
  std::normal_distribution<double> normal(0.0, 0.3);
  constexpr size_t kWidth = 12;
  std::vector<std::vector<double>> rows;
  std::vector<double> row(kWidth, 0.0);
  for (int r = 0; r < 3000; ++r) {
    for (size_t c = 0; c < kWidth; ++c) {
      if (c < 4)
        row[c] = std::bit_cast<double>(g());  // any bits, new every row
      else if (c < 7)
        row[c] = normal(g);  // telemetry-like
      else if (c < 9)
        row[c] = (r / 3) % 2 ? -0.0 : 0.0;  // repeats, then flips sign
      else if (c == 9)
        row[c] = r % 2 ? kNaN : 1.0;  // alternates
      else if (c == 10 && r % 5 == 0)
        row[c] = normal(g);  // held for five rows
      else if (c == 11)
        row[c] = std::ldexp(1.0, r % 2100 - 1075);  // every power of two
    }
    rows.push_back(row);
  }
  const std::string text = write_csv("random", rows, kWidth);
  ASSERT_EQ(text, expected(rows, kWidth));
  for (const std::vector<double>& values : rows)
    for (double v : values) {
      if (std::isnan(v)) continue;
      const std::string s = chars(v);
      EXPECT_EQ(std::bit_cast<uint64_t>(std::strtod(s.c_str(), nullptr)), std::bit_cast<uint64_t>(v)) << s;
      char g17[40];
      std::snprintf(g17, sizeof g17, "%.17g", v);
      EXPECT_LE(s.size(), std::string(g17).size()) << s << " " << g17;  // never longer than printf's round trip
      EXPECT_EQ(std::strtod(g17, nullptr), std::strtod(s.c_str(), nullptr)) << s << " " << g17;
    }
}

TEST(CsvWriter, ARowOfTheWrongWidthIsRefused) {
  const fs::path path = fs::temp_directory_path() / "hyperdog_telemetry_test_width.csv";
  CsvWriter csv;
  csv.open(path.string(), {"a", "b"});
  csv.add(1.0);
  EXPECT_THROW(csv.end_row(), std::logic_error);
  csv.add(2.0);
  csv.add(3.0);  // three values for two columns
  EXPECT_THROW(csv.end_row(), std::logic_error);
  csv.discard();
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

}  // namespace
}  // namespace hyperdog::sim
