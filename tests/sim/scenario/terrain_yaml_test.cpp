// The scenario's `terrain` section: pieces in order, files seen from above, every bad input a
// ScenarioError naming the file, the line and the key.

#include "sim/scenario/terrain_yaml.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include "sim/physics/world.hpp"
#include "sim/scenario/scenario.hpp"

namespace hyperdog::sim {
namespace {

const std::string kData = HYPERDOG_TERRAIN_DATA;
const std::string kPath = kData + "/inline.yaml";  // anchors relative files; never read

// A scenario whose `terrain:` key is line 4; `body` starts on line 5.
std::string with_terrain(const std::string& body, const std::string& model_extra = "") {
  return "name: t\nduration_s: 1\nmodel: {file: " + std::string(HYPERDOG_MODEL) + model_extra + "}\nterrain:\n" + body;
}

Scenario parse(const std::string& body, const std::string& model_extra = "") {
  return parse_scenario(with_terrain(body, model_extra), kPath);
}

// The message of the ScenarioError `body` raises ("" when none does).
std::string error_of(const std::string& body) {
  try {
    parse(body);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(TerrainYaml, WithoutTheKeyTheGroundKeepsTheModelsFriction) {
  const Scenario s = parse_scenario(
      "name: t\nduration_s: 1\nmodel: {file: " + std::string(HYPERDOG_MODEL) + ", ground_friction: 0.7}\n", kPath);
  EXPECT_TRUE(s.terrain.ground_plane);
  EXPECT_EQ(s.terrain.ground_friction, 0.7);
  EXPECT_EQ(s.terrain.ground_surface, "ground");
  EXPECT_TRUE(s.terrain.boxes.empty());
  EXPECT_TRUE(s.terrain.grids.empty());
}

TEST(TerrainYaml, GroundMapOverridesTheModelAndPiecesInheritItsFriction) {
  Scenario s = parse(
      "  ground: {friction: 0.8, name: floor}\n  pieces:\n    - box: {size_m: [1, 1, 0.1], position_m: [0, 0, 0.05]}\n",
      ", ground_friction: 0.5");
  EXPECT_TRUE(s.terrain.ground_plane);
  EXPECT_EQ(s.terrain.ground_friction, 0.8);
  EXPECT_EQ(s.terrain.ground_surface, "floor");
  ASSERT_EQ(s.terrain.boxes.size(), 1u);
  EXPECT_EQ(s.terrain.boxes[0].friction, 0.8);
  EXPECT_EQ(s.terrain.boxes[0].surface, "box");
  s = parse("  ground: false\n");
  EXPECT_FALSE(s.terrain.ground_plane);
  World w;
  w.add_terrain(s.terrain);
  EXPECT_EQ(w.terrain_height(0, 0), -std::numeric_limits<double>::infinity());
}

TEST(TerrainYaml, PiecesBuildInOrderWithTheirGeometryNamesAndFriction) {
  const Scenario s = parse(R"(  pieces:
    - slope: {angle_deg: 10, start_x_m: 0.4, length_m: 1.5, width_m: 1.2, plateau_m: 1.0, friction: 0.9, name: ramp}
    - steps: {rise_m: 0.04, run_m: 0.3, count: 3, start_x_m: 0.4, center_y_m: -2, width_m: 1.2, top_m: 1.0}
    - steps: {rise_m: 0.05, count: 1, start_x_m: -1, center_y_m: 2, top_m: 0.5, down: true}
    - box: {size_m: [0.1, 1, 0.05], position_m: [-2, 0, 0.025], rpy_deg: [0, 0, 90], friction: 0.4, name: curb}
    - rough: {amplitude_m: 0.02, cell_m: 0.05, size_m: [1, 0.5], origin_m: [3, 0, 0], seed: 3}
)");
  const TerrainSpec& t = s.terrain;
  ASSERT_EQ(t.boxes.size(), 2u + 3u + 1u + 1u);
  ASSERT_EQ(t.grids.size(), 1u);
  EXPECT_EQ(t.boxes[0].surface, "ramp");
  EXPECT_EQ(t.boxes[1].friction, 0.9);
  EXPECT_EQ(t.boxes[2].surface, "steps");
  EXPECT_EQ(t.boxes[6].surface, "curb");
  EXPECT_EQ(t.grids[0].surface, "rough");
  EXPECT_EQ(t.grids[0].cols, 21);
  EXPECT_EQ(t.grids[0].rows, 11);
  World w;
  w.add_terrain(t);
  const double tan10 = std::tan(10 * std::numbers::pi / 180);
  EXPECT_NEAR(w.terrain_height(1.0, 0.5), 0.6 * tan10, 1e-12);
  EXPECT_NEAR(w.terrain_height(2.5, -0.5), 1.5 * tan10, 1e-12);
  EXPECT_NEAR(w.terrain_height(0.5, -2), 0.04, 1e-12);
  EXPECT_NEAR(w.terrain_height(1.9, -2), 0.12, 1e-12);
  EXPECT_NEAR(w.terrain_height(-1.2, 2), 0.05, 1e-12);
  EXPECT_EQ(w.terrain_height(-0.9, 2), 0.0);
  // Turned 90 degrees: 1 m along x, 0.1 m along y.
  EXPECT_NEAR(w.terrain_height(-2.45, 0.0), 0.05, 1e-12);
  EXPECT_EQ(w.terrain_height(-2.0, 0.1), 0.0);
  EXPECT_EQ(w.set_surface_friction("curb", 1.0), 1);
  EXPECT_EQ(w.set_surface_friction("ramp", 1.0), 2);
  EXPECT_EQ(w.set_surface_friction("steps", 1.0), 4);
}

TEST(TerrainYaml, RoughSeedDefaultsToTheScenarioSeedAndSelectsTheSurface) {
  auto heights = [](const std::string& seed_line, const std::string& rough_seed) {
    const std::string yaml = "name: t\nduration_s: 1\n" + seed_line + "model: {file: " + std::string(HYPERDOG_MODEL) +
                             "}\nterrain:\n  pieces:\n    - rough: {amplitude_m: 0.03, size_m: [1, 1]" + rough_seed +
                             "}\n";
    return parse_scenario(yaml, kPath).terrain.grids.at(0).heights_m;
  };
  EXPECT_EQ(heights("seed: 5\n", ""), heights("", ", seed: 5"));
  EXPECT_NE(heights("seed: 5\n", ""), heights("seed: 6\n", ""));
  const auto h = heights("", "");
  EXPECT_NEAR(*std::max_element(h.begin(), h.end()) - *std::min_element(h.begin(), h.end()), 2 * 0.03, 1e-15);
}

// asym*.png: 4 x 3 px, image row i (top first) and column j hold (20 i + 60 j) / 255 of full
// scale. Seen from above, the top row is the +y edge: grid row r = 2 - i.
TEST(TerrainYaml, PngHeightfieldsLoadSeenFromAbove) {
  for (const char* file : {"asym8.png", "asym16.png"}) {
    const Scenario s = parse(std::string("  pieces:\n    - heightfield: {file: ") + file +
                             ", cell_m: 0.1, height_m: 0.255, origin_m: [-1, 2, 0.01], name: img}\n");
    ASSERT_EQ(s.terrain.grids.size(), 1u);
    const TerrainGrid& g = s.terrain.grids[0];
    EXPECT_EQ(g.rows, 3);
    EXPECT_EQ(g.cols, 4);
    EXPECT_EQ(g.surface, "img");
    World w;
    w.add_terrain(s.terrain);
    const bool wide = std::string(file) == "asym16.png";
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) {
        const int i = 2 - r;  // image row
        const double expected =
            0.01 + (wide ? (5000.0 * i + 15000.0 * c) / 65535 : (20.0 * i + 60.0 * c) / 255) * 0.255;
        EXPECT_NEAR(w.terrain_height(-1 + 0.1 * c, 2 + 0.1 * r), expected, 1e-12) << file << " r " << r << " c " << c;
      }
  }
}

TEST(TerrainYaml, CsvHeightfieldLoadsSeenFromAbove) {
  // heights.csv: line i (after the comment, blank lines skipped) holds 0.1 i + 0.01 c.
  const Scenario s = parse("  pieces:\n    - heightfield: {file: heights.csv, cell_m: 0.2, origin_m: [1, 1, 0]}\n");
  const TerrainGrid& g = s.terrain.grids.at(0);
  EXPECT_EQ(g.rows, 3);
  EXPECT_EQ(g.cols, 4);
  EXPECT_EQ(g.surface, "heightfield");
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) EXPECT_NEAR(grid_height(g, 1 + 0.2 * c, 1 + 0.2 * r), 0.1 * (2 - r) + 0.01 * c, 1e-12);
  // Between samples: on the triangle of the diagonal (r, c) - (r + 1, c + 1).
  EXPECT_NEAR(grid_height(g, 1.15, 1.05), 0.2 + 0.01 * 0.75 - 0.1 * 0.25, 1e-12);
}

struct BadCase {
  std::string body;      // the lines after `terrain:` (line 5 on)
  std::string expected;  // a substring of the message
};

TEST(TerrainYaml, EveryBadInputNamesTheFileLineAndKey) {
  const std::string at = kPath + ":";
  const std::string piece = "  pieces:\n    - steps:\n";  // lines 5 and 6; keys from line 7
  const std::vector<BadCase> cases = {
      {"  floor: true\n", at + "5: unknown key 'terrain.floor'"},
      {"  ground: maybe\n", at + "5: key 'terrain.ground': must be true, false or a map"},
      {"  ground: {friction: -1}\n", at + "5: key 'terrain.ground.friction': must be >= 0"},
      {"  pieces: {steps: {}}\n", at + "5: key 'terrain.pieces': must be a list"},
      {piece + "        rise_m: 0.04\n        raise_m: 0.04\n",
       at + "8: unknown key 'terrain.pieces[0].steps.raise_m'"},
      {piece + "        rise_m: -0.04\n", at + "7: key 'terrain.pieces[0].steps.rise_m': must be positive"},
      {piece + "        rise_m: .nan\n", at + "7: key 'terrain.pieces[0].steps.rise_m': must be finite"},
      {piece + "        rise_m: 0.04\n        count: 0\n",
       at + "8: key 'terrain.pieces[0].steps.count': must be a whole number"},
      {piece + "        rise_m: 0.04\n        count: 2.5\n", at + "8: key 'terrain.pieces[0].steps.count'"},
      {piece + "        rise_m: 0.04\n        count: 3\n",
       "key 'terrain.pieces[0].steps.run_m': stairs (count > 1) need run_m"},
      {piece + "        rise_m: 0.04\n        friction: -0.5\n",
       at + "8: key 'terrain.pieces[0].steps.friction': must be >= 0"},
      {piece + "        rise_m: 0.04\n        name: '*'\n", at + "8: key 'terrain.pieces[0].steps.name'"},
      {"  pieces:\n    - box: {size_m: [1, 1, 1], position_m: [0, 0, 0]}\n    - slope:\n        angle_deg: 70\n        "
       "length_m: 1\n",
       at + "8: key 'terrain.pieces[1].slope.angle_deg': must be in (0, 60) degrees"},
      {"  pieces:\n    - slope: {angle_deg: 10}\n", at + "6: missing key 'terrain.pieces[0].slope.length_m'"},
      {"  pieces:\n    - stairs: {rise_m: 0.1}\n", at + "6: unknown key 'terrain.pieces[0].stairs'"},
      {"  pieces:\n    - box: {size_m: [1, 1, 1], position_m: [0, 0, 0]}\n      slope: {angle_deg: 5, length_m: 1}\n",
       at + "6: key 'terrain.pieces[0]': must be one of slope, steps, box, heightfield or rough"},
      {"  pieces:\n    - box: {size_m: [1, 0, 1], position_m: [0, 0, 0]}\n",
       at + "6: key 'terrain.pieces[0].box.size_m': must be positive"},
      {"  pieces:\n    - box: {size_m: [1, 1], position_m: [0, 0, 0]}\n",
       at + "6: key 'terrain.pieces[0].box.size_m': must be a list of 3"},
      {"  pieces:\n    - box: {size_m: [1, 1, 1]}\n", "key 'terrain.pieces[0].box.position_m': a box needs position_m"},
      {"  pieces:\n    - rough: {amplitude_m: 0.02, size_m: [0, 1]}\n",
       at + "6: key 'terrain.pieces[0].rough.size_m': must be positive"},
      {"  pieces:\n    - rough: {amplitude_m: 0.02, size_m: [1, 1], cell_m: 0.0001}\n",
       "key 'terrain.pieces[0].rough.cell_m': too fine"},
      {"  pieces:\n    - rough: {amplitude_m: 0.02, size_m: [1, 1], seed: -3}\n", "key 'terrain.pieces[0].rough.seed'"},
      // Files: the scenario's line for a missing or misnamed file ...
      {"  pieces:\n    - heightfield:\n        cell_m: 0.1\n        file: missing.png\n        height_m: 0.1\n",
       at + "8: key 'terrain.pieces[0].heightfield.file': file not found: " + kData + "/missing.png"},
      {"  pieces:\n    - heightfield: {file: heights.txt, cell_m: 0.1}\n",
       at + "6: key 'terrain.pieces[0].heightfield.file': must be a .png"},
      {"  pieces:\n    - heightfield: {file: heights.csv, cell_m: 0.1, height_m: 1}\n",
       "heightfield.height_m': only for images"},
      {"  pieces:\n    - heightfield: {file: asym8.png, cell_m: 0.1}\n",
       "missing key 'terrain.pieces[0].heightfield.height_m'"},
      // ... the CSV file's own line, then where the scenario names it ...
      {"  pieces:\n    - heightfield: {file: bad_number.csv, cell_m: 0.1}\n",
       kData + "/bad_number.csv:2: value 3 'abc' is not a number (key 'terrain.pieces[0].heightfield.file' at " + at +
           "6)"},
      {"  pieces:\n    - heightfield: {file: ragged.csv, cell_m: 0.1}\n",
       kData + "/ragged.csv:3: 2 values, but the first row (line 1) has 3"},
      {"  pieces:\n    - heightfield: {file: nan.csv, cell_m: 0.1}\n",
       kData + "/nan.csv:2: value 2 'nan' is not finite"},
      {"  pieces:\n    - heightfield: {file: one_row.csv, cell_m: 0.1}\n",
       kData + "/one_row.csv: wrong size: 1 rows x 3 columns"},
      // ... and the image file for images.
      {"  pieces:\n    - heightfield: {file: not_png.png, cell_m: 0.1, height_m: 0.1}\n",
       kData + "/not_png.png: not a PNG file (key 'terrain.pieces[0].heightfield.file' at " + at + "6)"},
      {"  pieces:\n    - heightfield: {file: rgb.png, cell_m: 0.1, height_m: 0.1}\n",
       kData + "/rgb.png: must be a grayscale PNG"},
      {"  pieces:\n    - heightfield: {file: one_row.png, cell_m: 0.1, height_m: 0.1}\n",
       kData + "/one_row.png: wrong size: 3 x 1 px"},
      {"  pieces:\n    - heightfield: {file: truncated.png, cell_m: 0.1, height_m: 0.1}\n",
       kData + "/truncated.png: unreadable PNG"},
  };
  for (const BadCase& c : cases) {
    const std::string message = error_of(c.body);
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "terrain:\n"
        << c.body << "gave: " << message << "\nwanted: " << c.expected;
  }
}

TEST(TerrainYaml, DemoScenarioFileLoadsAndBuilds) {
  const Scenario s = load_scenario(kData + "/terrain_demo.yaml");
  EXPECT_FALSE(s.terrain.boxes.empty());
  EXPECT_EQ(s.terrain.grids.size(), 2u);
  World w;
  EXPECT_NO_THROW(w.add_terrain(s.terrain));
}

}  // namespace
}  // namespace hyperdog::sim

namespace hyperdog::sim {
namespace {

// A scenario with `seed: 4` and one rough patch, with its own seed or without.
Scenario rough_with(const std::string& rough_seed, std::optional<uint64_t> override_seed) {
  ScenarioOverrides o;
  o.seed = override_seed;
  return parse_scenario("name: t\nseed: 4\nduration_s: 1\nmodel: " + std::string(HYPERDOG_MODEL) +
                            "\nterrain:\n  pieces:\n    - rough: {amplitude_m: 0.02, cell_m: 0.05, size_m: [1, 0.5]" +
                            rough_seed + "}\n",
                        kPath, o);
}

TEST(TerrainYaml, RoughGroundWithoutItsOwnSeedFollowsAnOverriddenScenarioSeed) {
  // Without its own seed: the scenario's, or the one that overrides it (as `run --seed`).
  const Scenario own = rough_with("", std::nullopt), same = rough_with("", 4), other = rough_with("", 5);
  EXPECT_EQ(own.seed, 4u);
  EXPECT_EQ(other.seed, 5u);
  ASSERT_EQ(own.terrain.grids.size(), 1u);
  EXPECT_EQ(own.terrain.grids[0].heights_m, same.terrain.grids[0].heights_m);
  EXPECT_NE(own.terrain.grids[0].heights_m, other.terrain.grids[0].heights_m);
  // With its own seed: the same ground whatever the scenario's seed.
  const Scenario fixed = rough_with(", seed: 3", std::nullopt), fixed_other = rough_with(", seed: 3", 5);
  EXPECT_EQ(fixed_other.seed, 5u);
  EXPECT_EQ(fixed.terrain.grids[0].heights_m, fixed_other.terrain.grids[0].heights_m);
  EXPECT_NE(fixed.terrain.grids[0].heights_m, own.terrain.grids[0].heights_m);
}

TEST(Scenario, SeedTextIsADecimalIntegerOfAtMost64Bits) {
  uint64_t s = 0;
  EXPECT_TRUE(parse_seed("0", s));
  EXPECT_EQ(s, 0u);
  EXPECT_TRUE(parse_seed("18446744073709551615", s));
  EXPECT_EQ(s, 18446744073709551615ull);
  for (const char* bad :
       {"", "-1", "+1", "1.5", "1e3", "0x10", " 1", "1 ", "abc", "18446744073709551616", "999999999999999999999"})
    EXPECT_FALSE(parse_seed(bad, s)) << bad;
}

}  // namespace
}  // namespace hyperdog::sim
