#pragma once
// The HUD overlay and text, drawn on the CPU into a rendered image with the built-in
// 5 x 7 font (render/font5x7.hpp).

#include <array>
#include <cstdint>
#include <string_view>

#include "render/scene.hpp"

namespace hyperdog::render {

using Rgb = std::array<uint8_t, 3>;

/// Glyph magnification for an image `height_px` tall: 1 below 480 px, 2 below 720, ...
int hud_scale(int height_px);
/// Width [px] of `text` at `scale` (6 px advance per character, 1 px spacing included).
int text_width_px(std::string_view text, int scale);
/// Draws `text` with its top-left corner at (x, y) [px]; clipped to the image.
void draw_text(Image& image, int x, int y, std::string_view text, const Rgb& rgb, int scale);
/// Multiplies the pixels of a rectangle by `factor` (0..1), clipped to the image.
void shade_rect(Image& image, int x, int y, int w, int h, float factor);
/// Fills a rectangle with one colour, clipped to the image.
void fill_rect(Image& image, int x, int y, int w, int h, const Rgb& rgb);

/// The HUD: a panel at the top left (scenario, time, gait, commanded and actual velocity,
/// paw contacts) and a status badge at the top right (running / PASS / FAIL).
void draw_hud(Image& image, const Hud& hud);

}  // namespace hyperdog::render
