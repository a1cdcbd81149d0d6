#pragma once
// Triangle meshes generated for URDF primitives and terrain, counter-clockwise seen from
// outside, with per-vertex normals; the same Mesh a caller gives for a mesh visual.

#include <vector>

#include "render/mesh.hpp"

namespace hyperdog::render {

/// A box centred at the origin with full edge lengths `size_m` (flat-shaded faces).
Mesh box_mesh(const Eigen::Vector3d& size_m);
/// A cylinder along z centred at the origin (URDF convention), `segments` around.
Mesh cylinder_mesh(double radius_m, double length_m, int segments = 32);
/// A sphere centred at the origin, `slices` around z and `stacks` pole to pole.
Mesh sphere_mesh(double radius_m, int slices = 24, int stacks = 16);
/// A square in z = 0 of half edge `half_m`, facing +z.
Mesh plane_mesh(double half_m);
/// A heightfield surface: sample (r, c) at (c * cell_m, r * cell_m, heights_m[r * cols + c]),
/// normals from central differences, facing +z.
Mesh heightfield_mesh(int rows, int cols, double cell_m, const std::vector<double>& heights_m);

}  // namespace hyperdog::render
