#pragma once
// Post-process anti-aliasing on the CPU, in the spirit of FXAA: find luma edges, walk along
// each edge to its ends, and blend each edge pixel with its neighbour across the edge by its
// estimated coverage. About 1.6 ms of CPU for a 640x480 frame, split over two threads; no GPU pass.

#include <cstdint>
#include <vector>

#include "render/scene.hpp"

namespace hyperdog::render {

/// Anti-aliases an RGBA buffer whose alpha holds each pixel's luma (the renderer's shaders
/// write it) into the RGB image `dst` (resized to match), using up to `threads` threads
/// (row bands; the result does not depend on the count).
void edge_antialias_rgbl(const uint8_t* rgbl, int width, int height, Image& dst, int threads = 2);

/// The same for a plain RGB image (luma computed here, Rec. 601); `scratch` is reused.
void edge_antialias(const Image& src, Image& dst, std::vector<uint8_t>& scratch);

}  // namespace hyperdog::render
