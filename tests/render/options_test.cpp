// RenderOptions validation: every bad option is a RenderError naming the option and value.
#include <gtest/gtest.h>

#include <cmath>

#include "render/options.hpp"

namespace hyperdog::render {
namespace {

// The message of the RenderError `options` raises, or "" when valid.
std::string error_of(const RenderOptions& options) {
  try {
    validate(options);
  } catch (const RenderError& e) {
    return e.what();
  }
  return "";
}

TEST(RenderOptions, DefaultsAreValid) {
  EXPECT_EQ(error_of(RenderOptions{}), "");
}

TEST(RenderOptions, UnknownCameraModeNamesIt) {
  RenderOptions o;
  o.camera = "orbit";
  const std::string e = error_of(o);
  EXPECT_NE(e.find("camera"), std::string::npos) << e;
  EXPECT_NE(e.find("'orbit'"), std::string::npos) << e;
  EXPECT_NE(e.find("follow, fixed, side or top"), std::string::npos) << e;
  for (const char* mode : {"follow", "fixed", "side", "top"}) {
    o.camera = mode;
    EXPECT_EQ(error_of(o), "") << mode;
    EXPECT_STREQ(to_string(parse_camera_mode(mode)), mode);
  }
}

TEST(RenderOptions, HudSizesAndScaleLimits) {
  EXPECT_EQ(parse_hud_size("off"), 0.0);
  EXPECT_EQ(parse_hud_size("small"), 0.5);
  EXPECT_EQ(parse_hud_size("normal"), 1.0);
  EXPECT_EQ(parse_hud_size("large"), 1.5);
  try {
    parse_hud_size("huge");
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'huge'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("off, small, normal or large"), std::string::npos) << e.what();
  }
  for (double bad : {0.0, 0.2, 8.5, std::nan("")}) {
    RenderOptions o;
    o.hud_scale = bad;
    EXPECT_NE(error_of(o).find("hud_scale"), std::string::npos) << bad;
  }
  for (double ok : {0.25, 1.5, 8.0}) {
    RenderOptions o;
    o.hud_scale = ok;
    EXPECT_EQ(error_of(o), "") << ok;
  }
}

TEST(RenderOptions, ImpossibleResolutionsNameTheOption) {
  for (int bad : {0, -640, 15, 641, 5000}) {
    RenderOptions o;
    o.width = bad;
    EXPECT_NE(error_of(o).find("width = " + std::to_string(bad)), std::string::npos) << bad;
    o = RenderOptions{};
    o.height = bad;
    EXPECT_NE(error_of(o).find("height = " + std::to_string(bad)), std::string::npos) << bad;
  }
  RenderOptions o;
  o.width = 1920;
  o.height = 1080;
  EXPECT_EQ(error_of(o), "");
}

TEST(RenderOptions, BadRateSamplesAntialiasShadowMap) {
  RenderOptions o;
  o.fps = 0;
  EXPECT_NE(error_of(o).find("fps"), std::string::npos);
  o.fps = std::nan("");
  EXPECT_NE(error_of(o).find("fps"), std::string::npos);
  o = RenderOptions{};
  o.samples = 3;
  EXPECT_NE(error_of(o).find("samples = 3"), std::string::npos);
  o = RenderOptions{};
  o.antialias = "smaa";
  EXPECT_NE(error_of(o).find("antialias = 'smaa'"), std::string::npos);
  o = RenderOptions{};
  o.shadow_map_px = 1000;
  EXPECT_NE(error_of(o).find("shadow_map_px = 1000"), std::string::npos);
}

}  // namespace
}  // namespace hyperdog::render
