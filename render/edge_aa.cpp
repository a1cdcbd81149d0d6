#include "render/edge_aa.hpp"

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace hyperdog::render {

namespace {

// Edge thresholds (luma 0..255): ignore contrast below max(kMinRange, brightest / 4). The
// checker is filtered in the shader already; this keeps its edges out and the cost low.
constexpr int kMinRange = 16;
// Steps walked along an edge each way looking for its end [px].
constexpr int kSearch_px = 8;
// Weight of the sub-pixel (isolated speck) term.
constexpr float kSubpixel = 0.75f;

// Rows [y0, y1) of the image; rows 0 and h - 1 are copied by the caller.
void antialias_rows(const uint8_t* rgbl, int w, int h, int y0, int y1, uint8_t* out) {
  std::vector<uint8_t> candidate(w, 0);
  auto luma = [&](const uint8_t* p) -> int { return p[3]; };
  const ptrdiff_t row_bytes = 4 * static_cast<ptrdiff_t>(w);
  for (int y = y0; y < y1; ++y) {
    const uint8_t* row = rgbl + y * row_bytes;
    uint8_t* out_row = out + static_cast<ptrdiff_t>(y) * w * 3;
    // RGB copy of the row, then the local contrast of each pixel and its four neighbours
    // (the compiler vectorizes this loop); most pixels stop here.
    for (int x = 0; x < w; ++x) std::copy_n(row + 4 * x, 3, out_row + 3 * x);
    if (y == 0 || y == h - 1) continue;
    for (int x = 1; x + 1 < w; ++x) {
      const uint8_t* p = row + 4 * x;
      const uint8_t c = p[3], n = p[3 - row_bytes], s = p[3 + row_bytes], e = p[7], wl = p[-1];
      const uint8_t hi = std::max(std::max(std::max(c, n), std::max(s, e)), wl);
      const uint8_t lo = std::min(std::min(std::min(c, n), std::min(s, e)), wl);
      candidate[x] = hi - lo >= std::max(kMinRange, hi >> 2);
    }
    for (int x = 1; x + 1 < w; ++x) {
      if (!candidate[x]) continue;
      const uint8_t* p = row + 4 * x;
      const int c = luma(p), n = luma(p - row_bytes), s = luma(p + row_bytes), e = luma(p + 4), wl = luma(p - 4);
      const int range = std::max({c, n, s, e, wl}) - std::min({c, n, s, e, wl});

      // Edge orientation from second differences across rows and across columns.
      const int nw = luma(p - row_bytes - 4), ne = luma(p - row_bytes + 4);
      const int sw = luma(p + row_bytes - 4), se = luma(p + row_bytes + 4);
      const int across_rows = 2 * std::abs(n + s - 2 * c) + std::abs(nw + sw - 2 * wl) + std::abs(ne + se - 2 * e);
      const int across_cols = 2 * std::abs(e + wl - 2 * c) + std::abs(nw + ne - 2 * n) + std::abs(sw + se - 2 * s);
      const bool horizontal = across_rows >= across_cols;  // the edge runs along x

      // The other side of the edge: the neighbour across it with the larger difference.
      const int a = horizontal ? n : wl, b = horizontal ? s : e;
      const bool to_a = std::abs(a - c) >= std::abs(b - c);
      const int other = to_a ? a : b;
      const ptrdiff_t across = (to_a ? -1 : 1) * (horizontal ? row_bytes : 4);  // byte step to the other side
      const ptrdiff_t along = horizontal ? 4 : row_bytes;                       // byte step along the edge
      const int limit_neg = horizontal ? x : y, limit_pos = horizontal ? w - 1 - x : h - 1 - y;
      const int edge_sum = c + other;                     // twice the edge's luma
      const int end_threshold = std::abs(other - c) / 2;  // a quarter of the step, doubled

      // Walk both ways until the pair straddling the edge no longer averages to the edge luma.
      auto walk = [&](ptrdiff_t dir, int limit, int& end_delta) {
        const int steps = std::min(kSearch_px, limit);
        for (int i = 1; i <= steps; ++i) {
          const uint8_t* q = p + dir * i * along;
          end_delta = luma(q) + luma(q + across) - edge_sum;
          if (std::abs(end_delta) >= end_threshold) return i;
        }
        end_delta = 0;
        return steps + 1;
      };
      int delta_neg = 0, delta_pos = 0;
      const int d_neg = walk(-1, limit_neg, delta_neg), d_pos = walk(1, limit_pos, delta_pos);

      // Coverage: pixels near the end whose luma sits on the far side of the end are blended
      // by how close they are to it; the middle of a long edge is left alone.
      const int end_delta = d_neg < d_pos ? delta_neg : delta_pos;
      const bool blend_here = (2 * c - edge_sum < 0) != (end_delta < 0);
      const float edge_blend =
          blend_here ? 0.5f - static_cast<float>(std::min(d_neg, d_pos)) / static_cast<float>(d_neg + d_pos) : 0.0f;

      // Sub-pixel term for specks thinner than a pixel.
      const float avg = (2.0f * (n + s + e + wl) + (nw + ne + sw + se)) / 12.0f;
      const float sub = std::clamp(std::abs(avg - c) / range, 0.0f, 1.0f);
      const float smooth = sub * sub * (3.0f - 2.0f * sub);
      const float t = std::max(edge_blend, kSubpixel * smooth * smooth);

      // Blend with the pixel across the edge.
      const uint8_t* q = p + across;
      for (int k = 0; k < 3; ++k) out_row[3 * x + k] = static_cast<uint8_t>(p[k] + t * (q[k] - p[k]) + 0.5f);
    }
  }
}

}  // namespace

void edge_antialias_rgbl(const uint8_t* rgbl, int width, int height, Image& dst, int threads) {
  dst.width = width;
  dst.height = height;
  dst.rgb.resize(static_cast<size_t>(width) * height * 3);
  // Two row bands when asked: pixels read only the input, so bands are independent.
  if (threads < 2 || height < 64) {
    antialias_rows(rgbl, width, height, 0, height, dst.rgb.data());
    return;
  }
  const int mid = height / 2;
  std::thread worker(antialias_rows, rgbl, width, height, mid, height, dst.rgb.data());
  antialias_rows(rgbl, width, height, 0, mid, dst.rgb.data());
  worker.join();
}

void edge_antialias(const Image& src, Image& dst, std::vector<uint8_t>& scratch) {
  scratch.resize(static_cast<size_t>(src.width) * src.height * 4);
  for (size_t i = 0; i < static_cast<size_t>(src.width) * src.height; ++i) {
    const uint8_t* p = &src.rgb[i * 3];
    std::copy_n(p, 3, &scratch[i * 4]);
    scratch[i * 4 + 3] = static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8);
  }
  edge_antialias_rgbl(scratch.data(), src.width, src.height, dst, 1);
}

}  // namespace hyperdog::render
