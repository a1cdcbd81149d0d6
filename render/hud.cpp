#include "render/hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "render/font5x7.hpp"

namespace hyperdog::render {

namespace {

// Layout in font cells: 6 px advance (5 + 1 spacing), 10 px line pitch, 4 px margins.
constexpr int kAdvance_px = font::kGlyphWidth_px + 1;
constexpr int kLinePitch_px = font::kGlyphHeight_px + 3;
constexpr int kMargin_px = 4;
constexpr float kPanelShade = 0.45f;
constexpr Rgb kWhite = {240, 240, 240};
constexpr Rgb kGrey = {150, 150, 150};
constexpr Rgb kContactOn = {70, 220, 90};
constexpr Rgb kContactOff = {80, 80, 80};
constexpr Rgb kPass = {40, 160, 60};
constexpr Rgb kFail = {200, 40, 40};
constexpr Rgb kRunning = {60, 90, 150};
constexpr Rgb kPending = {90, 90, 100};
constexpr Rgb kAmber = {255, 190, 70};
constexpr Rgb kFailText = {255, 150, 140};
constexpr const char* kLegNames[4] = {"FR", "FL", "BR", "BL"};

std::string format(const char* fmt, double a, double b, double c) {
  char buf[96];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// A line without a tag.
HudLine plain(std::string text, const Rgb& rgb) {
  return HudLine{std::move(text), rgb, std::string(), Rgb{}};
}

// The expectation panel at the bottom left, lines from the top of the panel down, as many as
// fit below the top panel (which ends at `top_px`); "+N more" in place of the rest.
void draw_expectations(Image& image, std::vector<HudLine> lines, int top_px, int s) {
  if (lines.empty()) return;
  const int pitch = kLinePitch_px * s, m = kMargin_px * s;
  const int rows = (image.height - top_px - 3 * m) / pitch;
  if (rows < 1) return;
  if (static_cast<int>(lines.size()) > rows) {
    const int hidden = static_cast<int>(lines.size()) - (rows - 1);
    lines.resize(rows - 1);
    std::string more = std::to_string(hidden);
    more.insert(0, 1, '+');
    more += " more";
    lines.push_back(plain(more, kGrey));
  }
  const int tag_w = text_width_px("WAIT", s) + s;
  const int text_x = m + tag_w + 3 * s;
  int panel_w = 0;
  for (const HudLine& l : lines) panel_w = std::max(panel_w, text_x - m + text_width_px(l.text, s));
  const int n = static_cast<int>(lines.size());
  const int panel_h = n * pitch + 2 * m - 3 * s;
  const int y0 = image.height - panel_h;
  shade_rect(image, 0, y0, panel_w + 2 * m, panel_h, kPanelShade);
  for (int i = 0; i < n; ++i) {
    const int y = y0 + m + i * pitch;
    if (!lines[i].tag.empty()) {
      fill_rect(image, m - s, y - s, tag_w + s, (font::kGlyphHeight_px + 2) * s, lines[i].tag_rgb);
      draw_text(image, m, y, lines[i].tag, kWhite, s);
      draw_text(image, text_x, y, lines[i].text, lines[i].rgb, s);
    } else {
      draw_text(image, m, y, lines[i].text, lines[i].rgb, s);
    }
  }
}

}  // namespace

int hud_scale(int height_px) {
  return std::max(1, height_px / 240);
}

int text_width_px(std::string_view text, int scale) {
  return static_cast<int>(text.size()) * kAdvance_px * scale;
}

void fill_rect(Image& image, int x, int y, int w, int h, const Rgb& rgb) {
  const int x0 = std::max(x, 0), x1 = std::min(x + w, image.width);
  const int y0 = std::max(y, 0), y1 = std::min(y + h, image.height);
  for (int py = y0; py < y1; ++py) {
    for (int px = x0; px < x1; ++px) std::copy(rgb.begin(), rgb.end(), image.pixel(px, py));
  }
}

void shade_rect(Image& image, int x, int y, int w, int h, float factor) {
  const int x0 = std::max(x, 0), x1 = std::min(x + w, image.width);
  const int y0 = std::max(y, 0), y1 = std::min(y + h, image.height);
  for (int py = y0; py < y1; ++py) {
    uint8_t* p = image.pixel(x0, py);
    for (int i = 0; i < (x1 - x0) * 3; ++i) p[i] = static_cast<uint8_t>(p[i] * factor);
  }
}

void draw_text(Image& image, int x, int y, std::string_view text, const Rgb& rgb, int scale) {
  // Each lit glyph cell becomes a scale x scale block.
  for (size_t i = 0; i < text.size(); ++i) {
    const font::GlyphRows& g = font::glyph(text[i]);
    const int gx = x + static_cast<int>(i) * kAdvance_px * scale;
    for (int r = 0; r < font::kGlyphHeight_px; ++r) {
      for (int c = 0; c < font::kGlyphWidth_px; ++c) {
        if (g[r] & (1u << (font::kGlyphWidth_px - 1 - c)))
          fill_rect(image, gx + c * scale, y + r * scale, scale, scale, rgb);
      }
    }
  }
}

std::vector<HudLine> hud_panel_lines(const Hud& hud) {
  // Scenario, time and gait; attitude and failsafe when given; a velocity table (vx, vy
  // [m/s], wz [rad/s]).
  const std::string gait = hud.gait_name.empty() ? std::to_string(hud.gait) : hud.gait_name;
  char line[96];
  std::snprintf(line, sizeof line, "t %.3f s  gait %s", hud.t_s, gait.c_str());
  std::vector<HudLine> lines = {plain(hud.scenario, kWhite), plain(line, kWhite)};
  if (std::isfinite(hud.roll_deg)) {
    std::string attitude = format("roll %+.1f  pitch %+.1f deg", hud.roll_deg, hud.pitch_deg, 0.0);
    if (std::isfinite(hud.height_m)) attitude += format("  h %.3f m", hud.height_m, 0.0, 0.0);
    lines.push_back(plain(attitude, kWhite));
  }
  if (!hud.failsafe.empty())
    lines.push_back(plain("failsafe " + hud.failsafe, hud.failsafe == "normal" ? kWhite : kAmber));
  lines.push_back(plain("     vx    vy    wz", kGrey));
  lines.push_back(plain(format("cmd %+.2f %+.2f %+.2f", hud.cmd_vx, hud.cmd_vy, hud.cmd_wz), kWhite));
  lines.push_back(plain(format("act %+.2f %+.2f %+.2f", hud.vx, hud.vy, hud.wz), kWhite));
  return lines;
}

std::vector<HudLine> hud_expectation_lines(const Hud& hud) {
  std::vector<HudLine> lines;
  for (const HudExpectation& e : hud.expectations) {
    HudLine l{e.name, kWhite, "WAIT", kPending};  // pending
    if (e.verdict == HudVerdict::kPassing) {
      l.tag = " OK ";
      l.tag_rgb = kPass;
    } else if (e.verdict == HudVerdict::kFailed) {
      l.tag = "FAIL";
      l.tag_rgb = kFail;
      l.rgb = kFailText;
    }
    if (std::isfinite(e.value)) l.text += format("  %.2f", e.value, 0.0, 0.0) + (e.unit.empty() ? "" : " " + e.unit);
    lines.push_back(std::move(l));
  }
  return lines;
}

int hud_glyph_scale(int height_px, double factor) {
  return std::max(1, static_cast<int>(std::lround(hud_scale(height_px) * factor)));
}

void draw_hud(Image& image, const Hud& hud, double scale) {
  const int s = hud_glyph_scale(image.height, scale);
  const int pitch = kLinePitch_px * s, m = kMargin_px * s;
  const std::vector<HudLine> lines = hud_panel_lines(hud);
  const std::string paws_label = "paws ";
  const int contact_w = text_width_px(paws_label, s) + 4 * (text_width_px("FR", s) + 4 * s);

  // Darkened panel behind the lines, then the lines.
  int panel_w = contact_w;
  for (const HudLine& l : lines) panel_w = std::max(panel_w, text_width_px(l.text, s));
  const int n_lines = static_cast<int>(lines.size()) + 1;
  const int panel_h = n_lines * pitch + 2 * m - 3 * s;
  shade_rect(image, 0, 0, panel_w + 2 * m, panel_h, kPanelShade);
  for (int i = 0; i < n_lines - 1; ++i) draw_text(image, m, m + i * pitch, lines[i].text, lines[i].rgb, s);

  // Paw contacts: a filled label per leg, green when the paw touches.
  const int y = m + (n_lines - 1) * pitch;
  int x = m;
  draw_text(image, x, y, paws_label, kWhite, s);
  x += text_width_px(paws_label, s);
  for (int leg = 0; leg < 4; ++leg) {
    const int w = text_width_px(kLegNames[leg], s) + s;
    fill_rect(image, x - s, y - s, w + s, (font::kGlyphHeight_px + 2) * s, hud.contact[leg] ? kContactOn : kContactOff);
    draw_text(image, x, y, kLegNames[leg], hud.contact[leg] ? Rgb{10, 30, 10} : kGrey, s);
    x += w + 3 * s;
  }

  // Status badge, top right: PASS green, FAIL red, anything else blue.
  if (!hud.status.empty()) {
    const Rgb badge = hud.status == "PASS" ? kPass : hud.status == "FAIL" ? kFail : kRunning;
    const int w = text_width_px(hud.status, s) + 2 * m;
    const int bx = image.width - w - m;
    fill_rect(image, bx, m, w, (font::kGlyphHeight_px + 2) * s + m, badge);
    draw_text(image, bx + m, m + m / 2 + s, hud.status, kWhite, s);
  }

  draw_expectations(image, hud_expectation_lines(hud), panel_h, s);
}

}  // namespace hyperdog::render
