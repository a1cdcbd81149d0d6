#pragma once
// A scenario's terrain as the renderer draws it.

#include <vector>

#include "render/scene.hpp"
#include "sim/terrain/terrain.hpp"

namespace hyperdog::sim {

/// The ground plane (when the terrain has one), then every box and grid of `terrain`.
std::vector<render::TerrainItem> terrain_items(const TerrainSpec& terrain);

}  // namespace hyperdog::sim
