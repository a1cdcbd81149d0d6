// HUD and font: glyph table sanity, text lands where its metrics say, HUD badge colours.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace hyperdog::render
