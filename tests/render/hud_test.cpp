// HUD and font: glyph table sanity, text lands where its metrics say, HUD badge colours.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "render/font5x7.hpp"
#include "render/hud.hpp"

namespace hyperdog::render {
namespace {

Image blank(int w, int h, uint8_t v) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<size_t>(w) * h * 3, v);
  return img;
}

int lit_cells(const font::GlyphRows& g) {
  int n = 0;
  for (uint8_t row : g) n += __builtin_popcount(row);
  return n;
}

TEST(Font, EveryPrintableGlyphIsDrawnAndDistinct) {
  // Space is empty; every other glyph has lit cells within 5 columns; no two glyphs alike.
  std::set<font::GlyphRows> seen;
  for (int c = font::kFirstChar; c <= font::kLastChar; ++c) {
    const font::GlyphRows& g = font::glyph(static_cast<char>(c));
    if (c == ' ') {
      EXPECT_EQ(lit_cells(g), 0);
    } else {
      EXPECT_GT(lit_cells(g), 0) << static_cast<char>(c);
    }
    for (uint8_t row : g) EXPECT_LT(row, 1u << font::kGlyphWidth_px);
    EXPECT_TRUE(seen.insert(g).second) << "duplicate glyph " << static_cast<char>(c);
  }
  // Outside the table: '?'.
  EXPECT_EQ(font::glyph('\n'), font::glyph('?'));
}

TEST(Hud, TextPixelsMatchTheGlyphArt) {
  // "|" is a single column (column 2); drawn at scale 3 at (10, 20) it lights exactly
  // x in [16, 19) for y in [20, 41).
  Image img = blank(64, 64, 0);
  draw_text(img, 10, 20, "|", {255, 255, 255}, 3);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool inside = x >= 16 && x < 19 && y >= 20 && y < 41;
      EXPECT_EQ(img.pixel(x, y)[0], inside ? 255 : 0) << x << "," << y;
    }
  }
  EXPECT_EQ(text_width_px("abc", 2), 36);
}

TEST(Hud, DrawingClipsAtTheBorder) {
  // Text and rectangles across every border of a 20 x 10 image: the image is the same drawing
  // made unclipped in a larger one, cropped (nothing wraps to another row), and guard bytes
  // after its buffer are untouched.
  constexpr int kW = 20, kH = 10, kOffset = 16, kGuardBytes = 64;
  const auto draw = [](Image& img, int dx, int dy) {
    draw_text(img, 15 + dx, 5 + dy, "WWWW", {255, 0, 0}, 2);
    draw_text(img, -7 + dx, -3 + dy, "W", {255, 0, 0}, 2);
    fill_rect(img, -5 + dx, -5 + dy, 100, 2, {1, 2, 3});
    fill_rect(img, -5 + dx, 8 + dy, 100, 5, {1, 2, 3});
  };
  Image small = blank(kW, kH, 0);
  small.rgb.resize(small.rgb.size() + kGuardBytes, 0xAB);
  draw(small, 0, 0);
  Image big = blank(128, 48, 0);
  draw(big, kOffset, kOffset);
  int lit = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(small.pixel(x, y)[c], big.pixel(x + kOffset, y + kOffset)[c]) << x << "," << y;
      lit += small.pixel(x, y)[0] != 0;
    }
  }
  EXPECT_GT(lit, 2 * kW);  // the bottom rectangle's two rows and text
  for (size_t i = static_cast<size_t>(kW) * kH * 3; i < small.rgb.size(); ++i) ASSERT_EQ(small.rgb[i], 0xAB) << i;
}

TEST(Hud, PanelAndStatusBadge) {
  // Top-left panel darkens the image; the badge at the top right is green for PASS, red for FAIL.
  for (const char* status : {"PASS", "FAIL"}) {
    Image img = blank(640, 480, 200);
    Hud hud;
    hud.scenario = "walk_forward";
    hud.status = status;
    hud.contact = {true, false, true, false};
    draw_hud(img, hud);
    EXPECT_LT(img.pixel(2, 2)[0], 200);              // panel shade
    EXPECT_EQ(img.pixel(320, 240)[0], 200);          // middle untouched
    const uint8_t* badge = img.pixel(640 - 12, 10);  // inside the badge margin
    if (std::string(status) == "PASS") {
      EXPECT_GT(badge[1], badge[0]);
    } else {
      EXPECT_GT(badge[0], badge[1]);
    }
  }
  EXPECT_EQ(hud_scale(240), 1);
  EXPECT_EQ(hud_scale(480), 2);
  EXPECT_EQ(hud_scale(1080), 4);
}

TEST(Hud, DefaultPanelLinesWithoutTheOptionalFields) {
  // A Hud without attitude, failsafe or expectations: the five lines of the basic layout.
  Hud hud;
  hud.scenario = "walk";
  hud.gait_name = "trot";
  hud.t_s = 1.5;
  const std::vector<HudLine> lines = hud_panel_lines(hud);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0].text, "walk");
  EXPECT_EQ(lines[1].text, "t 1.500 s  gait trot");
  EXPECT_EQ(lines[2].text, "     vx    vy    wz");
  EXPECT_TRUE(hud_expectation_lines(hud).empty());
}

TEST(Hud, AttitudeHeightAndFailsafeLines) {
  Hud hud;
  hud.roll_deg = 1.04;
  hud.pitch_deg = -2.0;
  hud.height_m = 0.25;
  hud.failsafe = "normal";
  std::vector<HudLine> lines = hud_panel_lines(hud);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[2].text, "roll +1.0  pitch -2.0 deg  h 0.250 m");
  EXPECT_EQ(lines[3].text, "failsafe normal");
  const Rgb normal = lines[3].rgb;
  // Another failsafe state stands out in another colour; no height: no "h".
  hud.failsafe = "fallen";
  hud.height_m = std::numeric_limits<double>::quiet_NaN();
  lines = hud_panel_lines(hud);
  EXPECT_EQ(lines[2].text, "roll +1.0  pitch -2.0 deg");
  EXPECT_EQ(lines[3].text, "failsafe fallen");
  EXPECT_NE(lines[3].rgb, normal);
}

TEST(Hud, ExpectationLinesCarryVerdictTagAndValue) {
  Hud hud;
  hud.expectations = {{"tilt", 3.214, "deg", HudVerdict::kPassing},
                      {"stand", 0.05, "m", HudVerdict::kFailed},
                      {"reach", std::numeric_limits<double>::quiet_NaN(), "s", HudVerdict::kPending}};
  const std::vector<HudLine> lines = hud_expectation_lines(hud);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0].tag, " OK ");
  EXPECT_EQ(lines[0].text, "tilt  3.21 deg");
  EXPECT_EQ(lines[1].tag, "FAIL");
  EXPECT_EQ(lines[1].text, "stand  0.05 m");
  EXPECT_EQ(lines[2].tag, "WAIT");
  EXPECT_EQ(lines[2].text, "reach");  // no value yet
  // Green for passing, red for failed, grey for pending.
  EXPECT_GT(lines[0].tag_rgb[1], 2 * lines[0].tag_rgb[0]);
  EXPECT_GT(lines[1].tag_rgb[0], 2 * lines[1].tag_rgb[1]);
  EXPECT_LT(std::abs(lines[2].tag_rgb[0] - lines[2].tag_rgb[1]), 20);
}

// Rows from the top where column 1 (left margin, never text) is darker than the background.
int shaded_rows(const Image& img, uint8_t background) {
  int rows = 0;
  while (rows < img.height && img.pixel(1, rows)[0] < background) ++rows;
  return rows;
}

TEST(Hud, ScaleFactorSizesThePanel) {
  // At 480 px the glyphs are 2x: factor 0.5 gives 1x, 1 gives 2x, 1.5 gives 3x, and the
  // panel's height follows (n lines * pitch + margins, all in glyph pixels).
  Hud hud;
  hud.scenario = "walk";
  int rows[3] = {};
  const double factors[3] = {0.5, 1.0, 1.5};
  for (int i = 0; i < 3; ++i) {
    Image img = blank(640, 480, 200);
    draw_hud(img, hud, factors[i]);
    rows[i] = shaded_rows(img, 200);
    EXPECT_EQ(img.pixel(639, 479)[0], 200);  // bottom right untouched
  }
  EXPECT_GT(rows[0], 20);
  EXPECT_EQ(rows[1], 2 * rows[0]);
  EXPECT_EQ(rows[2], 3 * rows[0]);
  EXPECT_EQ(hud_glyph_scale(480, 0.5), 1);
  EXPECT_EQ(hud_glyph_scale(480, 1.0), hud_scale(480));
  EXPECT_EQ(hud_glyph_scale(240, 0.25), 1);  // never below 1
  // The default factor is the automatic size.
  Image a = blank(640, 480, 200), b = blank(640, 480, 200);
  draw_hud(a, hud);
  draw_hud(b, hud, 1.0);
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(Hud, ExpectationPanelColoursTheVerdictAtTheBottomLeft) {
  // 320 x 240 (glyphs 1x): one expectation line, its tag's top row at y = 240 - 15 + 3.
  const auto tag_pixel = [](std::vector<HudExpectation> e) {
    Image img = blank(320, 240, 200);
    Hud hud;
    hud.expectations = std::move(e);
    draw_hud(img, hud);
    const uint8_t* p = img.pixel(5, 228);
    return Rgb{p[0], p[1], p[2]};
  };
  const Rgb none = tag_pixel({});
  const Rgb failed = tag_pixel({{"tilt", 12.0, "deg", HudVerdict::kFailed}});
  const Rgb passing = tag_pixel({{"tilt", 2.0, "deg", HudVerdict::kPassing}});
  EXPECT_EQ(none, (Rgb{200, 200, 200}));  // no expectations: nothing drawn there
  EXPECT_GT(failed[0], 150);
  EXPECT_LT(failed[1], 80);
  EXPECT_GT(passing[1], 120);
  EXPECT_LT(passing[0], 80);
}

TEST(Hud, ExpectationsBeyondTheRoomLeftAreSummarised) {
  // 40 expectations on a 240 px image (glyphs 1x: 10 px pitch, 4 px margins): the panel holds
  // (240 - top panel - 3 margins) / pitch lines, stops below the top panel, and its last line
  // is "+N more" for the rest.
  Hud hud;
  for (int i = 0; i < 40; ++i)
    hud.expectations.push_back({std::string("e") += std::to_string(i), 1.0, "m", HudVerdict::kPassing});
  Image img = blank(320, 240, 200);
  draw_hud(img, hud);
  const int top = shaded_rows(img, 200);
  const int rows = (240 - top - 12) / 10;
  ASSERT_GE(rows, 2);
  const int panel_top = 240 - (rows * 10 + 5);
  EXPECT_GE(panel_top, top);
  EXPECT_EQ(img.pixel(1, panel_top - 1)[0], 200);
  EXPECT_LT(img.pixel(1, panel_top)[0], 200);
  // The last line's lit pixels are exactly those of the text "+N more" at its place.
  const int y = panel_top + 4 + (rows - 1) * 10;
  Image ref = blank(320, 240, 0);
  const std::string more = (std::string("+") += std::to_string(40 - (rows - 1))) += " more";
  draw_text(ref, 4, y, more, {255, 255, 255}, 1);
  const uint8_t shaded = img.pixel(1, y)[0];
  int lit = 0;
  for (int py = y; py < y + 7; ++py) {
    for (int px = 0; px < 4 + text_width_px(more, 1); ++px) {
      EXPECT_EQ(img.pixel(px, py)[0] != shaded, ref.pixel(px, py)[0] != 0) << px << "," << py;
      lit += ref.pixel(px, py)[0] != 0;
    }
  }
  EXPECT_GT(lit, 20);
}

}  // namespace
}  // namespace hyperdog::render
