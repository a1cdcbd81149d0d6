// Parameter files: parsing against the controller's table, the dump, the canonical text.

#include "sim/scenario/params_yaml.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "sim/model/sha256.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {
namespace {

using controller::kNumParams;
using controller::kParamTable;
using controller::ParamDesc;
using controller::ParamType;

// Edit distance (insertions, deletions, substitutions) for the closest-name hint.
size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// Every name and every group prefix ("gait", "servo.FR_knee").
std::vector<std::string> known_paths() {
  std::vector<std::string> out;
  for (const ParamDesc& d : kParamTable) {
    const std::string name = d.name;
    for (size_t dot = name.find('.'); dot != std::string::npos; dot = name.find('.', dot + 1))
      if (std::find(out.begin(), out.end(), name.substr(0, dot)) == out.end()) out.push_back(name.substr(0, dot));
    out.push_back(name);
  }
  return out;
}

bool is_group(const std::string& path) {
  for (const ParamDesc& d : kParamTable)
    if (std::string_view(d.name).starts_with(path + ".")) return true;
  return false;
}

std::string closest_path(const std::string& path) {
  std::string best;
  size_t best_d = std::string::npos;
  for (const std::string& k : known_paths()) {
    const size_t d = edit_distance(path, k);
    if (d < best_d) best_d = d, best = k;
  }
  return best;
}

std::string range_text(const ParamDesc& d) {
  if (d.type == ParamType::kBool) return "true or false";
  std::string r = "[";
  r.append(number_text(d.min)).append(", ").append(number_text(d.max)).append("]");
  if (*d.unit) r.append(" ").append(d.unit);
  return r;
}

std::string with_unit(std::string v, const ParamDesc& d) {
  if (*d.unit) v.append(" ").append(d.unit);
  return v;
}

// A leaf's value: typed, finite, in range.
double read_value(const ParamDesc& d, const YAML::Node& n, const std::string& file, const std::string& key) {
  auto fail = [&](const std::string& what) { throw ScenarioError(where(file, n) + "key '" + key + "': " + what); };
  const char* expect = d.type == ParamType::kBool     ? "true or false"
                       : d.type == ParamType::kUint32 ? "a whole number"
                                                      : "a number";
  if (!n.IsScalar()) fail(std::string("must be ") + expect + (n.IsMap() ? ", not a map" : ", not a list"));
  const std::string text = n.Scalar();
  if (n.Tag() == "!") fail(std::string("must be ") + expect + ", not the quoted text \"" + text + "\"");
  double v = 0.0;
  if (d.type == ParamType::kBool) {
    if (text != "true" && text != "false") fail("must be true or false, got '" + text + "'");
    return text == "true" ? 1.0 : 0.0;
  }
  const char* b = text.data() + (text.starts_with('+') ? 1 : 0);
  const char* e = text.data() + text.size();
  if (d.type == ParamType::kUint32) {
    uint64_t u = 0;
    const auto r = std::from_chars(b, e, u);
    if (r.ec == std::errc::result_out_of_range) fail(text + " is outside " + range_text(d));
    if (r.ec != std::errc() || r.ptr != e || b == e)
      fail("must be a whole number, got '" + text + "'" + (d.unit[0] ? std::string(" (in ") + d.unit + ")" : ""));
    v = static_cast<double>(u);
  } else {
    float f = 0.0f;
    const auto r = std::from_chars(b, e, f);
    if (r.ec != std::errc() || r.ptr != e || b == e || !std::isfinite(f))
      fail("must be a finite number, got '" + text + "'");
    v = static_cast<double>(f);
  }
  if (!controller::param_in_range(d, v)) fail(with_unit(text, d) + " is outside " + range_text(d));
  return v;
}

void parse_map(const YAML::Node& map, const std::string& file, const std::string& path, const std::string& shown,
               ParamSettings& out) {
  for (const auto& kv : map) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = path.empty() ? key : path + "." + key;
    const std::string shown_key = shown.empty() ? full : shown + "." + full;
    if (const ParamDesc* d = controller::find_param(full.c_str())) {
      const int index = static_cast<int>(d - kParamTable);
      for (const ParamSetting& s : out.values)
        if (s.index == index && s.file == file)
          throw ScenarioError(where(file, kv.first) + "key '" + shown_key + "': given twice (first at line " +
                              std::to_string(s.line) + ")");
      out.values.push_back({index, read_value(*d, kv.second, file, shown_key), file, kv.first.Mark().line + 1});
    } else if (is_group(full)) {
      if (!kv.second.IsMap())
        throw ScenarioError(where(file, kv.second) + "key '" + shown_key + "': must be a map of the '" + full +
                            ".*' parameters");
      parse_map(kv.second, file, full, shown, out);
    } else {
      throw ScenarioError(where(file, kv.first) + "key '" + shown_key + "': no such controller parameter (closest: '" +
                          closest_path(full) + "'; hyperdog params --dump lists them all)");
    }
  }
}

std::string float_text(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The file and line of the last setting of entry `index`, or "".
std::string setting_place(const ParamSettings& s, int index) {
  for (auto it = s.values.rbegin(); it != s.values.rend(); ++it)
    if (it->index == index) return it->file + ":" + std::to_string(it->line) + ": ";
  return "";
}

}  // namespace

void ParamSettings::append(const ParamSettings& later) {
  values.insert(values.end(), later.values.begin(), later.values.end());
  files.insert(files.end(), later.files.begin(), later.files.end());
}

ParamSettings load_params_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the parameter file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_params_text(text.str(), path);
}

ParamSettings parse_params_text(const std::string& yaml, const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  ParamSettings out;
  out.files.push_back(path);
  if (!root || root.IsNull()) return out;  // an empty file changes nothing
  if (!root.IsMap()) throw ScenarioError(where(path, root) + "a parameter file is a map (e.g. 'gait: {...}')");
  check_unique_keys(root, path);
  parse_map(root, path, "", "", out);
  return out;
}

ParamSettings parse_params_map(const YAML::Node& map, const std::string& file, const std::string& prefix) {
  ParamSettings out;
  if (!map.IsMap()) throw ScenarioError(where(file, map) + "key '" + prefix + "': must be a map of parameters");
  parse_map(map, file, "", prefix, out);
  return out;
}

void check_param_relations(const controller::ControllerParams& p, const ParamSettings& settings,
                           const std::string& context) {
  controller::ParamConflict c{};
  if (controller::check_param_relations(p, &c, 1) == 0) return;
  const int key = static_cast<int>(c.key - kParamTable);
  std::string place = setting_place(settings, key);
  std::string what =
      "key '" + std::string(c.key->name) + "': " + with_unit(param_value_text(*c.key, p), *c.key) + " " + c.rule;
  if (c.other) {
    const int other = static_cast<int>(c.other - kParamTable);
    // The later of the two settings is the one to blame.
    for (auto it = settings.values.rbegin(); it != settings.values.rend(); ++it)
      if (it->index == key || it->index == other) {
        place = it->file + ":" + std::to_string(it->line) + ": ";
        break;
      }
    what += std::string(" ") + c.other->name + " (" + with_unit(param_value_text(*c.other, p), *c.other) + ")";
  }
  throw ScenarioError((place.empty() ? context + ": " : place) + what);
}

void apply_params(const ParamSettings& settings, controller::ControllerParams& p, const std::string& context) {
  for (const ParamSetting& s : settings.values) controller::set_param_value(kParamTable[s.index], p, s.value);
  check_param_relations(p, settings, context);
}

std::string param_value_text(const ParamDesc& d, const controller::ControllerParams& p) {
  const double v = controller::param_value(d, p);
  switch (d.type) {
    case ParamType::kBool:
      return v != 0.0 ? "true" : "false";
    case ParamType::kUint32:
      return std::to_string(static_cast<uint32_t>(v));
    case ParamType::kFloat:
      return float_text(static_cast<float>(v));
  }
  return "";
}

std::string params_yaml(const controller::ControllerParams& p, const std::vector<std::string>& heading) {
  std::ostringstream o;
  for (const std::string& h : heading) o << (h.empty() ? "#" : "# " + h) << "\n";
  std::vector<std::string> open;  // the groups of the previous entry
  for (const ParamDesc& d : kParamTable) {
    std::vector<std::string> parts;
    std::string name = d.name;
    for (size_t dot; (dot = name.find('.')) != std::string::npos; name = name.substr(dot + 1))
      parts.push_back(name.substr(0, dot));
    size_t same = 0;
    while (same < parts.size() && same < open.size() && parts[same] == open[same]) ++same;
    for (size_t k = same; k < parts.size(); ++k) {
      if (k == 0) o << "\n";
      o << std::string(2 * k, ' ') << parts[k] << ":\n";
    }
    if (parts.empty() && !open.empty()) o << "\n";
    open = parts;
    const std::string indent(2 * parts.size(), ' ');
    o << indent << "# " << d.description << "; " << range_text(d) << "\n"
      << indent << name << ": " << param_value_text(d, p) << "\n";
  }
  return o.str();
}

std::string params_canonical_text(const controller::ControllerParams& p) {
  std::string out;
  for (const ParamDesc& d : kParamTable) out.append(d.name).append(": ").append(param_value_text(d, p)).append("\n");
  return out;
}

std::string params_sha256(const controller::ControllerParams& p) {
  return sha256_hex(params_canonical_text(p));
}

std::vector<std::pair<std::string, std::string>> param_differences(const controller::ControllerParams& base,
                                                                   const controller::ControllerParams& p) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const ParamDesc& d : kParamTable)
    if (controller::param_value(d, base) != controller::param_value(d, p))
      out.emplace_back(d.name, param_value_text(d, p));
  return out;
}

}  // namespace hyperdog::sim
