// telemetry.csv read back: the needed columns only, parsed with std::from_chars.

#include "sim/app/run_trace.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace hyperdog::sim {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string read_all(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw TraceError(path + ": cannot open: " + std::strerror(errno));
  // One read of the whole file when its size is known, else in chunks.
  std::string s;
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    std::rewind(f);
    if (size > 0) s.resize(static_cast<size_t>(size));
    s.resize(std::fread(s.data(), 1, s.size(), f));
  }
  char buf[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) s.append(buf, n);
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw TraceError(path + ": read error");
  return s;
}

bool ends_with(const std::string& s, const char* suffix) {
  const size_t n = std::strlen(suffix);
  return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

}  // namespace

RunTrace read_run_trace(const std::string& path) {
  const std::string text = read_all(path);
  const char* p = text.data();
  const char* const end = p + text.size();
  const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
  if (!eol) throw TraceError(path + ": no header line");
  // The header: which column feeds which slot.
  std::vector<std::string> cols;
  for (const char* q = p; q <= eol;) {
    const char* c = static_cast<const char*>(std::memchr(q, ',', static_cast<size_t>(eol - q)));
    const char* stop = c ? c : eol;
    cols.emplace_back(q, stop);
    q = stop + 1;
  }
  if (!cols.empty() && !cols.back().empty() && cols.back().back() == '\r') cols.back().pop_back();
  enum Slot : int { kT, kVx, kVy, kZ, kRoll, kPitch, kYaw, kBatV, kBatI, kFixed };
  const char* fixed[kFixed] = {"t_s",          "base_vx_mps",   "base_vy_mps",
                               "base_z_m",     "base_roll_rad", "base_pitch_rad",
                               "base_yaw_rad", "battery_V",     "battery_current_A"};
  std::vector<int> slot_of(cols.size(), -1);
  std::array<int, kFixed> col_of{};
  col_of.fill(-1);
  RunTrace tr;
  std::vector<int> current_cols;
  std::vector<std::array<int, 3>> paw_cols;  // x, y, fz
  for (size_t i = 0; i < cols.size(); ++i) {
    for (int s = 0; s < kFixed; ++s)
      if (cols[i] == fixed[s]) col_of[static_cast<size_t>(s)] = static_cast<int>(i);
    if (cols[i].rfind("servo", 0) == 0 && ends_with(cols[i], "_current_A")) current_cols.push_back(static_cast<int>(i));
    if (ends_with(cols[i], "_fz_N")) {
      const std::string link = cols[i].substr(0, cols[i].size() - 5);
      std::array<int, 3> pc{-1, -1, static_cast<int>(i)};
      for (size_t k = 0; k < cols.size(); ++k) {
        if (cols[k] == link + "_x_m") pc[0] = static_cast<int>(k);
        if (cols[k] == link + "_y_m") pc[1] = static_cast<int>(k);
      }
      tr.paws.push_back(link);
      paw_cols.push_back(pc);
    }
  }
  if (col_of[kT] < 0) throw TraceError(path + ": no t_s column");
  // Every needed column gets a slot in one row of values.
  int slots = 0;
  for (int s = 0; s < kFixed; ++s)
    if (col_of[static_cast<size_t>(s)] >= 0) slot_of[static_cast<size_t>(col_of[static_cast<size_t>(s)])] = slots++;
  const int current0 = slots;
  for (int c : current_cols) slot_of[static_cast<size_t>(c)] = slots++;
  const int paw0 = slots;
  for (const auto& pc : paw_cols)
    for (int c : pc)
      if (c >= 0) slot_of[static_cast<size_t>(c)] = slots++;
  const auto slot = [&](int col) { return col >= 0 ? slot_of[static_cast<size_t>(col)] : -1; };

  std::vector<double> row(static_cast<size_t>(slots));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  tr.contact.resize(tr.paws.size());
  std::vector<std::array<double, 2>> touchdown(tr.paws.size());
  std::vector<bool> in_stance(tr.paws.size(), false);
  int line_no = 1;
  for (p = eol + 1; p < end; p = eol + 1) {
    ++line_no;
    eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)));
    if (!eol) eol = end;
    if (eol == p) continue;
    // Parse the needed fields, skip the others.
    std::fill(row.begin(), row.end(), nan);
    const char* q = p;
    for (size_t c = 0; c < cols.size() && q <= eol; ++c) {
      const char* comma = static_cast<const char*>(std::memchr(q, ',', static_cast<size_t>(eol - q)));
      const char* stop = comma ? comma : eol;
      const int s = slot_of[c];
      if (s >= 0) {
        const char* b = q;
        const char* e = stop;
        if (e > b && e[-1] == '\r') --e;
        const auto r = std::from_chars(b, e, row[static_cast<size_t>(s)]);
        if (r.ec != std::errc() || r.ptr != e) {
          const std::string field(b, e);
          if (field == "nan" || field == "-nan") {
            row[static_cast<size_t>(s)] = nan;
          } else if (field == "inf" || field == "-inf") {
            row[static_cast<size_t>(s)] = field[0] == '-' ? -HUGE_VAL : HUGE_VAL;
          } else {
            throw TraceError(path + ":" + std::to_string(line_no) + ": column '" + cols[c] + "': '" + field +
                             "' is not a number");
          }
        }
      }
      if (!comma) break;
      q = comma + 1;
    }
    const auto get = [&](int s) { return s >= 0 ? row[static_cast<size_t>(s)] : nan; };
    const double t = get(slot(col_of[kT]));
    tr.t_s.push_back(t);
    const double yaw = get(slot(col_of[kYaw]));
    if (col_of[kVx] >= 0 && col_of[kVy] >= 0 && col_of[kYaw] >= 0)
      tr.forward_speed_mps.push_back(get(slot(col_of[kVx])) * std::cos(yaw) + get(slot(col_of[kVy])) * std::sin(yaw));
    if (col_of[kZ] >= 0) tr.height_m.push_back(get(slot(col_of[kZ])));
    if (col_of[kRoll] >= 0) tr.roll_deg.push_back(get(slot(col_of[kRoll])) * kRadToDeg);
    if (col_of[kPitch] >= 0) tr.pitch_deg.push_back(get(slot(col_of[kPitch])) * kRadToDeg);
    if (col_of[kYaw] >= 0) tr.yaw_deg.push_back(yaw * kRadToDeg);
    if (!current_cols.empty()) {
      double sum = 0.0;
      for (size_t k = 0; k < current_cols.size(); ++k) sum += row[static_cast<size_t>(current0) + k];
      tr.servo_current_A.push_back(sum);
    }
    if (col_of[kBatV] >= 0 && col_of[kBatI] >= 0)
      tr.battery_power_W.push_back(get(slot(col_of[kBatV])) * get(slot(col_of[kBatI])));
    // Contacts and the slip of each completed stance phase.
    int s = paw0;
    for (size_t k = 0; k < paw_cols.size(); ++k) {
      const double x = paw_cols[k][0] >= 0 ? row[static_cast<size_t>(s++)] : nan;
      const double y = paw_cols[k][1] >= 0 ? row[static_cast<size_t>(s++)] : nan;
      const double fz = row[static_cast<size_t>(s++)];
      const bool on = fz > kContactForce_N;
      tr.contact[k].push_back(on);
      if (on && !in_stance[k]) touchdown[k] = {x, y};
      if (!on && in_stance[k] && std::isfinite(x) && std::isfinite(touchdown[k][0]))
        tr.slips.push_back({t, std::hypot(x - touchdown[k][0], y - touchdown[k][1]), static_cast<int>(k)});
      in_stance[k] = on;
    }
  }
  return tr;
}

TraceMetrics trace_metrics(const RunTrace& t) {
  TraceMetrics m;
  for (double v : t.roll_deg) m.max_abs_roll_deg = std::max(m.max_abs_roll_deg, std::fabs(v));
  for (double v : t.pitch_deg) m.max_abs_pitch_deg = std::max(m.max_abs_pitch_deg, std::fabs(v));
  const auto mean = [](const std::vector<double>& v, bool squared) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    double s = 0.0;
    for (double x : v) s += squared ? x * x : x;
    return s / static_cast<double>(v.size());
  };
  m.mean_forward_speed_mps = mean(t.forward_speed_mps, false);
  m.mean_height_m = mean(t.height_m, false);
  m.rms_roll_deg = std::sqrt(mean(t.roll_deg, true));
  m.rms_pitch_deg = std::sqrt(mean(t.pitch_deg, true));
  return m;
}

}  // namespace hyperdog::sim
