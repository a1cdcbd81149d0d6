#pragma once
// Mesh files written by the tests: an axis-aligned box as Collada (with a unit, an up axis and
// a node tree of the test's choosing), ASCII STL and OBJ, and the box's corners for oracles.

#include <unistd.h>

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace hyperdog::test {

/// A box from `lo` to `hi` (file units): 8 corners (bit 0: x, 1: y, 2: z at hi) and 12
/// triangles, counter-clockwise seen from outside.
struct BoxMesh {
  std::vector<Eigen::Vector3d> corners;
  std::vector<std::array<int, 3>> triangles;
};

inline BoxMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  BoxMesh b;
  for (int k = 0; k < 8; ++k)
    b.corners.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(), k & 4 ? hi.z() : lo.z());
  // Face at axis a, side s: corners along u = a+1, v = a+2 (u x v = a) in order, reversed on the low side.
  for (int a = 0; a < 3; ++a) {
    const int u = 1 << ((a + 1) % 3), v = 1 << ((a + 2) % 3);
    for (int side = 0; side < 2; ++side) {
      const int base = side ? 1 << a : 0;
      std::array<int, 4> q = {base, base + u, base + u + v, base + v};
      if (!side) q = {q[0], q[3], q[2], q[1]};
      b.triangles.push_back({q[0], q[1], q[2]});
      b.triangles.push_back({q[0], q[2], q[3]});
    }
  }
  return b;
}

/// A Collada 1.4.1 document holding `box` as geometry "box", with `<unit meter=...>`,
/// `<up_axis>` and the visual scene's nodes `nodes` (instance it with `<instance_geometry url="#box"/>`).
inline std::string collada(const BoxMesh& box, double meter, const std::string& up_axis, const std::string& nodes) {
  std::ostringstream os;
  os.precision(17);
  os << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
     << "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
     << "  <asset><unit name=\"u\" meter=\"" << meter << "\"/><up_axis>" << up_axis << "</up_axis></asset>\n"
     << "  <library_geometries><geometry id=\"box\" name=\"box\"><mesh>\n"
     << "    <source id=\"box-pos\"><float_array id=\"box-pos-array\" count=\"" << 3 * box.corners.size() << "\">";
  for (const Eigen::Vector3d& c : box.corners) os << c.x() << ' ' << c.y() << ' ' << c.z() << ' ';
  os << "</float_array>\n      <technique_common><accessor source=\"#box-pos-array\" count=\"" << box.corners.size()
     << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
     << "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
     << "    <vertices id=\"box-vtx\"><input semantic=\"POSITION\" source=\"#box-pos\"/></vertices>\n"
     << "    <triangles count=\"" << box.triangles.size() << "\"><input semantic=\"VERTEX\" source=\"#box-vtx\" "
     << "offset=\"0\"/><p>";
  for (const auto& t : box.triangles) os << t[0] << ' ' << t[1] << ' ' << t[2] << ' ';
  os << "</p></triangles>\n  </mesh></geometry></library_geometries>\n"
     << "  <library_visual_scenes><visual_scene id=\"Scene\" name=\"Scene\">\n"
     << nodes << "\n  </visual_scene></library_visual_scenes>\n"
     << "  <scene><instance_visual_scene url=\"#Scene\"/></scene>\n</COLLADA>\n";
  return os.str();
}

/// ASCII STL of `box` (facet normals from the winding).
inline std::string stl(const BoxMesh& box) {
  std::ostringstream os;
  os.precision(17);
  os << "solid box\n";
  for (const auto& t : box.triangles) {
    const Eigen::Vector3d& a = box.corners[t[0]];
    const Eigen::Vector3d& b = box.corners[t[1]];
    const Eigen::Vector3d& c = box.corners[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
    os << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n outer loop\n";
    for (const Eigen::Vector3d* p : {&a, &b, &c}) os << "  vertex " << p->x() << ' ' << p->y() << ' ' << p->z() << '\n';
    os << " endloop\nendfacet\n";
  }
  os << "endsolid box\n";
  return os.str();
}

/// OBJ with each box as its own object ("o part<i>").
inline std::string obj(const std::vector<BoxMesh>& boxes) {
  std::ostringstream os;
  os.precision(17);
  int first = 1;
  for (size_t i = 0; i < boxes.size(); ++i) {
    os << "o part" << i << '\n';
    for (const Eigen::Vector3d& c : boxes[i].corners) os << "v " << c.x() << ' ' << c.y() << ' ' << c.z() << '\n';
    for (const auto& t : boxes[i].triangles)
      os << "f " << first + t[0] << ' ' << first + t[1] << ' ' << first + t[2] << '\n';
    first += static_cast<int>(boxes[i].corners.size());
  }
  return os.str();
}

/// Writes `text` to `path` (folders created) and returns the path.
inline std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

/// A fresh, empty folder under the temporary directory.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("hyperdog_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

}  // namespace hyperdog::test
