// TerrainSpec -> render::TerrainItem.

#include "sim/app/terrain_scene.hpp"

namespace hyperdog::sim {

std::vector<render::TerrainItem> terrain_items(const TerrainSpec& terrain) {
  std::vector<render::TerrainItem> items;
  if (terrain.ground_plane) items.push_back(render::make_ground());
  for (const TerrainBox& b : terrain.boxes) items.push_back(render::make_box(b.pose, b.size_m));
  // Both lay heights out row-major with rows along y and columns along x from sample (0, 0).
  for (const TerrainGrid& g : terrain.grids) {
    Eigen::Isometry3d corner = Eigen::Isometry3d::Identity();
    corner.translation() = g.origin_m;
    items.push_back(render::make_heightfield(corner, g.rows, g.cols, g.cell_m, g.heights_m));
  }
  return items;
}

}  // namespace hyperdog::sim
