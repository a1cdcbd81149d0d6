#include "render/scene.hpp"

#include <cmath>

namespace hyperdog::render {

TerrainItem make_ground() {
  return TerrainItem{};
}

TerrainItem make_box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size_m) {
  TerrainItem t;
  t.kind = TerrainKind::kBox;
  t.pose = pose;
  t.size_m = size_m;
  t.rgb = Eigen::Vector3d(0.66, 0.60, 0.52);
  return t;
}

TerrainItem make_slope(const Eigen::Vector3d& start_m, double angle_rad, double length_m, double width_m,
                       double thickness_m) {
  // Pitch about -y lifts +x; the box centre sits half a length up the incline and half a
  // thickness below the top face.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(-angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d along = pose.linear() * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d normal = pose.linear() * Eigen::Vector3d::UnitZ();
  pose.translation() = start_m + along * (length_m / 2) - normal * (thickness_m / 2);
  return make_box(pose, Eigen::Vector3d(length_m, width_m, thickness_m));
}

TerrainItem make_heightfield(const Eigen::Isometry3d& corner, int rows, int cols, double cell_m,
                             std::vector<double> heights_m) {
  TerrainItem t;
  t.kind = TerrainKind::kHeightfield;
  t.pose = corner;
  t.rows = rows;
  t.cols = cols;
  t.cell_m = cell_m;
  t.heights_m = std::move(heights_m);
  t.rgb = Eigen::Vector3d(0.55, 0.62, 0.48);
  return t;
}

}  // namespace hyperdog::render
