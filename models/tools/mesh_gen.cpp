// hyperdog_mesh_gen: writes the HyperDog visual meshes (Wavefront OBJ) into a folder.
//
//   hyperdog_mesh_gen <out_dir>
//
// Dependency-free (std only) and deterministic: the same build writes byte-identical files,
// so the committed meshes under models/meshes/ can be checked against a fresh run (ctest
// `model.meshes_up_to_date`). Every mesh is expressed in its link frame (see
// models/README.md): metres, x forward, y left, z up. Visual only: collision and inertia
// come from primitives in hyperdog.urdf. Every shell is closed and wound counter-clockwise
// seen from outside (outward normals), so its signed volume is positive.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// A point or direction in a mesh's frame, m.
struct Vec3 {
  double x;
  double y;
  double z;
};

// A point of a cross-section outline, in the section's (u, v) plane, m.
struct Vec2 {
  double u;
  double v;
};

// A right-handed frame that places a loft: origin plus unit axes u, v and w (loft axis).
struct Frame {
  Vec3 origin;
  Vec3 u;
  Vec3 v;
  Vec3 w;
};

// One cross-section of a loft: a convex outline, counter-clockwise seen from +w, at w_m.
struct Ring {
  double w_m;
  std::vector<Vec2> outline;
};

// Triangle mesh split into named objects (one OBJ `o` line each).
struct Mesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<std::size_t, 3>> triangles;
  // (object name, index of its first triangle)
  std::vector<std::pair<std::string, std::size_t>> objects;
};

// Frame axes used below: loft along z, along x, along y (all right-handed).
constexpr Vec3 kX{1, 0, 0};
constexpr Vec3 kY{0, 1, 0};
constexpr Vec3 kZ{0, 0, 1};

Frame along_z(Vec3 origin) {
  return {origin, kX, kY, kZ};
}
Frame along_x(Vec3 origin) {
  return {origin, kY, kZ, kX};
}
Frame along_y(Vec3 origin) {
  return {origin, kZ, kX, kY};
}

// Maps a section point (u, v) at height w into the mesh frame.
Vec3 place(const Frame& f, Vec2 p, double w) {
  return {f.origin.x + p.u * f.u.x + p.v * f.v.x + w * f.w.x, f.origin.y + p.u * f.u.y + p.v * f.v.y + w * f.w.y,
          f.origin.z + p.u * f.u.z + p.v * f.v.z + w * f.w.z};
}

// Rectangle with rounded corners (segments_per_corner = 1 gives a chamfer), CCW.
std::vector<Vec2> rounded_rect(double half_u_m, double half_v_m, double radius_m, int segments_per_corner) {
  std::vector<Vec2> out;
  const std::array<Vec2, 4> centres{{{half_u_m - radius_m, half_v_m - radius_m},
                                     {-half_u_m + radius_m, half_v_m - radius_m},
                                     {-half_u_m + radius_m, -half_v_m + radius_m},
                                     {half_u_m - radius_m, -half_v_m + radius_m}}};
  for (int corner = 0; corner < 4; ++corner) {
    for (int k = 0; k <= segments_per_corner; ++k) {
      const double a = (corner + static_cast<double>(k) / segments_per_corner) * kPi / 2;
      out.push_back({centres[corner].u + radius_m * std::cos(a), centres[corner].v + radius_m * std::sin(a)});
    }
  }
  return out;
}

// Ellipse with semi-axes a (u) and b (v), CCW, starting on +u.
std::vector<Vec2> ellipse(double a_m, double b_m, int segments) {
  std::vector<Vec2> out;
  for (int k = 0; k < segments; ++k) {
    const double t = 2 * kPi * k / segments;
    out.push_back({a_m * std::cos(t), b_m * std::sin(t)});
  }
  return out;
}

// Appends a closed loft: side quads between consecutive rings, and a triangle fan at each
// end to an apex on the axis (cap_start_w_m below the first ring, cap_end_w_m above the
// last; equal to the ring's w for a flat cap). All rings must have the same point count.
void add_loft(Mesh& mesh, const std::string& name, const Frame& frame, const std::vector<Ring>& rings,
              double cap_start_w_m, double cap_end_w_m) {
  mesh.objects.emplace_back(name, mesh.triangles.size());
  const std::size_t first = mesh.vertices.size();
  const std::size_t n = rings.front().outline.size();

  // Ring vertices, then the two cap apexes.
  for (const Ring& ring : rings) {
    for (const Vec2& p : ring.outline) mesh.vertices.push_back(place(frame, p, ring.w_m));
  }
  const std::size_t apex_start = mesh.vertices.size();
  mesh.vertices.push_back(place(frame, {0, 0}, cap_start_w_m));
  const std::size_t apex_end = mesh.vertices.size();
  mesh.vertices.push_back(place(frame, {0, 0}, cap_end_w_m));

  // Side walls: tangent x w points outward for CCW outlines.
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t a = first + r * n + j;
      const std::size_t b = first + r * n + (j + 1) % n;
      const std::size_t c = b + n;
      const std::size_t d = a + n;
      mesh.triangles.push_back({a, b, c});
      mesh.triangles.push_back({a, c, d});
    }
  }

  // Caps: the start cap faces -w, the end cap +w.
  const std::size_t last = first + (rings.size() - 1) * n;
  for (std::size_t j = 0; j < n; ++j) {
    mesh.triangles.push_back({apex_start, first + (j + 1) % n, first + j});
    mesh.triangles.push_back({apex_end, last + j, last + (j + 1) % n});
  }
}

// Closed cylinder along the frame's w axis, from w0_m to w1_m.
void add_cylinder(Mesh& mesh, const std::string& name, const Frame& frame, double radius_m, double w0_m, double w1_m,
                  int segments) {
  const std::vector<Vec2> c = ellipse(radius_m, radius_m, segments);
  add_loft(mesh, name, frame, {{w0_m, c}, {w1_m, c}}, w0_m, w1_m);
}

// Box with chamfered edges along w and tapered (chamfered) ends, w0_m..w1_m.
void add_chamfered_box(Mesh& mesh, const std::string& name, const Frame& frame, double half_u_m, double half_v_m,
                       double w0_m, double w1_m, double chamfer_m) {
  const std::vector<Vec2> mid = rounded_rect(half_u_m, half_v_m, chamfer_m, 1);
  const std::vector<Vec2> end = rounded_rect(half_u_m - chamfer_m, half_v_m - chamfer_m, chamfer_m / 2, 1);
  add_loft(mesh, name, frame, {{w0_m, end}, {w0_m + chamfer_m, mid}, {w1_m - chamfer_m, mid}, {w1_m, end}}, w0_m, w1_m);
}

// UV sphere (optionally flattened: z semi-axis = radius * z_scale).
void add_sphere(Mesh& mesh, const std::string& name, Vec3 centre, double radius_m, double z_scale, int segments,
                int stacks) {
  std::vector<Ring> rings;
  for (int k = 1; k < stacks; ++k) {
    const double polar = kPi * (1.0 - static_cast<double>(k) / stacks);
    const double r = radius_m * std::sin(polar);
    rings.push_back({radius_m * z_scale * std::cos(polar), ellipse(r, r, segments)});
  }
  add_loft(mesh, name, along_z(centre), rings, -radius_m * z_scale, radius_m * z_scale);
}

// Formats one coordinate with a fixed precision (0.01 mm); no negative zero.
std::string fmt(double value_m) {
  if (std::fabs(value_m) < 5e-6) value_m = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.5f", value_m);
  return buf;
}

// Writes the mesh as OBJ (1-based indices, one `o` per object); false on I/O error.
bool write_obj(const Mesh& mesh, const std::string& path, const std::string& title) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (file == nullptr) return false;
  std::string text = "# " + title + "\n# generated by models/tools/mesh_gen.cpp; do not edit\n";
  for (const Vec3& v : mesh.vertices) {
    text += "v " + fmt(v.x) + " " + fmt(v.y) + " " + fmt(v.z) + "\n";
  }
  for (std::size_t obj = 0; obj < mesh.objects.size(); ++obj) {
    const std::size_t end = obj + 1 < mesh.objects.size() ? mesh.objects[obj + 1].second : mesh.triangles.size();
    text += "o " + mesh.objects[obj].first + "\n";
    for (std::size_t t = mesh.objects[obj].second; t < end; ++t) {
      const auto& tri = mesh.triangles[t];
      text += "f " + std::to_string(tri[0] + 1) + " " + std::to_string(tri[1] + 1) + " " + std::to_string(tri[2] + 1) +
              "\n";
    }
  }
  const bool ok = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  return std::fclose(file) == 0 && ok;
}

// Body shell: 0.30 x 0.13 x 0.08 m chamfered box, a raised deck for the electronics.
Mesh body_mesh() {
  Mesh m;
  add_chamfered_box(m, "shell", along_x({0, 0, 0}), 0.065, 0.040, -0.150, 0.150, 0.012);
  add_chamfered_box(m, "deck", along_x({0, 0, 0.040}), 0.045, 0.008, -0.110, 0.090, 0.005);
  return m;
}

// Front marker ("head"): a block ahead of the shell with two eyes, so front reads at a glance.
Mesh head_mesh() {
  Mesh m;
  add_chamfered_box(m, "head", along_x({0, 0, 0.008}), 0.038, 0.026, 0.146, 0.168, 0.008);
  add_cylinder(m, "eye_left", along_x({0, 0.018, 0.014}), 0.006, 0.166, 0.172, 12);
  add_cylinder(m, "eye_right", along_x({0, -0.018, 0.014}), 0.006, 0.166, 0.172, 12);
  return m;
}

// Hip housing of a left leg (extends to +y; right legs rotate it by yaw pi, it is symmetric
// in x): the hip servo's horn on the hip axis, the bracket holding the upper-leg and knee
// servos, and the upper-leg servo's output boss at the upper-leg axis (y = 0.104 m).
Mesh hip_mesh() {
  Mesh m;
  add_cylinder(m, "hip_horn", along_x({0, 0, 0}), 0.022, -0.030, 0.030, 20);
  add_chamfered_box(m, "bracket", along_y({0, 0, 0}), 0.034, 0.032, 0.004, 0.090, 0.006);
  add_cylinder(m, "upper_boss", along_y({0, 0, 0}), 0.016, 0.090, 0.096, 20);
  return m;
}

// Upper leg: a carbon plate, hip boss to knee boss, tapering toward the knee.
Mesh upper_mesh() {
  Mesh m;
  add_loft(m, "plate", along_z({0, 0, 0}),
           {{-0.160, rounded_rect(0.012, 0.005, 0.004, 3)}, {0.0, rounded_rect(0.020, 0.005, 0.004, 3)}}, -0.160, 0.0);
  add_cylinder(m, "hip_boss", along_y({0, 0, 0}), 0.020, -0.006, 0.006, 20);
  add_cylinder(m, "knee_boss", along_y({0, 0, -0.150}), 0.013, -0.007, 0.007, 16);
  return m;
}

// Lower leg: a slim plate from the knee to the spring-damper, and the damper barrel above
// the paw (the paw link carries the paw itself).
Mesh lower_mesh() {
  Mesh m;
  add_loft(m, "plate", along_z({0, 0, 0}),
           {{-0.100, rounded_rect(0.008, 0.004, 0.003, 3)}, {0.012, rounded_rect(0.012, 0.004, 0.003, 3)}}, -0.100,
           0.012);
  add_cylinder(m, "damper", along_z({0, 0, 0}), 0.011, -0.132, -0.090, 20);
  return m;
}

// Paw: TPU ball, radius 0.020 m, slightly flattened, plus the piston into the damper.
Mesh paw_mesh() {
  Mesh m;
  add_sphere(m, "ball", {0, 0, 0}, 0.020, 0.9, 16, 8);
  add_cylinder(m, "piston", along_z({0, 0, 0}), 0.006, 0.010, 0.030, 12);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <out_dir>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];

  // One file per visual; names are referenced from hyperdog.urdf.
  struct Output {
    const char* file;
    const char* title;
    Mesh mesh;
  };
  const std::array<Output, 6> outputs{{
      {"body.obj", "HyperDog body shell (base_link frame)", body_mesh()},
      {"head.obj", "HyperDog front marker (base_link frame)", head_mesh()},
      {"hip.obj", "HyperDog hip housing, left leg (L_hip_link frame)", hip_mesh()},
      {"upper_leg.obj", "HyperDog upper leg (L_upper_link frame)", upper_mesh()},
      {"lower_leg.obj", "HyperDog lower leg (L_lower_link frame)", lower_mesh()},
      {"paw.obj", "HyperDog paw (L_paw_link frame)", paw_mesh()},
  }};
  for (const Output& out : outputs) {
    const std::string path = dir + "/" + out.file;
    if (!write_obj(out.mesh, path, out.title)) {
      std::fprintf(stderr, "hyperdog_mesh_gen: cannot write %s\n", path.c_str());
      return 1;
    }
  }
  return 0;
}
