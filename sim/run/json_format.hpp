#pragma once
// How summary.json and suite.json are written (nlohmann-json): keys in insertion order,
// two-space indentation, numbers as the telemetry CSV prints them where nlohmann can.

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace hyperdog::sim {

/// A JSON document whose objects keep their keys in the order they were added.
using OrderedJson = nlohmann::ordered_json;

/// A double as a JSON value: null for NaN and infinity (JSON has neither); a whole number
/// as an integer, so that it prints "6" (std::to_chars' shortest form) and not nlohmann's
/// "6.0"; any other value as a double (nlohmann's shortest round-trip form).
inline OrderedJson json_number(double d) {
  if (!std::isfinite(d)) return nullptr;
  if (d == std::trunc(d) && std::fabs(d) < 0x1p63 && !(d == 0.0 && std::signbit(d))) return static_cast<int64_t>(d);
  return d;
}

/// The document's text: indented by two spaces, a newline at the end. Bytes that are not
/// UTF-8 (a path, a log line) become U+FFFD, so the text is always valid JSON.
inline std::string json_text(const OrderedJson& j) {
  return j.dump(2, ' ', false, OrderedJson::error_handler_t::replace) + '\n';
}

}  // namespace hyperdog::sim
