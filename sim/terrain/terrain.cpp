// Terrain generators (slopes, stairs, rough ground) and the analytic surface heights.

#include "sim/terrain/terrain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace hyperdog::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The incline's box is at least this thick [m], and thick enough to reach the ground under its top end.
constexpr double kMinRampThickness_m = 0.02;
// Grid queries this close to the border [cells] are on it (x = origin + cols * cell rounds either way).
constexpr double kBorder_cells = 1e-9;

TerrainBox column(const std::string& surface, double x0_m, double x1_m, double center_y_m, double width_m, double top_m,
                  double friction) {
  TerrainBox b;
  b.surface = surface;
  b.pose.translation() = Eigen::Vector3d((x0_m + x1_m) / 2, center_y_m, top_m / 2);
  b.size_m = Eigen::Vector3d(x1_m - x0_m, width_m, top_m);
  b.friction = friction;
  return b;
}

// splitmix64's finalizer: a well-mixed 64-bit hash of a 64-bit key.
uint64_t mix64(uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// The noise lattice value at (i, j), uniform in [-1, 1).
double lattice(uint64_t seed_key, int64_t i, int64_t j) {
  const uint64_t h = mix64(mix64(seed_key ^ static_cast<uint64_t>(i)) ^ static_cast<uint64_t>(j));
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}

double smoothstep(double t) {
  return t * t * (3.0 - 2.0 * t);
}

// Value noise at a point given in lattice units.
double value_noise(uint64_t seed_key, double u, double v) {
  const double fu = std::floor(u), fv = std::floor(v);
  const auto i = static_cast<int64_t>(fu), j = static_cast<int64_t>(fv);
  const double su = smoothstep(u - fu), sv = smoothstep(v - fv);
  const double a = lattice(seed_key, i, j), b = lattice(seed_key, i + 1, j);
  const double c = lattice(seed_key, i, j + 1), d = lattice(seed_key, i + 1, j + 1);
  const double lower = a + su * (b - a), upper = c + su * (d - c);
  return lower + sv * (upper - lower);
}

bool finite(const Eigen::Vector3d& v) {
  return v.allFinite();
}

[[noreturn]] void bad(const std::string& piece, const std::string& what) {
  throw std::invalid_argument(piece + ": " + what);
}

}  // namespace

std::vector<TerrainBox> slope_boxes(const SlopeSpec& s) {
  const double top_m = s.length_m * std::tan(s.angle_rad);
  const double incline_m = s.length_m / std::cos(s.angle_rad);
  const double thickness_m = std::max(kMinRampThickness_m, top_m / std::cos(s.angle_rad));
  // The incline: a box pitched so its top face runs from the ground to the top height.
  const double pitch = s.down ? s.angle_rad : -s.angle_rad;
  TerrainBox ramp;
  ramp.surface = s.surface;
  ramp.friction = s.friction;
  ramp.pose.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d normal = ramp.pose.linear() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d top_mid(s.start_x_m + s.length_m / 2, s.center_y_m, top_m / 2);
  ramp.pose.translation() = top_mid - normal * (thickness_m / 2);
  ramp.size_m = Eigen::Vector3d(incline_m, s.width_m, thickness_m);
  std::vector<TerrainBox> out{ramp};
  // The plateau at the top height: after the incline going up, before it going down.
  if (s.plateau_m > 0.0) {
    const double x0 = s.down ? s.start_x_m - s.plateau_m : s.start_x_m + s.length_m;
    out.push_back(column(s.surface, x0, x0 + s.plateau_m, s.center_y_m, s.width_m, top_m, s.friction));
  }
  return out;
}

std::vector<TerrainBox> steps_boxes(const StepsSpec& s) {
  std::vector<TerrainBox> out;
  const double y = s.center_y_m, w = s.width_m;
  if (!s.down) {
    for (int k = 1; k < s.count; ++k) {
      const double x0 = s.start_x_m + (k - 1) * s.run_m;
      out.push_back(column(s.surface, x0, x0 + s.run_m, y, w, k * s.rise_m, s.friction));
    }
    const double x0 = s.start_x_m + (s.count - 1) * s.run_m;
    out.push_back(column(s.surface, x0, x0 + s.top_m, y, w, s.count * s.rise_m, s.friction));
  } else {
    out.push_back(column(s.surface, s.start_x_m - s.top_m, s.start_x_m, y, w, s.count * s.rise_m, s.friction));
    for (int k = 1; k < s.count; ++k) {
      const double x0 = s.start_x_m + (k - 1) * s.run_m;
      out.push_back(column(s.surface, x0, x0 + s.run_m, y, w, (s.count - k) * s.rise_m, s.friction));
    }
  }
  return out;
}

TerrainGrid rough_grid(const RoughSpec& s) {
  TerrainGrid g;
  g.surface = s.surface;
  g.origin_m = s.origin_m;
  g.cell_m = s.cell_m;
  g.friction = s.friction;
  // Whole cells only; the tolerance keeps 1.0 / 0.05 from losing its last cell.
  g.cols = static_cast<int>(std::floor(s.size_x_m / s.cell_m + 1e-9)) + 1;
  g.rows = static_cast<int>(std::floor(s.size_y_m / s.cell_m + 1e-9)) + 1;
  g.heights_m.resize(static_cast<size_t>(g.rows) * static_cast<size_t>(g.cols));
  // Noise at each sample, in lattice units of the grid's own frame.
  const uint64_t key = mix64(s.seed);
  double lo = kInf, hi = -kInf;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const double n = value_noise(key, c * s.cell_m / s.wavelength_m, r * s.cell_m / s.wavelength_m);
      g.heights_m[static_cast<size_t>(r) * g.cols + c] = n;
      lo = std::min(lo, n);
      hi = std::max(hi, n);
    }
  // Scaled to span [0, 2 amplitude], then faded out towards the border.
  const double scale = hi > lo ? 2.0 * s.amplitude_m / (hi - lo) : 0.0;
  const double x_max = (g.cols - 1) * s.cell_m, y_max = (g.rows - 1) * s.cell_m;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      double& h = g.heights_m[static_cast<size_t>(r) * g.cols + c];
      h = (h - lo) * scale;
      if (s.edge_m > 0.0) {
        const double x = c * s.cell_m, y = r * s.cell_m;
        const double d = std::min({x, x_max - x, y, y_max - y});
        if (d < s.edge_m) h *= smoothstep(d / s.edge_m);
      }
    }
  return g;
}

void validate_terrain(const TerrainSpec& t) {
  if (!std::isfinite(t.ground_friction) || t.ground_friction < 0.0) bad("ground", "friction must be >= 0");
  if (t.ground_surface.empty()) bad("ground", "the surface needs a name");
  for (size_t i = 0; i < t.boxes.size(); ++i) {
    const TerrainBox& b = t.boxes[i];
    const std::string piece = "box " + std::to_string(i) + " ('" + b.surface + "')";
    if (b.surface.empty()) bad(piece, "the surface needs a name");
    if (!finite(b.size_m) || (b.size_m.array() <= 0.0).any()) bad(piece, "size must be positive");
    if (!b.pose.matrix().allFinite()) bad(piece, "pose must be finite");
    if (!std::isfinite(b.friction) || b.friction < 0.0) bad(piece, "friction must be >= 0");
  }
  for (size_t i = 0; i < t.grids.size(); ++i) {
    const TerrainGrid& g = t.grids[i];
    const std::string piece = "grid " + std::to_string(i) + " ('" + g.surface + "')";
    if (g.surface.empty()) bad(piece, "the surface needs a name");
    if (g.rows < 2 || g.cols < 2) bad(piece, "needs at least 2 x 2 samples");
    if (g.heights_m.size() != static_cast<size_t>(g.rows) * static_cast<size_t>(g.cols))
      bad(piece, "needs rows * cols heights");
    if (!std::isfinite(g.cell_m) || g.cell_m <= 0.0) bad(piece, "cell_m must be positive");
    if (!finite(g.origin_m)) bad(piece, "origin must be finite");
    if (!std::all_of(g.heights_m.begin(), g.heights_m.end(), [](double h) { return std::isfinite(h); }))
      bad(piece, "heights must be finite");
    if (!std::isfinite(g.friction) || g.friction < 0.0) bad(piece, "friction must be >= 0");
  }
}

double box_top_height(const TerrainBox& box, double x_m, double y_m) {
  // The line (x, y, t) in box coordinates: p + t d; it is inside while |p_i + t d_i| <= h_i.
  const Eigen::Matrix3d rt = box.pose.linear().transpose();
  const Eigen::Vector3d p = rt * (Eigen::Vector3d(x_m, y_m, 0.0) - box.pose.translation());
  const Eigen::Vector3d d = rt.col(2);
  double t_lo = -kInf, t_hi = kInf;
  for (int i = 0; i < 3; ++i) {
    const double h = box.size_m[i] / 2;
    if (d[i] == 0.0) {
      if (std::abs(p[i]) > h) return -kInf;
      continue;
    }
    const double a = (-h - p[i]) / d[i], b = (h - p[i]) / d[i];
    t_lo = std::max(t_lo, std::min(a, b));
    t_hi = std::min(t_hi, std::max(a, b));
  }
  return t_lo <= t_hi ? t_hi : -kInf;
}

double grid_height(const TerrainGrid& g, double x_m, double y_m) {
  // Cell coordinates; points within rounding of the border count as on it.
  double u = (x_m - g.origin_m.x()) / g.cell_m, v = (y_m - g.origin_m.y()) / g.cell_m;
  if (!(u >= -kBorder_cells && v >= -kBorder_cells && u <= g.cols - 1 + kBorder_cells &&
        v <= g.rows - 1 + kBorder_cells))
    return -kInf;
  u = std::clamp(u, 0.0, g.cols - 1.0);
  v = std::clamp(v, 0.0, g.rows - 1.0);
  const int c = std::min(static_cast<int>(u), g.cols - 2), r = std::min(static_cast<int>(v), g.rows - 2);
  const double fu = u - c, fv = v - r;
  const double* row0 = g.heights_m.data() + static_cast<size_t>(r) * g.cols + c;
  const double* row1 = row0 + g.cols;
  const double h00 = row0[0], h10 = row0[1], h01 = row1[0], h11 = row1[1];
  // Two triangles split along the diagonal (r, c) - (r + 1, c + 1).
  const double h = fu >= fv ? h00 + fu * (h10 - h00) + fv * (h11 - h10) : h00 + fv * (h01 - h00) + fu * (h11 - h01);
  return g.origin_m.z() + h;
}

}  // namespace hyperdog::sim
