#pragma once
// Static terrain for a World: a ground plane plus boxes (slopes, steps, obstacles) and height
// grids (heightfields from files, procedural rough ground), each a named surface with its own
// friction. Generic: nothing here knows about scenarios or HyperDog.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// A static box: slopes are tilted boxes, steps and stairs are boxes, obstacles are boxes.
struct TerrainBox {
  std::string surface = "box";                                 // name, for friction changes
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();      // box centre in world
  Eigen::Vector3d size_m = Eigen::Vector3d(1, 1, 1);           // full edge lengths
  double friction = 1.0;
};

/// A height grid: heights_m[r * cols + c] is the surface height above `origin_m.z()` at
/// x = origin_m.x() + c * cell_m, y = origin_m.y() + r * cell_m.
struct TerrainGrid {
  std::string surface = "heightfield";
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();          // corner (row 0, column 0)
  int rows = 0;
  int cols = 0;
  double cell_m = 0.05;
  std::vector<double> heights_m;
  double friction = 1.0;
};

struct TerrainSpec {
  bool ground_plane = true;            // the z = 0 plane
  std::string ground_surface = "ground";
  double ground_friction = 1.0;
  std::vector<TerrainBox> boxes;
  std::vector<TerrainGrid> grids;
};

}  // namespace hyperdog::sim
