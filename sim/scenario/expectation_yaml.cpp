// The scenario file's `expect` section: a list of single-key maps, kind -> parameters. The
// list, the common keys (name, from_s, to_s) and the names are read here; each kind's own
// keys by its row (sim/expect/kinds/).

#include "sim/scenario/expectation_yaml.hpp"

#include <algorithm>
#include <vector>

namespace hyperdog::sim {
namespace {

std::string join(ExpectationKinds kinds) {
  std::string out;
  for (const ExpectationKind* k : kinds) out.append(out.empty() ? "" : ", ").append(k->name);
  return out;
}

// Errors on the first key the kind does not take, listing the ones it does.
void allow_keys(const YamlMap& p, const ExpectationKind& k) {
  std::vector<const char*> known = {"name", "from_s", "to_s"};
  known.insert(known.end(), k.keys.begin(), k.keys.end());
  for (const std::string& key : p.keys()) {
    if (std::find_if(known.begin(), known.end(), [&](const char* n) { return key == n; }) != known.end()) continue;
    std::string list;
    for (const char* n : known) list.append(list.empty() ? "" : ", ").append(n);
    p.fail(key, "unknown key (" + std::string(k.name) + " takes " + list + ")");
  }
}

Expectation read_one(const YAML::Node& node, const std::string& key, YamlMap& top, const ParseContext& context,
                     ExpectationKinds kinds) {
  if (!node.IsMap() || node.size() != 1)
    throw ScenarioError(where(top.file(), node) + "key '" + key + "': must be a map with one key, the kind (" +
                        join(kinds) + ")");
  YamlMap outer(node, top.file(), key);
  const std::string kind = outer.keys().front();
  Expectation e;
  e.kind = find_expectation_kind(kind, kinds);
  if (!e.kind) outer.fail(kind, "unknown expectation kind '" + kind + "' (known: " + join(kinds) + ")");
  e.line = node.Mark().line + 1;

  // Parameters: a map, or nothing for kinds without required keys (`- no_fall:`).
  YAML::Node params = outer.take(kind);
  if (params.IsNull()) params = YAML::Node(YAML::NodeType::Map);
  if (!params.IsMap()) outer.fail(kind, "the parameters must be a map, e.g. " + kind + ": {...}");
  YamlMap p(params, top.file(), outer.full(kind));
  allow_keys(p, *e.kind);

  // Common keys: the window within [0, duration_s].
  const double duration_s = context.duration_s;
  e.name = p.string("name");
  if (p.has("name") && e.name.empty()) p.fail("name", "must not be empty");
  e.from_s = p.number("from_s", 0.0);
  e.to_s = p.number("to_s", duration_s);
  if (e.from_s < 0.0 || e.from_s >= duration_s)
    p.fail("from_s", "must be in [0, duration_s) = [0, " + num(duration_s) + "), got " + num(e.from_s));
  if (e.to_s > duration_s) p.fail("to_s", "must be <= duration_s (" + num(duration_s) + "), got " + num(e.to_s));
  if (!(e.to_s > e.from_s))
    p.fail(p.has("to_s") ? "to_s" : "from_s",
           "needs from_s < to_s (from_s " + num(e.from_s) + ", to_s " + num(e.to_s) + ")");

  // The kind's own parameters.
  KindReader r(outer, p, node, kind, context, e.from_s, e.to_s);
  e.params = e.kind->parse(r);
  p.finish();
  outer.finish();
  return e;
}

}  // namespace

void read_expectations(YamlMap& top, Scenario& s, ExpectationKinds kinds) {
  if (!top.has("expect")) return;
  const YAML::Node list = top.take("expect");
  if (list.IsNull()) return;
  if (!list.IsSequence()) top.fail(list, "expect", "must be a list of single-key maps, e.g. - max_tilt: {max_deg: 10}");

  // What the kinds check their parameters against.
  ParseContext context;
  context.duration_s = s.duration_s;
  context.controller_drive = s.drive == Drive::kController;
  context.actuator_models = s.actuator_models;
  for (const LinkLoss& l : s.gamepad.link_loss) context.link_loss_from_s.push_back(l.from_s);
  for (const Push& push : s.disturbances.pushes) context.push_t_s.push_back(push.t_s);

  std::vector<Expectation> out;
  std::vector<std::string> keys;
  for (size_t i = 0; i < list.size(); ++i) {
    keys.push_back("expect[" + std::to_string(i) + "]");
    out.push_back(read_one(list[i], keys.back(), top, context, kinds));
  }

  // Names: given ones as they are, the others the kind (kind_N when the kind repeats).
  for (size_t i = 0; i < out.size(); ++i) {
    if (!out[i].name.empty()) continue;
    const auto same = [&](const Expectation& o) { return o.kind == out[i].kind; };
    const auto count = std::count_if(out.begin(), out.end(), same);
    const auto nth = std::count_if(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(i), same) + 1;
    const std::string kind(out[i].kind->name);
    out[i].name = count == 1 ? kind : kind + "_" + std::to_string(nth);
  }
  for (size_t i = 0; i < out.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (out[i].name == out[j].name)
        throw ScenarioError(where(top.file(), list[i]) + "key '" + keys[i] + "." + std::string(out[i].kind->name) +
                            ".name': duplicate expectation name '" + out[i].name + "' (also line " +
                            std::to_string(out[j].line) + "; unnamed ones are named after their kind)");
  s.expectations = std::move(out);
}

}  // namespace hyperdog::sim
