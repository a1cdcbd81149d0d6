// minidog_mesh_gen: writes the visual meshes of the bundled third-party model
// (models/minidog/minidog.urdf) into a folder, in the formats other robots' URDFs ship them:
// Collada (.dae, authored in millimetres or centimetres with Y up and the geometry under node
// transforms) and STL (binary and ASCII; no units: metres, or millimetres scaled by the URDF's
// <mesh scale>).
//
//   minidog_mesh_gen <out_dir>
//
// std only and deterministic: the same build writes byte-identical files, so the committed
// meshes under models/minidog/meshes/ can be checked against a fresh run (ctest
// `model.minidog_meshes_up_to_date`). Each part is first built in its link frame (metres,
// x forward, y left, z up) as the same primitive as the link's collision geometry, then mapped
// into the file's own frame through the inverse of the transforms a reader must apply (the
// file's unit, its up axis, its node transforms, the URDF's mesh scale;
// models/minidog/meshes/README.md lists them). A reader that skips one of them draws the part
// scaled, rotated or displaced against its collision geometry. Every shell is closed and wound
// counter-clockwise seen from outside.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

// A point or direction, in whatever frame the caller says.
struct Vec3 {
  double x;
  double y;
  double z;
};

Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec3 operator*(double s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
double dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 unit(Vec3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0.0 ? (1.0 / n) * a : a;
}

// One triangle, counter-clockwise seen from outside.
struct Triangle {
  Vec3 a;
  Vec3 b;
  Vec3 c;
  Vec3 normal() const { return unit(cross(b - a, c - a)); }
};
using Shell = std::vector<Triangle>;

// An affine map p -> linear * p + offset (row-major 3x3).
struct Affine {
  std::array<std::array<double, 3>, 3> linear{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Vec3 offset{0, 0, 0};

  Vec3 apply_linear(Vec3 v) const {
    return {linear[0][0] * v.x + linear[0][1] * v.y + linear[0][2] * v.z,
            linear[1][0] * v.x + linear[1][1] * v.y + linear[1][2] * v.z,
            linear[2][0] * v.x + linear[2][1] * v.y + linear[2][2] * v.z};
  }
  Vec3 apply(Vec3 p) const { return apply_linear(p) + offset; }
};

Affine operator*(const Affine& a, const Affine& b) {
  Affine out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      out.linear[i][j] = 0.0;
      for (int k = 0; k < 3; ++k) out.linear[i][j] += a.linear[i][k] * b.linear[k][j];
    }
  out.offset = a.apply(b.offset);
  return out;
}

Affine translation(Vec3 t) {
  Affine a;
  a.offset = t;
  return a;
}

Affine uniform_scale(double s) {
  Affine a;
  for (int i = 0; i < 3; ++i) a.linear[i][i] = s;
  return a;
}

// A rotation by a multiple of 90 degrees about a unit axis (Rodrigues), exact: the sines and
// cosines are 0 or +-1, so a fresh run writes the same digits on every platform.
Affine rotation(Vec3 axis, int angle_deg) {
  const int quarter = ((angle_deg / 90) % 4 + 4) % 4;
  const double c = quarter == 0 ? 1.0 : quarter == 2 ? -1.0 : 0.0;
  const double s = quarter == 1 ? 1.0 : quarter == 3 ? -1.0 : 0.0;
  const double x = axis.x, y = axis.y, z = axis.z, t = 1.0 - c;
  Affine a;
  a.linear = {{{t * x * x + c, t * x * y - s * z, t * x * z + s * y},
               {t * x * y + s * z, t * y * y + c, t * y * z - s * x},
               {t * x * z - s * y, t * y * z + s * x, t * z * z + c}}};
  return a;
}

// The inverse of a rotation times a uniform scale plus an offset (every map used here).
Affine inverse(const Affine& a) {
  const double s2 = dot({a.linear[0][0], a.linear[1][0], a.linear[2][0]},
                        {a.linear[0][0], a.linear[1][0], a.linear[2][0]});  // squared scale
  Affine out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.linear[i][j] = a.linear[j][i] / s2;
  out.offset = -1.0 * out.apply_linear(a.offset);
  return out;
}

// Each triangle of a convex shell turned to face away from the shell's centre.
void orient_outward(Shell& shell, Vec3 centre) {
  for (Triangle& t : shell) {
    const Vec3 mid = (1.0 / 3.0) * (t.a + t.b + t.c);
    if (dot(cross(t.b - t.a, t.c - t.a), mid - centre) < 0.0) std::swap(t.b, t.c);
  }
}

void add_quad(Shell& shell, Vec3 p0, Vec3 p1, Vec3 p2, Vec3 p3) {
  shell.push_back({p0, p1, p2});
  shell.push_back({p0, p2, p3});
}

// An axis-aligned box: centre and full edge lengths [m].
Shell box(Vec3 centre, Vec3 size) {
  const Vec3 h = 0.5 * size;
  auto corner = [&](int i, int j, int k) { return centre + Vec3{i ? h.x : -h.x, j ? h.y : -h.y, k ? h.z : -h.z}; };
  Shell s;
  add_quad(s, corner(1, 0, 0), corner(1, 1, 0), corner(1, 1, 1), corner(1, 0, 1));
  add_quad(s, corner(0, 0, 0), corner(0, 0, 1), corner(0, 1, 1), corner(0, 1, 0));
  add_quad(s, corner(0, 1, 0), corner(0, 1, 1), corner(1, 1, 1), corner(1, 1, 0));
  add_quad(s, corner(0, 0, 0), corner(1, 0, 0), corner(1, 0, 1), corner(0, 0, 1));
  add_quad(s, corner(0, 0, 1), corner(1, 0, 1), corner(1, 1, 1), corner(0, 1, 1));
  add_quad(s, corner(0, 0, 0), corner(0, 1, 0), corner(1, 1, 0), corner(1, 0, 0));
  orient_outward(s, centre);
  return s;
}

// A point at angle a [rad] on the circle of radius r around `axis` (0 x, 1 y, 2 z) at height
// w along it, centred on `centre`. Angle 0 lies on the next axis (y for x, z for y, x for z).
Vec3 on_circle(Vec3 centre, int axis, double r, double a, double w) {
  const double u = r * std::cos(a), v = r * std::sin(a);
  switch (axis) {
    case 0:
      return centre + Vec3{w, u, v};
    case 1:
      return centre + Vec3{v, w, u};
    default:
      return centre + Vec3{u, v, w};
  }
}

// A closed cylinder along a coordinate axis: centre, radius, full length [m], segments (a
// multiple of 4 puts vertices on the extremes, so the bounding box is the cylinder's).
Shell cylinder(Vec3 centre, int axis, double radius, double length, int segments) {
  Shell s;
  const double h = 0.5 * length;
  const Vec3 top = on_circle(centre, axis, 0.0, 0.0, h), bottom = on_circle(centre, axis, 0.0, 0.0, -h);
  for (int i = 0; i < segments; ++i) {
    const double a0 = 2.0 * kPi * i / segments, a1 = 2.0 * kPi * (i + 1) / segments;
    const Vec3 t0 = on_circle(centre, axis, radius, a0, h), t1 = on_circle(centre, axis, radius, a1, h);
    const Vec3 b0 = on_circle(centre, axis, radius, a0, -h), b1 = on_circle(centre, axis, radius, a1, -h);
    add_quad(s, b0, b1, t1, t0);
    s.push_back({top, t0, t1});
    s.push_back({bottom, b1, b0});
  }
  orient_outward(s, centre);
  return s;
}

// A UV sphere: `rings` bands from pole to pole, `segments` around (poles on z).
Shell sphere(Vec3 centre, double radius, int rings, int segments) {
  auto point = [&](int ring, int seg) {
    const double polar = kPi * ring / rings, a = 2.0 * kPi * seg / segments;
    return centre + radius * Vec3{std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar)};
  };
  Shell s;
  for (int r = 0; r < rings; ++r)
    for (int i = 0; i < segments; ++i) {
      const Vec3 p00 = point(r, i), p01 = point(r, i + 1), p10 = point(r + 1, i), p11 = point(r + 1, i + 1);
      if (r == 0) {
        s.push_back({p00, p10, p11});
      } else if (r == rings - 1) {
        s.push_back({p00, p10, p01});
      } else {
        add_quad(s, p00, p10, p11, p01);
      }
    }
  orient_outward(s, centre);
  return s;
}

// The shell in another frame: each vertex through `a`; the winding is kept (a has det > 0).
Shell mapped(const Shell& shell, const Affine& a) {
  Shell out;
  for (const Triangle& t : shell) out.push_back({a.apply(t.a), a.apply(t.b), a.apply(t.c)});
  return out;
}

// A number with `decimals` digits, never "-0.000".
std::string number(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  std::string s = buf;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

std::string vec_text(Vec3 v, int decimals) {
  return number(v.x, decimals) + " " + number(v.y, decimals) + " " + number(v.z, decimals);
}

// One Collada <node>: its transform elements (as written, in file units), the part it holds
// in the link frame, and its children.
struct DaeNode {
  std::string name;
  std::vector<std::string> transform_xml;  // e.g. "<translate>30 12 -8</translate>"
  Affine transform;                        // the same, composed in file order
  Shell part_link_m;                       // in the link frame [m]
  std::vector<DaeNode> children;
};

// A Collada file: its unit (metres per file unit) and up axis, and its nodes.
struct DaeFile {
  std::string unit_name;
  double metres_per_unit;
  bool y_up;
  std::vector<DaeNode> nodes;
};

// What a reader applies above every node: the unit's scale and, for Y_UP, the rotation that
// takes the file's y onto z (x stays, file z becomes -y): +90 deg about x.
Affine file_to_link(const DaeFile& f) {
  Affine a = uniform_scale(f.metres_per_unit);
  return f.y_up ? rotation({1, 0, 0}, 90) * a : a;
}

// A space-separated list grown by one item.
void append_item(std::string& list, const std::string& item) {
  if (!list.empty()) list += ' ';
  list += item;
}

void collect_geometry(const DaeNode& n, const Affine& above, std::string& out) {
  const Affine to_link = above * n.transform;
  const Shell part = mapped(n.part_link_m, inverse(to_link));
  const std::string id = n.name + "-mesh";
  std::string positions, normals, indices;
  for (size_t i = 0; i < part.size(); ++i) {
    const Triangle& t = part[i];
    for (const Vec3& p : {t.a, t.b, t.c}) append_item(positions, vec_text(p, 4));
    append_item(normals, vec_text(t.normal(), 6));
    for (size_t k = 0; k < 3; ++k) append_item(indices, std::to_string(3 * i + k) + " " + std::to_string(i));
  }
  const std::string np = std::to_string(9 * part.size()), nn = std::to_string(3 * part.size());
  out += "    <geometry id=\"" + id + "\" name=\"" + n.name + "\">\n      <mesh>\n";
  out += "        <source id=\"" + id + "-positions\">\n          <float_array id=\"" + id +
         "-positions-array\" count=\"" + np + "\">" + positions + "</float_array>\n";
  out += "          <technique_common>\n            <accessor source=\"#" + id + "-positions-array\" count=\"" +
         std::to_string(3 * part.size()) +
         "\" stride=\"3\">\n              <param name=\"X\" type=\"float\"/>\n              <param name=\"Y\" "
         "type=\"float\"/>\n              <param name=\"Z\" type=\"float\"/>\n            </accessor>\n          "
         "</technique_common>\n        </source>\n";
  out += "        <source id=\"" + id + "-normals\">\n          <float_array id=\"" + id + "-normals-array\" count=\"" +
         nn + "\">" + normals + "</float_array>\n";
  out += "          <technique_common>\n            <accessor source=\"#" + id + "-normals-array\" count=\"" +
         std::to_string(part.size()) +
         "\" stride=\"3\">\n              <param name=\"X\" type=\"float\"/>\n              <param name=\"Y\" "
         "type=\"float\"/>\n              <param name=\"Z\" type=\"float\"/>\n            </accessor>\n          "
         "</technique_common>\n        </source>\n";
  out += "        <vertices id=\"" + id + "-vertices\">\n          <input semantic=\"POSITION\" source=\"#" + id +
         "-positions\"/>\n        </vertices>\n";
  out += "        <triangles count=\"" + std::to_string(part.size()) +
         "\">\n          <input semantic=\"VERTEX\" source=\"#" + id +
         "-vertices\" offset=\"0\"/>\n          <input semantic=\"NORMAL\" source=\"#" + id +
         "-normals\" offset=\"1\"/>\n          <p>" + indices + "</p>\n        </triangles>\n";
  out += "      </mesh>\n    </geometry>\n";
  for (const DaeNode& c : n.children) collect_geometry(c, to_link, out);
}

void collect_node(const DaeNode& n, const std::string& indent, std::string& out) {
  out += indent + "<node id=\"" + n.name + "\" name=\"" + n.name + "\" type=\"NODE\">\n";
  for (const std::string& t : n.transform_xml) out += indent + "  " + t + "\n";
  out += indent + "  <instance_geometry url=\"#" + n.name + "-mesh\" name=\"" + n.name + "\"/>\n";
  for (const DaeNode& c : n.children) collect_node(c, indent + "  ", out);
  out += indent + "</node>\n";
}

std::string collada(const DaeFile& f) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
      "  <asset>\n    <contributor>\n      <authoring_tool>minidog_mesh_gen "
      "(models/tools/minidog_mesh_gen.cpp)</authoring_tool>\n    </contributor>\n";
  out += "    <unit name=\"" + f.unit_name + "\" meter=\"" + number(f.metres_per_unit, 3) + "\"/>\n";
  out += std::string("    <up_axis>") + (f.y_up ? "Y_UP" : "Z_UP") + "</up_axis>\n  </asset>\n";
  out += "  <library_geometries>\n";
  for (const DaeNode& n : f.nodes) collect_geometry(n, file_to_link(f), out);
  out += "  </library_geometries>\n  <library_visual_scenes>\n    <visual_scene id=\"Scene\" name=\"Scene\">\n";
  for (const DaeNode& n : f.nodes) collect_node(n, "      ", out);
  out +=
      "    </visual_scene>\n  </library_visual_scenes>\n  <scene>\n    <instance_visual_scene "
      "url=\"#Scene\"/>\n  </scene>\n</COLLADA>\n";
  return out;
}

// Binary STL: an 80-byte header (not starting with "solid", which readers take for ASCII),
// the triangle count, then per triangle the normal and three vertices as little-endian
// float32 and a zero attribute word.
std::string binary_stl(const Shell& s, const std::string& title) {
  std::string out(80, ' ');
  const std::string head = "binary STL " + title;
  out.replace(0, std::min(head.size(), out.size()), head.substr(0, 80));
  auto put_u32 = [&out](uint32_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
  };
  auto put_float = [&](double v) {
    const float f = static_cast<float>(v);
    uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    put_u32(bits);
  };
  put_u32(static_cast<uint32_t>(s.size()));
  for (const Triangle& t : s) {
    for (const Vec3& v : {t.normal(), t.a, t.b, t.c}) {
      put_float(v.x);
      put_float(v.y);
      put_float(v.z);
    }
    out += std::string(2, '\0');
  }
  return out;
}

std::string ascii_stl(const Shell& s, const std::string& name) {
  std::string out = "solid " + name + "\n";
  for (const Triangle& t : s) {
    out += "  facet normal " + vec_text(t.normal(), 6) + "\n    outer loop\n";
    for (const Vec3& v : {t.a, t.b, t.c}) out += "      vertex " + vec_text(v, 6) + "\n";
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid " + name + "\n";
}

bool write_file(const std::string& path, const std::string& bytes) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return false;
  const bool ok = std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
  return std::fclose(f) == 0 && ok;
}

// The minidog's parts, in their link frames [m]: the same primitives as the URDF's collision
// geometry (models/minidog/README.md), plus a marker block on the front of the trunk.
Shell trunk_part() {
  return box({0, 0, 0}, {0.26, 0.12, 0.07});
}
Shell head_part() {
  return box({0.13, 0, 0.035}, {0.03, 0.07, 0.03});
}
Shell hip_part() {
  return cylinder({0, 0, 0}, 1, 0.025, 0.03, 24);
}
Shell thigh_part() {
  return box({0, 0, -0.07}, {0.025, 0.02, 0.14});
}
Shell calf_part() {
  return cylinder({0, 0, -0.06}, 2, 0.008, 0.12, 16);
}
Shell foot_part() {
  return sphere({0, 0, 0}, 0.018, 12, 24);
}

// trunk.dae: millimetres, Y up; node "trunk" = translate (30, 12, -8) * rotate 90 deg about y,
// its child "head" = translate (-40, 5, 110) * rotate 180 deg about z.
DaeFile trunk_file() {
  DaeNode head{"head",
               {"<translate sid=\"location\">-40 5 110</translate>", "<rotate sid=\"rotationZ\">0 0 1 180</rotate>"},
               translation({-40, 5, 110}) * rotation({0, 0, 1}, 180),
               head_part(),
               {}};
  DaeNode trunk{"trunk",
                {"<translate sid=\"location\">30 12 -8</translate>", "<rotate sid=\"rotationY\">0 1 0 90</rotate>"},
                translation({30, 12, -8}) * rotation({0, 1, 0}, 90),
                trunk_part(),
                {head}};
  return {"millimeter", 0.001, true, {trunk}};
}

// thigh.dae: centimetres, Y up; node "thigh" = the <matrix> rotate 90 deg about z, then
// translate (1.5, 2, 0.5).
DaeFile thigh_file() {
  const Affine m = translation({1.5, 2, 0.5}) * rotation({0, 0, 1}, 90);
  std::string matrix = "<matrix sid=\"transform\">";
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) matrix += number(m.linear[i][j], 0) + " ";
    matrix += number(i == 0 ? m.offset.x : i == 1 ? m.offset.y : m.offset.z, 1) + " ";
  }
  matrix += "0 0 0 1</matrix>";
  DaeNode thigh{"thigh", {matrix}, m, thigh_part(), {}};
  return {"centimeter", 0.01, true, {thigh}};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <out_dir>\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  const struct {
    const char* file;
    std::string bytes;
  } outputs[] = {
      {"trunk.dae", collada(trunk_file())},
      {"thigh.dae", collada(thigh_file())},
      {"hip.stl", binary_stl(hip_part(), "minidog hip, metres")},
      {"calf.stl", ascii_stl(calf_part(), "calf")},
      // Millimetres: the URDF gives <mesh scale="0.001 0.001 0.001">.
      {"foot.stl", binary_stl(mapped(foot_part(), uniform_scale(1000.0)), "minidog foot, millimetres")},
  };
  for (const auto& o : outputs) {
    const std::string path = dir + "/" + o.file;
    if (!write_file(path, o.bytes)) {
      std::fprintf(stderr, "minidog_mesh_gen: cannot write %s\n", path.c_str());
      return 1;
    }
  }
  return 0;
}
