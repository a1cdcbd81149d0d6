// The scenario file's `expect` section: a list of single-key maps, kind -> parameters.

#include "sim/scenario/expectation_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace hyperdog::sim {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

template <size_t N>
std::string join(const std::array<const char*, N>& names) {
  std::string out;
  for (const char* n : names) out.append(out.empty() ? "" : ", ").append(n);
  return out;
}

// Index of `name` in a name table, -1 if absent.
template <size_t N>
int lookup(const std::array<const char*, N>& names, const std::string& name) {
  for (size_t i = 0; i < N; ++i)
    if (name == names[i]) return static_cast<int>(i);
  return -1;
}

// One expectation's parameters, with the list item for errors about what is missing.
struct Item {
  YamlMap& p;
  const YAML::Node& node;  // the list element (always has a line)
  std::string kind;
  std::string key;  // "expect[i].kind"

  [[noreturn]] void missing(const std::string& what) const {
    throw ScenarioError(where(p.file(), node) + "key '" + key + "': " + what);
  }
  double required(const char* key, const std::string& why) {
    if (!p.has(key)) throw ScenarioError(where(p.file(), node) + "key '" + p.full(key) + "': missing (" + why + ")");
    return p.required_number(key);
  }
};

// A min/max pair under the given keys: at least one, min <= max.
void read_bounds(Item& it, Expectation& e, const char* min_key, const char* max_key) {
  e.has_min = it.p.has(min_key);
  e.has_max = it.p.has(max_key);
  if (e.has_min) e.min = it.p.required_number(min_key);
  if (e.has_max) e.max = it.p.required_number(max_key);
  if (!e.has_min && !e.has_max) it.missing(std::string("needs ") + min_key + " or " + max_key + " (or both)");
  if (e.has_min && e.has_max && e.min > e.max)
    it.p.fail(max_key, "must be >= " + std::string(min_key) + " (" + num(e.min) + "), got " + num(e.max));
}

// A required upper bound >= 0 (and <= `limit`).
void read_max(Item& it, Expectation& e, const char* key, double limit = 1e300) {
  e.has_max = true;
  e.max = it.required(key, it.kind + " needs a bound");
  if (e.max < 0.0 || e.max > limit) it.p.fail(key, "must be in [0, " + num(limit) + "], got " + num(e.max));
}

void read_event(Item& it, Expectation& e, const Scenario& s) {
  YamlMap& p = it.p;
  if (!p.has("event")) it.missing("needs event (" + join(kExpectEventNames) + ")");
  const std::string ev = p.string("event");
  const int ei = lookup(kExpectEventNames, ev);
  if (ei < 0) p.fail("event", "unknown event '" + ev + "' (known: " + join(kExpectEventNames) + ")");
  e.event = static_cast<ExpectEvent>(ei);
  if (event_needs_controller(e.event) && s.drive != Drive::kController)
    p.fail("event", "event '" + ev +
                        "' reads the controller's state: the scenario needs the controller drive (a gamepad section)");
  e.within_s = it.required("within_s", "event needs within_s");
  if (!(e.within_s > 0.0)) p.fail("within_s", "must be positive, got " + num(e.within_s));

  // The trigger: start, link_loss, push or a time; link-loss windows and pushes are found at
  // or after from_s.
  const std::string after = p.has("after") ? p.string("after") : "start";
  double t = 0.0;
  if (after == "start") {
    e.after = ExpectTrigger::kStart;
    e.trigger_s = e.from_s;
  } else if (after == "link_loss") {
    e.after = ExpectTrigger::kLinkLoss;
    const auto& w = s.gamepad.link_loss;
    auto it_w = std::find_if(w.begin(), w.end(), [&](const LinkLoss& l) { return l.from_s >= e.from_s; });
    if (it_w == w.end())
      p.fail("after",
             "'link_loss' needs a gamepad.link_loss window starting at or after from_s (" + num(e.from_s) + " s)");
    e.trigger_s = it_w->from_s;
  } else if (after == "push") {
    e.after = ExpectTrigger::kPush;
    const auto& pushes = s.disturbances.pushes;
    double best = -1.0;
    for (const Push& push : pushes)
      if (push.t_s >= e.from_s && (best < 0.0 || push.t_s < best)) best = push.t_s;
    if (best < 0.0) p.fail("after", "'push' needs a disturbances push at or after from_s (" + num(e.from_s) + " s)");
    e.trigger_s = best;
  } else if (YAML::convert<double>::decode(YAML::Node(after), t) && std::isfinite(t)) {
    e.after = ExpectTrigger::kTime;
    e.trigger_s = t;
    if (t < e.from_s) p.fail("after", "must be at or after from_s (" + num(e.from_s) + " s), got " + num(t));
  } else {
    p.fail("after", "must be start, link_loss, push or a time in s, got '" + after + "'");
  }
  if (e.trigger_s >= e.to_s)
    p.fail("after", "the trigger (" + num(e.trigger_s) + " s) must be before the window's end (" + num(e.to_s) + " s)");
}

void read_signal(Item& it, Expectation& e, const Scenario& s) {
  YamlMap& p = it.p;
  if (!p.has("signal")) it.missing("needs signal (" + join(kExpectSignalNames) + ")");
  const std::string name = p.string("signal");
  const int si = lookup(kExpectSignalNames, name);
  if (si < 0) p.fail("signal", "unknown signal '" + name + "' (known: " + join(kExpectSignalNames) + ")");
  e.signal = static_cast<ExpectSignal>(si);
  if (signal_needs_controller(e.signal) && s.drive != Drive::kController)
    p.fail("signal", "signal '" + name +
                         "' is the controller's command: the scenario needs the controller drive (a gamepad section)");
  if (e.signal == ExpectSignal::kLinkZ) {
    if (!p.has("link")) it.missing("signal link_z_m needs link (a link of the model)");
    e.link = p.string("link");
  } else if (p.has("link")) {
    p.fail("link", "only the link_z_m signal takes a link");
  }
  if (!p.has("stat")) it.missing("needs stat (" + join(kExpectStatNames) + ")");
  const std::string stat = p.string("stat");
  const int st = lookup(kExpectStatNames, stat);
  if (st < 0) p.fail("stat", "unknown stat '" + stat + "' (known: " + join(kExpectStatNames) + ")");
  e.stat = static_cast<ExpectStat>(st);
  read_bounds(it, e, "min", "max");
}

// Errors on the first key the kind does not take, listing the ones it does.
void allow_keys(const YamlMap& p, ExpectKind k) {
  static const std::vector<std::vector<const char*>> kKeys = {
      {"tilt_deg"},                         // no_fall
      {"min_m", "max_m", "direction_deg"},  // distance
      {"min_deg", "max_deg"},               // heading_change
      {"min_m", "max_m"},                   // height
      {"max_deg"},                          // max_tilt
      {"max_m"},                            // max_stance_slip
      {"max_deg"},                          // max_tracking_error
      {"max_m"},                            // max_paw_compression
      {"max_A"},                            // max_servo_current
      {"event", "within_s", "after"},       // event
      {"signal", "stat", "min", "max", "link"},  // signal
  };
  std::vector<const char*> known = {"name", "from_s", "to_s"};
  const auto& own = kKeys[static_cast<size_t>(k)];
  known.insert(known.end(), own.begin(), own.end());
  for (const std::string& key : p.keys()) {
    if (std::find_if(known.begin(), known.end(), [&](const char* n) { return key == n; }) != known.end()) continue;
    std::string list;
    for (const char* n : known) list.append(list.empty() ? "" : ", ").append(n);
    p.fail(key, std::string("unknown key (") + to_string(k) + " takes " + list + ")");
  }
}

Expectation read_one(const YAML::Node& node, const std::string& key, YamlMap& top, const Scenario& s) {
  if (!node.IsMap() || node.size() != 1)
    throw ScenarioError(where(top.file(), node) + "key '" + key + "': must be a map with one key, the kind (" +
                        join(kExpectKindNames) + ")");
  YamlMap outer(node, top.file(), key);
  const std::string kind = outer.keys().front();
  const int ki = lookup(kExpectKindNames, kind);
  if (ki < 0) outer.fail(kind, "unknown expectation kind '" + kind + "' (known: " + join(kExpectKindNames) + ")");
  Expectation e;
  e.kind = static_cast<ExpectKind>(ki);
  e.line = node.Mark().line + 1;

  // Parameters: a map, or nothing for kinds without required keys (`- no_fall:`).
  YAML::Node params = outer.take(kind);
  if (params.IsNull()) params = YAML::Node(YAML::NodeType::Map);
  if (!params.IsMap()) outer.fail(kind, "the parameters must be a map, e.g. " + kind + ": {...}");
  YamlMap p(params, top.file(), outer.full(kind));
  allow_keys(p, e.kind);
  Item it{p, node, kind, outer.full(kind)};

  // Common keys: the window within [0, duration_s].
  e.name = p.string("name");
  if (p.has("name") && e.name.empty()) p.fail("name", "must not be empty");
  e.from_s = p.number("from_s", 0.0);
  e.to_s = p.number("to_s", s.duration_s);
  if (e.from_s < 0.0 || e.from_s >= s.duration_s)
    p.fail("from_s", "must be in [0, duration_s) = [0, " + num(s.duration_s) + "), got " + num(e.from_s));
  if (e.to_s > s.duration_s) p.fail("to_s", "must be <= duration_s (" + num(s.duration_s) + "), got " + num(e.to_s));
  if (!(e.to_s > e.from_s))
    p.fail(p.has("to_s") ? "to_s" : "from_s",
           "needs from_s < to_s (from_s " + num(e.from_s) + ", to_s " + num(e.to_s) + ")");

  // Kind-specific parameters.
  switch (e.kind) {
    case ExpectKind::kNoFall:
      e.fall_tilt_deg = p.number("tilt_deg", kFallTilt_deg);
      if (!(e.fall_tilt_deg > 0.0 && e.fall_tilt_deg <= 180.0)) p.fail("tilt_deg", "must be in (0, 180] deg");
      break;
    case ExpectKind::kDistance:
      read_bounds(it, e, "min_m", "max_m");
      if (e.has_max && e.max < 0.0 && !p.has("direction_deg"))
        p.fail("max_m", "the horizontal distance is >= 0: max_m must be >= 0");
      e.has_direction = p.has("direction_deg");
      e.direction_deg = p.number("direction_deg", 0.0);
      break;
    case ExpectKind::kHeadingChange:
      read_bounds(it, e, "min_deg", "max_deg");
      break;
    case ExpectKind::kHeight:
      read_bounds(it, e, "min_m", "max_m");
      break;
    case ExpectKind::kMaxTilt:
      read_max(it, e, "max_deg", 180.0);
      break;
    case ExpectKind::kMaxStanceSlip:
      read_max(it, e, "max_m");
      break;
    case ExpectKind::kMaxTrackingError:
      read_max(it, e, "max_deg", 360.0);
      break;
    case ExpectKind::kMaxPawCompression:
      if (!s.actuator_models) outer.fail(kind, "needs the paw spring models (model.actuator_models is false)");
      read_max(it, e, "max_m");
      break;
    case ExpectKind::kMaxServoCurrent:
      if (!s.actuator_models) outer.fail(kind, "needs the servo models (model.actuator_models is false)");
      read_max(it, e, "max_A");
      break;
    case ExpectKind::kEvent:
      read_event(it, e, s);
      break;
    case ExpectKind::kSignal:
      read_signal(it, e, s);
      break;
  }
  p.finish();
  outer.finish();
  return e;
}

}  // namespace

void read_expectations(YamlMap& top, Scenario& s) {
  if (!top.has("expect")) return;
  const YAML::Node list = top.take("expect");
  if (list.IsNull()) return;
  if (!list.IsSequence()) top.fail(list, "expect", "must be a list of single-key maps, e.g. - max_tilt: {max_deg: 10}");
  std::vector<Expectation> out;
  std::vector<std::string> keys;
  for (size_t i = 0; i < list.size(); ++i) {
    keys.push_back("expect[" + std::to_string(i) + "]");
    out.push_back(read_one(list[i], keys.back(), top, s));
  }

  // Names: given ones as they are, the others the kind (kind_N when the kind repeats).
  for (size_t i = 0; i < out.size(); ++i) {
    if (!out[i].name.empty()) continue;
    const auto same = [&](const Expectation& o) { return o.kind == out[i].kind; };
    const auto count = std::count_if(out.begin(), out.end(), same);
    const auto nth = std::count_if(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(i), same) + 1;
    out[i].name = count == 1 ? to_string(out[i].kind) : std::string(to_string(out[i].kind)) + "_" + std::to_string(nth);
  }
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (out[i].name == out[j].name)
        throw ScenarioError(where(top.file(), list[i]) + "key '" + keys[i] + "." + to_string(out[i].kind) +
                            ".name': duplicate expectation name '" + out[i].name + "' (also line " +
                            std::to_string(out[j].line) + "; unnamed ones are named after their kind)");
  s.expectations = std::move(out);
}

}  // namespace hyperdog::sim
