#include "sim/model/twin_spec.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

namespace hyperdog::sim {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string SpecSource::prefix() const {
  return file + ":" + std::to_string(line) + ": element " + element;
}

void throw_model_error(const SpecSource& source, std::string_view message) {
  throw ModelError(source.prefix() + ": " + std::string(message));
}

int TwinSpec::find_servo(std::string_view joint) const {
  for (size_t i = 0; i < servos.size(); ++i) {
    if (servos[i].joint == joint) return static_cast<int>(i);
  }
  return -1;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kPca9685Channels = 16;
constexpr int kPca9685Counts = 4096;
constexpr int kPca9685MinPrescale = 3;  // datasheet: PRE_SCALE register minimum
constexpr int kPca9685MaxPrescale = 255;
using controller::kLegNames;

// An allowed numeric range, for checks and for the message when a value is outside.
struct Bound {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;  // lo itself not allowed
  bool hi_open = false;

  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
  std::string text() const {
    std::ostringstream s;
    if (hi == kInf) {
      s << (lo_open ? "> " : ">= ") << lo;
    } else if (lo == -kInf) {
      s << (hi_open ? "< " : "<= ") << hi;
    } else {
      s << "in " << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    }
    return s.str();
  }
};
constexpr Bound kAnyFinite{};
constexpr Bound kPositive{0.0, kInf, true, false};
constexpr Bound kNonNegative{0.0, kInf, false, false};
constexpr Bound kUnitInterval{0.0, 1.0, false, false};

// "<tag key="value">", keyed by the first identifying attribute the element has.
std::string describe(const XMLElement* e) {
  std::string out = std::string("<") + e->Name();
  for (const char* key : {"name", "joint", "link", "chip"}) {
    if (const char* value = e->Attribute(key)) {
      out += std::string(" ") + key + "=\"" + value + "\"";
      break;
    }
  }
  return out + ">";
}

SpecSource source_of(const XMLElement* e, const std::string& file) {
  return SpecSource{file, e->GetLineNum(), describe(e)};
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r\n");
  return s.substr(first, last - first + 1);
}

// Reads the attributes of one element, remembers which were read, and rejects the rest.
class ElementReader {
 public:
  ElementReader(const XMLElement* e, const std::string& file) : e_(e), source_(source_of(e, file)) {}

  const SpecSource& source() const { return source_; }

  [[noreturn]] void fail(std::string_view message) const { throw_model_error(source_, message); }

  // Required non-empty string.
  std::string text(const char* name) {
    const char* v = raw(name);
    if (v == nullptr) fail(missing(name));
    if (trim(v).empty()) fail(std::string("attribute '") + name + "' is empty");
    return std::string(trim(v));
  }

  // Optional string; "" when absent.
  std::string text_or_empty(const char* name) {
    const char* v = raw(name);
    return v == nullptr ? std::string() : std::string(trim(v));
  }

  // Required finite number within `bound`.
  double number(const char* name, Bound bound) {
    const char* v = raw(name);
    if (v == nullptr) fail(missing(name));
    return checked_number(name, v, bound);
  }

  // Optional finite number within `bound`; `fallback` when absent.
  double number_or(const char* name, double fallback, Bound bound) {
    const char* v = raw(name);
    return v == nullptr ? fallback : checked_number(name, v, bound);
  }

  // Required integer in [lo, hi].
  int integer(const char* name, int lo, int hi) {
    const char* v = raw(name);
    if (v == nullptr) fail(missing(name));
    const std::string_view s = strip_plus(trim(v));
    long value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
      fail(quoted(name, v) + " is not an integer");
    }
    if (value < lo || value > hi) {
      fail(quoted(name, v) + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return static_cast<int>(value);
  }

  // Required "true" or "false".
  bool boolean(const char* name) {
    const char* v = raw(name);
    if (v == nullptr) fail(missing(name));
    const std::string_view s = trim(v);
    if (s == "true") return true;
    if (s == "false") return false;
    fail(quoted(name, v) + " must be \"true\" or \"false\"");
  }

  // Every attribute must have been read (or be the free-text `source`).
  void finish() const {
    for (const auto* a = e_->FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "source") continue;
      if (std::find(used_.begin(), used_.end(), name) == used_.end()) {
        fail("unknown attribute '" + name + "'");
      }
    }
  }

 private:
  const char* raw(const char* name) {
    used_.emplace_back(name);
    return e_->Attribute(name);
  }

  static std::string missing(const char* name) { return std::string("attribute '") + name + "' is missing"; }

  static std::string quoted(const char* name, const char* value) {
    return std::string("attribute '") + name + "' = \"" + value + "\"";
  }

  static std::string_view strip_plus(std::string_view s) { return (!s.empty() && s.front() == '+') ? s.substr(1) : s; }

  double checked_number(const char* name, const char* v, Bound bound) const {
    const std::string_view s = strip_plus(trim(v));
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
      fail(quoted(name, v) + " is not a number");
    }
    if (!std::isfinite(value)) fail(quoted(name, v) + " is not a finite number");
    if (!bound.contains(value)) fail(quoted(name, v) + " must be " + bound.text());
    return value;
  }

  const XMLElement* e_;
  SpecSource source_;
  std::vector<std::string> used_;
};

// ---- One reader per element type ----

ServoTypeSpec read_servo_type(ElementReader& r) {
  ServoTypeSpec t;
  t.source = r.source();
  t.name = r.text("name");
  t.stall_torque_Nm = r.number("stall_torque_Nm", kPositive);
  t.no_load_speed_s_per_60deg = r.number("no_load_speed_s_per_60deg", kPositive);
  t.nominal_voltage_V = r.number("nominal_voltage_V", kPositive);
  t.idle_current_A = r.number("idle_current_A", kNonNegative);
  t.current_limit_A = r.number("current_limit_A", kPositive);
  t.current_limit_enabled = r.boolean("current_limit_enabled");
  t.deadband_deg = r.number("deadband_deg", kNonNegative);
  t.full_drive_error_deg = r.number("full_drive_error_deg", Bound{t.deadband_deg, kInf, true, false});
  t.gear_friction_Nm = r.number("gear_friction_Nm", Bound{0.0, t.stall_torque_Nm, false, true});
  t.pot_resolution_deg = r.number("pot_resolution_deg", kPositive);
  t.pot_noise_deg = r.number_or("pot_noise_deg", 0.0, kNonNegative);
  t.mass_kg = r.number("mass_kg", kPositive);
  return t;
}

PwmSpec read_pwm(ElementReader& r) {
  PwmSpec p;
  p.source = r.source();
  p.chip = r.text("chip");
  if (p.chip != "PCA9685") r.fail("attribute 'chip' = \"" + p.chip + "\": only PCA9685 is modelled");
  p.oscillator_Hz = r.number("oscillator_Hz", kPositive);
  p.frequency_Hz = r.number("frequency_Hz", kPositive);
  p.resolution_counts = r.integer("resolution_counts", kPca9685Counts, kPca9685Counts);
  const double prescale = std::round(p.oscillator_Hz / (p.resolution_counts * p.frequency_Hz)) - 1.0;
  if (prescale < kPca9685MinPrescale || prescale > kPca9685MaxPrescale) {
    r.fail("prescale round(oscillator_Hz / (resolution_counts * frequency_Hz)) - 1 = " +
           std::to_string(static_cast<long>(prescale)) + " is outside the PCA9685's [3, 255]");
  }
  return p;
}

ServoSpec read_servo(ElementReader& r) {
  ServoSpec s;
  s.source = r.source();
  s.joint = r.text("joint");
  s.type = r.text("type");
  s.channel = r.integer("channel", 0, kPca9685Channels - 1);
  const std::string linkage = r.text_or_empty("linkage");
  if (linkage == "knee") {
    s.linkage = Linkage::kKnee;
    s.upper_joint = r.text("upper_joint");
  } else if (!linkage.empty()) {
    r.fail("attribute 'linkage' = \"" + linkage + "\" must be \"knee\" or absent");
  }
  s.center_us = r.number("center_us", kPositive);
  s.us_per_deg = r.number("us_per_deg", kPositive);
  s.center_deg = r.number("center_deg", kAnyFinite);
  s.direction = r.integer("direction", -1, 1);
  if (s.direction == 0) r.fail("attribute 'direction' = \"0\" must be 1 or -1");
  s.min_us = r.number("min_us", kPositive);
  s.max_us = r.number("max_us", Bound{s.min_us, kInf, true, false});
  if (s.center_us < s.min_us || s.center_us > s.max_us) {
    r.fail("attribute 'center_us' must lie within [min_us, max_us]");
  }
  return s;
}

PawSpec read_paw(ElementReader& r) {
  PawSpec p;
  p.source = r.source();
  p.joint = r.text("joint");
  p.preload_N = r.number("preload_N", kNonNegative);
  p.stiffness_N_per_m = r.number("stiffness_N_per_m", kPositive);
  p.travel_m = r.number("travel_m", kPositive);
  p.damping_Ns_per_m = r.number("damping_Ns_per_m", kNonNegative);
  p.stop_stiffness_N_per_m = r.number("stop_stiffness_N_per_m", kPositive);
  return p;
}

BatterySpec read_battery(ElementReader& r) {
  BatterySpec b;
  b.source = r.source();
  b.capacity_Ah = r.number("capacity_Ah", kPositive);
  b.full_V = r.number("full_V", kPositive);
  b.empty_V = r.number("empty_V", Bound{0.0, b.full_V, true, true});
  b.internal_resistance_ohm = r.number("internal_resistance_ohm", kNonNegative);
  b.initial_soc = r.number("initial_soc", kUnitInterval);
  b.cutoff_V = r.number("cutoff_V", Bound{0.0, b.full_V, true, true});
  return b;
}

ElectronicsSpec read_electronics(ElementReader& r) {
  ElectronicsSpec e;
  e.source = r.source();
  e.computer_W = r.number("computer_W", kNonNegative);
  e.mcu_W = r.number("mcu_W", kNonNegative);
  e.peripherals_W = r.number("peripherals_W", kNonNegative);
  e.regulator_efficiency = r.number("regulator_efficiency", Bound{0.0, 1.0, true, false});
  return e;
}

ImuSpec read_imu(ElementReader& r) {
  ImuSpec i;
  i.source = r.source();
  i.link = r.text("link");
  i.rate_Hz = r.number("rate_Hz", kPositive);
  i.accel_noise_mps2 = r.number("accel_noise_mps2", kNonNegative);
  i.gyro_noise_radps = r.number("gyro_noise_radps", kNonNegative);
  i.orientation_noise_rad = r.number("orientation_noise_rad", kNonNegative);
  return i;
}

CurrentSensorSpec read_current_sensor(ElementReader& r) {
  CurrentSensorSpec c;
  c.source = r.source();
  c.range_A = r.number("range_A", kPositive);
  c.adc_bits = r.integer("adc_bits", 1, 24);
  c.noise_A = r.number("noise_A", kNonNegative);
  return c;
}

LegSpec read_leg(ElementReader& r) {
  LegSpec l;
  l.source = r.source();
  l.name = r.text("name");
  l.hip_joint = r.text("hip_joint");
  l.upper_joint = r.text("upper_joint");
  l.lower_joint = r.text("lower_joint");
  l.paw_joint = r.text("paw_joint");
  l.paw_link = r.text("paw_link");
  return l;
}

GaitSpec read_gait(ElementReader& r) {
  GaitSpec g;
  g.source = r.source();
  g.neutral_x_front_m = r.number("neutral_x_front_m", kAnyFinite);
  g.neutral_x_back_m = r.number("neutral_x_back_m", kAnyFinite);
  return g;
}

// ---- Cross-element checks, after every element is read ----

void check_servo_types(const TwinSpec& spec) {
  for (size_t i = 0; i < spec.servo_types.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (spec.servo_types[i].name == spec.servo_types[j].name) {
        throw_model_error(spec.servo_types[i].source, "duplicate servo type name (first on line " +
                                                          std::to_string(spec.servo_types[j].source.line) + ")");
      }
    }
  }
}

void check_servos(TwinSpec& spec) {
  const double period_us = 1e6 / spec.pwm.frequency_Hz;
  std::vector<const ServoSpec*> by_channel(kPca9685Channels, nullptr);
  for (size_t i = 0; i < spec.servos.size(); ++i) {
    ServoSpec& s = spec.servos[i];
    for (size_t t = 0; t < spec.servo_types.size(); ++t) {
      if (spec.servo_types[t].name == s.type) s.type_index = static_cast<int>(t);
    }
    if (s.type_index < 0) throw_model_error(s.source, "attribute 'type' = \"" + s.type + "\": unknown servo type");
    if (const ServoSpec* other = by_channel[s.channel]) {
      throw_model_error(s.source, "duplicate channel " + std::to_string(s.channel) + " (also on line " +
                                      std::to_string(other->source.line) + ")");
    }
    by_channel[s.channel] = &s;
    for (size_t j = 0; j < i; ++j) {
      if (spec.servos[j].joint == s.joint) {
        throw_model_error(
            s.source, "duplicate servo for joint (first on line " + std::to_string(spec.servos[j].source.line) + ")");
      }
    }
    if (s.max_us >= period_us) {
      throw_model_error(s.source,
                        "attribute 'max_us' must be shorter than the PWM period " + std::to_string(period_us) + " us");
    }
  }
  if (spec.servos.size() != kNumServos) {
    throw ModelError(spec.file + ": element <twin>: " + std::to_string(spec.servos.size()) +
                     " <servo> elements, expected " + std::to_string(kNumServos));
  }
  std::sort(spec.servos.begin(), spec.servos.end(),
            [](const ServoSpec& a, const ServoSpec& b) { return a.channel < b.channel; });
}

// Legs FR, FL, BR, BL; each leg's servos on channels 3 * leg + k with the knee linkage on k = 2.
void check_legs(TwinSpec& spec) {
  if (spec.legs.size() != kNumLegs) {
    throw ModelError(spec.file + ": element <twin>: " + std::to_string(spec.legs.size()) +
                     " <leg> elements, expected 4 (FR, FL, BR, BL)");
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const LegSpec& l = spec.legs[leg];
    if (l.name != kLegNames[leg]) {
      throw_model_error(l.source, std::string("leg ") + std::to_string(leg) + " must be named \"" + kLegNames[leg] +
                                      "\" (order FR, FL, BR, BL)");
    }
    const std::string* joints[kServosPerLeg] = {&l.hip_joint, &l.upper_joint, &l.lower_joint};
    for (int k = 0; k < kServosPerLeg; ++k) {
      const int index = spec.find_servo(*joints[k]);
      if (index < 0) throw_model_error(l.source, "no <servo> for joint \"" + *joints[k] + "\"");
      const ServoSpec& s = spec.servos[index];
      const int channel = kServosPerLeg * leg + k;
      if (s.channel != channel) {
        throw_model_error(s.source, "attribute 'channel' = \"" + std::to_string(s.channel) + "\" must be " +
                                        std::to_string(channel) + " (3 * leg + k)");
      }
      const bool knee = (k == kServosPerLeg - 1);
      if (knee && (s.linkage != Linkage::kKnee || s.upper_joint != l.upper_joint)) {
        throw_model_error(s.source, "the knee servo needs linkage=\"knee\" upper_joint=\"" + l.upper_joint + "\"");
      }
      if (!knee && s.linkage != Linkage::kDirect) {
        throw_model_error(s.source, "only the knee servo (on the lower joint) has a linkage");
      }
    }
  }
}

// One paw per leg, reordered to leg order.
void check_paws(TwinSpec& spec) {
  std::vector<PawSpec> ordered;
  for (const LegSpec& l : spec.legs) {
    int found = -1;
    for (size_t i = 0; i < spec.paws.size(); ++i) {
      if (spec.paws[i].joint != l.paw_joint) continue;
      if (found >= 0) throw_model_error(spec.paws[i].source, "duplicate <paw> for joint");
      found = static_cast<int>(i);
    }
    if (found < 0) throw_model_error(l.source, "no <paw> for joint \"" + l.paw_joint + "\"");
    ordered.push_back(spec.paws[found]);
  }
  for (const PawSpec& p : spec.paws) {
    const bool used =
        std::any_of(spec.legs.begin(), spec.legs.end(), [&](const LegSpec& l) { return l.paw_joint == p.joint; });
    if (!used) throw_model_error(p.source, "paw joint is not any <leg>'s paw_joint");
  }
  spec.paws = std::move(ordered);
}

// Reads a singleton element into `out`; a second one is an error.
template <typename Spec, typename ReadFn>
void read_once(Spec& out, bool& seen, ElementReader& r, ReadFn read) {
  if (seen) r.fail("duplicate element (only one allowed)");
  out = read(r);
  seen = true;
}

TwinSpec parse_document(XMLDocument& doc, const std::string& file) {
  if (doc.Error()) {
    throw ModelError(file + ":" + std::to_string(doc.ErrorLineNum()) + ": XML error: " + doc.ErrorStr());
  }
  const XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string_view(robot->Name()) != "robot") {
    throw ModelError(file + ":1: the root element must be <robot>");
  }
  const XMLElement* twin = robot->FirstChildElement("twin");
  if (twin == nullptr) {
    throw ModelError(file + ":" + std::to_string(robot->GetLineNum()) + ": element <robot>: no <twin> child");
  }
  if (const XMLElement* second = twin->NextSiblingElement("twin")) {
    throw_model_error(source_of(second, file), "duplicate element (only one allowed)");
  }

  TwinSpec spec;
  spec.file = file;
  ElementReader twin_reader(twin, file);
  spec.version = twin_reader.integer("version", 1, 1);
  twin_reader.finish();

  // Children: lists and singletons.
  bool seen_pwm = false, seen_battery = false, seen_electronics = false, seen_imu = false, seen_current = false,
       seen_gait = false;
  for (const XMLElement* e = twin->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string_view tag = e->Name();
    ElementReader r(e, file);
    if (tag == "servo_type") {
      spec.servo_types.push_back(read_servo_type(r));
    } else if (tag == "servo") {
      spec.servos.push_back(read_servo(r));
    } else if (tag == "paw") {
      spec.paws.push_back(read_paw(r));
    } else if (tag == "leg") {
      spec.legs.push_back(read_leg(r));
    } else if (tag == "pwm") {
      read_once(spec.pwm, seen_pwm, r, read_pwm);
    } else if (tag == "battery") {
      read_once(spec.battery, seen_battery, r, read_battery);
    } else if (tag == "electronics") {
      read_once(spec.electronics, seen_electronics, r, read_electronics);
    } else if (tag == "imu") {
      read_once(spec.imu, seen_imu, r, read_imu);
    } else if (tag == "current_sensor") {
      read_once(spec.current_sensor, seen_current, r, read_current_sensor);
    } else if (tag == "gait") {
      read_once(spec.gait, seen_gait, r, read_gait);
    } else {
      r.fail("unknown element in <twin>");
    }
    r.finish();
  }

  // Required singletons.
  const std::string twin_where = file + ":" + std::to_string(twin->GetLineNum()) + ": element <twin>: ";
  const std::pair<bool, const char*> singletons[] = {
      {seen_pwm, "pwm"}, {seen_battery, "battery"},        {seen_electronics, "electronics"},
      {seen_imu, "imu"}, {seen_current, "current_sensor"}, {seen_gait, "gait"}};
  for (const auto& [seen, tag] : singletons) {
    if (!seen) throw ModelError(twin_where + "missing required child <" + tag + ">");
  }
  if (spec.servo_types.empty()) throw ModelError(twin_where + "missing required child <servo_type>");

  check_servo_types(spec);
  check_servos(spec);
  check_legs(spec);
  check_paws(spec);
  return spec;
}

}  // namespace

TwinSpec parse_twin_spec_file(const std::string& path) {
  XMLDocument doc;
  if (doc.LoadFile(path.c_str()) == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
      doc.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED) {
    throw ModelError(path + ":0: cannot open the file");
  }
  return parse_document(doc, path);
}

TwinSpec parse_twin_spec_string(std::string_view xml, const std::string& file) {
  XMLDocument doc;
  doc.Parse(xml.data(), xml.size());
  return parse_document(doc, file);
}

std::optional<TwinSpec> parse_twin_spec_if_present(std::string_view xml, const std::string& file) {
  XMLDocument doc;
  doc.Parse(xml.data(), xml.size());
  const XMLElement* robot = doc.Error() ? nullptr : doc.RootElement();
  if (robot && std::string_view(robot->Name()) == "robot" && robot->FirstChildElement("twin") == nullptr)
    return std::nullopt;
  return parse_document(doc, file);
}

}  // namespace hyperdog::sim
