#include "render/primitives.hpp"

#include <algorithm>
#include <cmath>

namespace hyperdog::render {

namespace {

using Vec3f = Eigen::Vector3f;

// Appends a quad a-b-c-d (counter-clockwise seen from outside) with one normal.
void add_quad(Mesh& m, const Vec3f& a, const Vec3f& b, const Vec3f& c, const Vec3f& d, const Vec3f& n) {
  const unsigned base = static_cast<unsigned>(m.vertices.size());
  for (const Vec3f* v : {&a, &b, &c, &d}) {
    m.vertices.push_back(*v);
    m.normals.push_back(n);
  }
  for (unsigned i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
}

}  // namespace

Mesh box_mesh(const Eigen::Vector3d& size_m) {
  // Six faces; for face axis k and sign s the quad spans the other two axes (u, v) with u x v = s * e_k.
  const Vec3f h = (size_m / 2).cast<float>();
  Mesh m;
  for (int k = 0; k < 3; ++k) {
    for (float s : {1.0f, -1.0f}) {
      const int u = (k + 1) % 3, v = (k + 2) % 3;
      Vec3f n = Vec3f::Zero();
      n[k] = s;
      auto corner = [&](float cu, float cv) {
        Vec3f p;
        p[k] = s * h[k];
        p[u] = cu * h[u];
        p[v] = cv * s * h[v];
        return p;
      };
      add_quad(m, corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1), n);
    }
  }
  return m;
}

Mesh cylinder_mesh(double radius_m, double length_m, int segments) {
  // Side wall: one ring of quads with smooth normals; then two flat caps as fans.
  Mesh m;
  const float r = static_cast<float>(radius_m), hz = static_cast<float>(length_m / 2);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2 * M_PI * i / segments, a1 = 2 * M_PI * (i + 1) / segments;
    const Vec3f n0(std::cos(a0), std::sin(a0), 0), n1(std::cos(a1), std::sin(a1), 0);
    const unsigned base = static_cast<unsigned>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {r * n0 + Vec3f(0, 0, -hz), r * n1 + Vec3f(0, 0, -hz), r * n1 + Vec3f(0, 0, hz),
                                         r * n0 + Vec3f(0, 0, hz)});
    m.normals.insert(m.normals.end(), {n0, n1, n1, n0});
    for (unsigned k : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + k);
  }
  for (float s : {1.0f, -1.0f}) {
    const unsigned centre = static_cast<unsigned>(m.vertices.size());
    m.vertices.push_back(Vec3f(0, 0, s * hz));
    m.normals.push_back(Vec3f(0, 0, s));
    for (int i = 0; i < segments; ++i) {
      const double a = 2 * M_PI * i / segments;
      m.vertices.push_back(Vec3f(r * std::cos(a), r * std::sin(a), s * hz));
      m.normals.push_back(Vec3f(0, 0, s));
    }
    for (int i = 0; i < segments; ++i) {
      const unsigned a = centre + 1 + i, b = centre + 1 + (i + 1) % segments;
      m.indices.insert(m.indices.end(), {centre, s > 0 ? a : b, s > 0 ? b : a});
    }
  }
  return m;
}

Mesh sphere_mesh(double radius_m, int slices, int stacks) {
  // Latitude-longitude grid, (stacks + 1) x (slices + 1) vertices, poles duplicated.
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double theta = M_PI * i / stacks;  // from +z
    for (int j = 0; j <= slices; ++j) {
      const double phi = 2 * M_PI * j / slices;
      const Vec3f n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      m.vertices.push_back(static_cast<float>(radius_m) * n);
      m.normals.push_back(n);
    }
  }
  const unsigned row = slices + 1;
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const unsigned a = i * row + j, b = a + row;
      m.indices.insert(m.indices.end(), {a, b, b + 1, a, b + 1, a + 1});
    }
  }
  return m;
}

Mesh plane_mesh(double half_m) {
  Mesh m;
  const float h = static_cast<float>(half_m);
  add_quad(m, Vec3f(-h, -h, 0), Vec3f(h, -h, 0), Vec3f(h, h, 0), Vec3f(-h, h, 0), Vec3f::UnitZ());
  return m;
}

Mesh heightfield_mesh(int rows, int cols, double cell_m, const std::vector<double>& heights_m) {
  // Vertices on the grid; normals from central (one-sided at the border) differences.
  Mesh m;
  auto h = [&](int r, int c) {
    return heights_m[static_cast<size_t>(std::clamp(r, 0, rows - 1)) * cols + std::clamp(c, 0, cols - 1)];
  };
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double dx = (h(r, c + 1) - h(r, c - 1)) / ((std::min(c + 1, cols - 1) - std::max(c - 1, 0)) * cell_m);
      const double dy = (h(r + 1, c) - h(r - 1, c)) / ((std::min(r + 1, rows - 1) - std::max(r - 1, 0)) * cell_m);
      m.vertices.push_back(Vec3f(c * cell_m, r * cell_m, h(r, c)));
      m.normals.push_back(Eigen::Vector3d(-dx, -dy, 1).normalized().cast<float>());
    }
  }
  // Two triangles per cell, counter-clockwise seen from above.
  for (int r = 0; r + 1 < rows; ++r) {
    for (int c = 0; c + 1 < cols; ++c) {
      const unsigned a = r * cols + c, b = a + 1, d = a + cols, e = d + 1;
      m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
    }
  }
  return m;
}

}  // namespace hyperdog::render
