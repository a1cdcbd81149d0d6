// The table of expectation kinds against scenarios/README.md ("expect"): the same kinds in
// the same order, every key a kind takes documented in its row, every kind parsing an item
// that uses all its keys, and the unknown-key error listing exactly the row's keys. A new
// kind is its file and row in sim/expect/, an example here, and its README row.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "sim/expect/kinds.hpp"
#include "sim/scenario/expectation_yaml.hpp"

namespace hyperdog::sim {
namespace {

// The README's `expect` table: kind -> its parameters column.
std::vector<std::pair<std::string, std::string>> documented_kinds() {
  std::ifstream in(HYPERDOG_SCENARIO_README);
  EXPECT_TRUE(in) << HYPERDOG_SCENARIO_README;
  std::vector<std::pair<std::string, std::string>> rows;
  std::string line;
  bool in_section = false;
  while (std::getline(in, line)) {
    if (line.rfind("### ", 0) == 0 || line.rfind("## ", 0) == 0) in_section = line == "### expect";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    // | `kind` | metric | parameters |
    const size_t name_end = line.find('`', 3);
    const size_t params = line.rfind(" | ", line.size() - 2);
    rows.emplace_back(line.substr(3, name_end - 3), line.substr(params + 3));
  }
  return rows;
}

// The backquoted words of a README cell.
std::set<std::string> backquoted(const std::string& cell) {
  std::set<std::string> out;
  for (size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a + 1)) {
    const size_t b = cell.find('`', a + 1);
    if (b == std::string::npos) break;
    out.insert(cell.substr(a + 1, b - a - 1));
    a = b;
  }
  return out;
}

// The controller drive and a link loss, so that every kind's every key is allowed.
Scenario scenario() {
  Scenario s;
  s.path = "kinds.yaml";
  s.duration_s = 10.0;
  s.drive = Drive::kController;
  LinkLoss loss;
  loss.from_s = 3.0;
  loss.to_s = 4.0;
  s.gamepad.link_loss = {loss};
  return s;
}

// The expect list starts on line 2.
Scenario parse(const std::string& list) {
  Scenario s = scenario();
  YamlMap top(YAML::Load("expect:\n" + list), "kinds.yaml", "");
  read_expectations(top, s);
  top.finish();
  return s;
}

// One item per kind using every key the kind takes (besides name, from_s, to_s).
const std::map<std::string, std::string> kEveryKey = {
    {"no_fall", "{tilt_deg: 45}"},
    {"distance", "{min_m: 0.5, max_m: 2, direction_deg: 90}"},
    {"heading_change", "{min_deg: -10, max_deg: 10}"},
    {"height", "{min_m: 0.2, max_m: 0.3}"},
    {"max_tilt", "{max_deg: 10}"},
    {"max_stance_slip", "{max_m: 0.02}"},
    {"max_tracking_error", "{max_deg: 5}"},
    {"max_paw_compression", "{max_m: 0.009}"},
    {"max_servo_current", "{max_A: 2}"},
    {"event", "{event: servo_fault, servo: 2, fault: dead, within_s: 1.5, after: link_loss}"},
    {"signal", "{signal: link_z_m, link: FR_paw_link, stat: max, min: 0.01, max: 0.1}"},
    {"speed_ratio", "{min: 0.9, max: 1.1}"},
    {"heading_drift", "{min_deg: 0, max_deg: 5}"},
    {"mean_stance_slip", "{max_m: 0.003}"},
    {"min_swing_clearance", "{min_m: 0.01, edge_s: 0.05}"},
};

std::string error_of(const std::string& list) {
  try {
    parse(list);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ExpectationKinds, TheTableIsTheDocumentedKindsInOrder) {
  std::vector<std::string> table, readme;
  for (const ExpectationKind* k : expectation_kinds()) table.emplace_back(k->name);
  for (const auto& [kind, params] : documented_kinds()) readme.push_back(kind);
  EXPECT_EQ(table, readme);
  EXPECT_EQ(table.size(), 15u);
  for (const std::string& name : table) EXPECT_EQ(find_expectation_kind(name)->name, name);
  EXPECT_EQ(find_expectation_kind("max_speed"), nullptr);
}

TEST(ExpectationKinds, EveryKeyIsDocumentedInItsRow) {
  std::map<std::string, std::string> readme;
  for (const auto& [kind, params] : documented_kinds()) readme[kind] = params;
  for (const ExpectationKind* k : expectation_kinds()) {
    const std::set<std::string> documented = backquoted(readme[std::string(k->name)]);
    for (const char* key : k->keys) EXPECT_TRUE(documented.count(key)) << k->name << ": " << key << " not in README";
  }
}

TEST(ExpectationKinds, EveryKindParsesAllItsKeys) {
  std::string body;
  for (const ExpectationKind* k : expectation_kinds()) {
    const std::string name(k->name);
    ASSERT_TRUE(kEveryKey.count(name)) << "no example for " << name;
    // The example uses exactly the row's keys.
    const YAML::Node example = YAML::Load(kEveryKey.at(name));
    std::set<std::string> used, keys(k->keys.begin(), k->keys.end());
    for (const auto& kv : example) used.insert(kv.first.as<std::string>());
    EXPECT_EQ(used, keys) << name;
    body += "  - " + name + ": " + kEveryKey.at(name) + "\n";
  }
  const Scenario s = parse(body);
  ASSERT_EQ(s.expectations.size(), expectation_kinds().size());
  for (size_t i = 0; i < s.expectations.size(); ++i) {
    const Expectation& e = s.expectations[i];
    EXPECT_EQ(e.kind, expectation_kinds()[i]);
    EXPECT_EQ(e.name, e.kind_name());
    EXPECT_EQ(e.line, static_cast<int>(2 + i));
    EXPECT_NE(e.params, nullptr);
  }
}

TEST(ExpectationKinds, AnUnknownKeyListsTheRowsKeys) {
  for (const ExpectationKind* k : expectation_kinds()) {
    const std::string name(k->name);
    std::string list = "name, from_s, to_s";
    for (const char* key : k->keys) list += std::string(", ") + key;
    const std::string msg = error_of("  - " + name + ": {typo: 1}\n");
    EXPECT_NE(
        msg.find("kinds.yaml:2: key 'expect[0]." + name + ".typo': unknown key (" + name + " takes " + list + ")"),
        std::string::npos)
        << msg;
  }
}

}  // namespace
}  // namespace hyperdog::sim
