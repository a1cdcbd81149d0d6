#pragma once
// Static terrain for a World: a ground plane plus boxes (slopes, steps, obstacles) and height
// grids (heightfields from files, procedural rough ground), each a named surface with its own
// friction. Generic: nothing here knows about scenarios or HyperDog.
//
// The generators below turn slopes, stairs and rough ground into boxes and grids; the height
// queries are the analytic surfaces Bullet collides with (World::terrain_height uses them).

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace hyperdog::sim {

/// A static box: slopes are tilted boxes, steps and stairs are boxes, obstacles are boxes.
struct TerrainBox {
  std::string surface = "box";                             // name, for friction changes
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // box centre in world
  Eigen::Vector3d size_m = Eigen::Vector3d(1, 1, 1);       // full edge lengths
  double friction = 1.0;
};

/// A height grid: heights_m[r * cols + c] is the surface height above `origin_m.z()` at
/// x = origin_m.x() + c * cell_m, y = origin_m.y() + r * cell_m. Each cell is two triangles
/// split along the diagonal from (r, c) to (r + 1, c + 1), as Bullet collides with it.
struct TerrainGrid {
  std::string surface = "heightfield";
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  // corner (row 0, column 0)
  int rows = 0;                                        // samples along y (>= 2)
  int cols = 0;                                        // samples along x (>= 2)
  double cell_m = 0.05;                                // sample spacing
  std::vector<double> heights_m;                       // rows * cols, row-major
  double friction = 1.0;
};

struct TerrainSpec {
  bool ground_plane = true;  // the z = 0 plane
  std::string ground_surface = "ground";
  double ground_friction = 1.0;
  std::vector<TerrainBox> boxes;
  std::vector<TerrainGrid> grids;
};

/// A ramp along +x across the ground, with an optional flat plateau at its top height.
/// Up: ground until start_x_m, the incline rising to x = start_x_m + length_m, then the
/// plateau. Down: the plateau over [start_x_m - plateau_m, start_x_m], then the incline
/// descending to the ground at start_x_m + length_m.
struct SlopeSpec {
  std::string surface = "slope";
  double angle_rad = 0.1745;  // incline, in (0, pi/2)
  double start_x_m = 0.0;     // where the incline leaves the ground (up) or the plateau (down)
  double center_y_m = 0.0;    // centre line of the ramp
  double length_m = 1.0;      // horizontal length of the incline (top height = length * tan(angle))
  double width_m = 1.0;       // along y
  double plateau_m = 0.0;     // length of the flat top along x (0: none)
  bool down = false;
  double friction = 1.0;
};

/// Stairs along +x: `count` risers of `rise_m`; treads `run_m` deep, the top one `top_m` deep.
/// Up: the first riser at start_x_m. Down: the top landing over [start_x_m - top_m, start_x_m],
/// then the treads descending, the last riser down to the ground at start_x_m + (count-1) * run_m.
struct StepsSpec {
  std::string surface = "steps";
  double rise_m = 0.04;  // height of each step
  double run_m = 0.3;    // tread depth along x
  int count = 1;         // number of risers (1: a single step)
  double start_x_m = 0.0;
  double center_y_m = 0.0;
  double width_m = 1.0;  // along y
  double top_m = 1.0;    // depth of the top landing along x
  bool down = false;
  double friction = 1.0;
};

/// Procedural rough ground: smooth value noise (lattice `wavelength_m` apart, hashed from
/// `seed` with splitmix64, smoothstep-blended), scaled so the samples span exactly
/// [0, 2 * amplitude_m] above origin_m.z() (+-amplitude_m about the mid height, all above the
/// base), then faded to 0 within `edge_m` of the border. Bit-identical on every platform.
struct RoughSpec {
  std::string surface = "rough";
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  // corner (min x, min y) and base height
  double size_x_m = 1.0;                               // extent along x (rounded down to whole cells)
  double size_y_m = 1.0;                               // extent along y (rounded down to whole cells)
  double cell_m = 0.05;                                // sample spacing
  double amplitude_m = 0.02;                           // peak-to-peak height
  double wavelength_m = 0.3;                           // noise feature size
  double edge_m = 0.0;                                 // fade-out band at the border (0: none)
  uint64_t seed = 1;
  double friction = 1.0;
};

/// The boxes of a slope (the incline, then the plateau when plateau_m > 0).
std::vector<TerrainBox> slope_boxes(const SlopeSpec& slope);
/// The boxes of a flight of stairs, one column from z = 0 per tread, in order along +x.
std::vector<TerrainBox> steps_boxes(const StepsSpec& steps);
/// The grid of a rough patch.
TerrainGrid rough_grid(const RoughSpec& rough);

/// Throws std::invalid_argument naming the first unusable piece (non-positive or non-finite
/// sizes, a grid whose heights do not match rows * cols, negative friction, an empty name).
void validate_terrain(const TerrainSpec& terrain);

/// Height [m] where the vertical line through (x, y) leaves the box at its top; -infinity
/// where it misses the box.
double box_top_height(const TerrainBox& box, double x_m, double y_m);
/// Height [m] of the grid's triangulated surface above (x, y); -infinity outside the grid.
double grid_height(const TerrainGrid& grid, double x_m, double y_m);

}  // namespace hyperdog::sim
