#pragma once
// A small streaming JSON writer for summaries: objects, arrays, strings, numbers.

#include <charconv>
#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace hyperdog::sim {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object() { return open('{'); }
  JsonWriter& end_object() { return close('}'); }
  JsonWriter& begin_array() { return open('['); }
  JsonWriter& end_array() { return close(']'); }
  /// A key inside an object; the next value belongs to it.
  JsonWriter& key(const std::string& k) {
    separator();
    write_string(k);
    out_ << ": ";
    after_key_ = true;
    return *this;
  }
  JsonWriter& value(const std::string& s) { return scalar([&] { write_string(s); }); }
  JsonWriter& value(const char* s) { return value(std::string(s)); }
  JsonWriter& value(bool b) { return scalar([&] { out_ << (b ? "true" : "false"); }); }
  JsonWriter& value(double d) { return scalar([&] { write_number(d); }); }
  JsonWriter& value(int64_t i) { return scalar([&] { out_ << i; }); }
  JsonWriter& value(int i) { return value(static_cast<int64_t>(i)); }
  JsonWriter& value(uint64_t i) { return scalar([&] { out_ << i; }); }
  JsonWriter& numbers(const std::vector<double>& v) {
    begin_array();
    for (double d : v) value(d);
    return end_array();
  }

 private:
  JsonWriter& open(char c) {
    separator();
    out_ << c;
    first_.push_back(true);
    return *this;
  }
  JsonWriter& close(char c) {
    const bool empty = first_.back();
    first_.pop_back();
    if (!empty) newline();
    out_ << c;
    if (first_.empty()) out_ << '\n';
    return *this;
  }
  template <class F>
  JsonWriter& scalar(F f) {
    separator();
    f();
    return *this;
  }
  void separator() {
    if (after_key_) {
      after_key_ = false;
      return;
    }
    if (first_.empty()) return;
    if (!first_.back()) out_ << ',';
    first_.back() = false;
    newline();
  }
  void newline() {
    out_ << '\n';
    for (size_t i = 0; i < first_.size(); ++i) out_ << "  ";
  }
  void write_string(const std::string& s) {
    out_ << '"';
    for (char c : s) {
      if (c == '"' || c == '\\') out_ << '\\' << c;
      else if (c == '\n') out_ << "\\n";
      else if (static_cast<unsigned char>(c) < 0x20) out_ << ' ';
      else out_ << c;
    }
    out_ << '"';
  }
  void write_number(double d) {
    if (!std::isfinite(d)) {
      out_ << "null";  // JSON has no NaN or infinity
      return;
    }
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, d);
    out_.write(buf, r.ptr - buf);
  }

  std::ostream& out_;
  std::vector<bool> first_;
  bool after_key_ = false;
};

}  // namespace hyperdog::sim
