// Post-process anti-aliasing: flat areas untouched, staircase edges softened, values stay
// between the two sides of an edge.
#include <gtest/gtest.h>

#include "render/edge_aa.hpp"

namespace hyperdog::render {
namespace {

// A w x h image, black below the line y = slope * x + y0 and white above it (a staircase).
Image staircase(int w, int h, double slope, double y0) {
  Image img;
  img.width = w;
  img.height = h;
  img.rgb.assign(static_cast<size_t>(w) * h * 3, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (y + 0.5 < slope * (x + 0.5) + y0) std::fill_n(img.pixel(x, y), 3, uint8_t{255});
    }
  }
  return img;
}

TEST(EdgeAntialias, FlatImageIsUnchanged) {
  Image src = staircase(32, 32, 0.0, -1.0);  // all black
  Image dst;
  std::vector<uint8_t> luma;
  edge_antialias(src, dst, luma);
  EXPECT_EQ(dst.rgb, src.rgb);
}

TEST(EdgeAntialias, SoftensAShallowStaircase) {
  // Oracle: the exact coverage of each pixel by the white half-plane. Anti-aliasing must
  // bring pixels along the edge closer to it than the hard 0/255 staircase is.
  const int w = 64, h = 32;
  const double slope = 0.2, y0 = 8.0;
  Image src = staircase(w, h, slope, y0);
  Image dst;
  std::vector<uint8_t> luma;
  edge_antialias(src, dst, luma);
  double err_src = 0, err_dst = 0;
  int intermediate = 0;
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      // Coverage by 16 x 16 supersampling.
      int inside = 0;
      for (int sy = 0; sy < 16; ++sy) {
        for (int sx = 0; sx < 16; ++sx) inside += (y + (sy + 0.5) / 16) < slope * (x + (sx + 0.5) / 16) + y0;
      }
      const double truth = 255.0 * inside / 256.0;
      err_src += std::abs(src.pixel(x, y)[0] - truth);
      err_dst += std::abs(dst.pixel(x, y)[0] - truth);
      intermediate += dst.pixel(x, y)[0] > 0 && dst.pixel(x, y)[0] < 255;
    }
  }
  EXPECT_GT(intermediate, 20);
  EXPECT_LT(err_dst, 0.8 * err_src) << "error against coverage: hard " << err_src << ", anti-aliased " << err_dst;
}

}  // namespace
}  // namespace hyperdog::render
