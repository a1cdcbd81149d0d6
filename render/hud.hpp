#pragma once
// The HUD overlay and text, drawn on the CPU into a rendered image with the built-in
// 5 x 7 font (render/font5x7.hpp).

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/scene.hpp"

namespace hyperdog::render {

using Rgb = std::array<uint8_t, 3>;

/// Glyph magnification for an image `height_px` tall: 1 below 480 px, 2 below 720, ...
int hud_scale(int height_px);
/// The magnification the HUD uses: hud_scale(height_px) times `factor`
/// (RenderOptions::hud_scale), rounded to the nearest whole number, at least 1.
int hud_glyph_scale(int height_px, double factor);
/// Width [px] of `text` at `scale` (6 px advance per character, 1 px spacing included).
int text_width_px(std::string_view text, int scale);
/// Draws `text` with its top-left corner at (x, y) [px]; clipped to the image.
void draw_text(Image& image, int x, int y, std::string_view text, const Rgb& rgb, int scale);
/// Multiplies the pixels of a rectangle by `factor` (0..1), clipped to the image.
void shade_rect(Image& image, int x, int y, int w, int h, float factor);
/// Fills a rectangle with one colour, clipped to the image.
void fill_rect(Image& image, int x, int y, int w, int h, const Rgb& rgb);

/// One line of HUD text: an optional tag (a filled badge in `tag_rgb`, white letters) and
/// the text after it in `rgb`.
struct HudLine {
  std::string text;
  Rgb rgb{};
  std::string tag;  // empty: no badge
  Rgb tag_rgb{};
};

/// The top-left panel's text lines, top first: scenario; time and gait; roll, pitch and
/// height (when Hud::roll_deg is set); failsafe (when Hud::failsafe is set); the velocity
/// table. The paw contacts are drawn below them.
std::vector<HudLine> hud_panel_lines(const Hud& hud);
/// The bottom-left expectation panel's lines, in Hud::expectations' order: a tag WAIT
/// (pending, grey), " OK " (passing, green) or FAIL (red), then the name and the metric so far.
std::vector<HudLine> hud_expectation_lines(const Hud& hud);

/// The HUD: a panel at the top left (hud_panel_lines, paw contacts), a status badge at the
/// top right (running / PASS / FAIL) and the expectations at the bottom left, as many as
/// fit below the top panel ("+N more" for the rest). `scale`: RenderOptions::hud_scale.
void draw_hud(Image& image, const Hud& hud, double scale = 1.0);

}  // namespace hyperdog::render
