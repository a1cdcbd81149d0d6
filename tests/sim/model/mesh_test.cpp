// load_mesh: every mesh through its scene-graph node's accumulated transform, the Collada unit
// and up axis, the URDF scale; checked against the fixture box's corners carried through the
// same transforms by hand, for Collada (Z_UP, Y_UP, X_UP, millimetres, nested and instanced
// nodes, a mirroring node), STL and OBJ. Raw vertices (no scene graph) miss the oracle.
#include "sim/model/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/model/model_error.hpp"
#include "sim/model/urdf_model.hpp"
#include "tests/sim/model/mesh_fixtures.hpp"

namespace hyperdog::sim {
namespace {

using test::box_mesh;
using test::BoxMesh;

struct Bounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

Bounds bounds_of(const TriangleMesh& m) {
  Bounds b;
  for (const Eigen::Vector3f& v : m.vertices) b.add(v.cast<double>());
  return b;
}

// The oracle: the box's corners through `t`.
Bounds expected(const BoxMesh& box, const Eigen::Affine3d& t) {
  Bounds b;
  for (const Eigen::Vector3d& c : box.corners) b.add(t * c);
  return b;
}

bool same(const Bounds& a, const Bounds& b, double tol_m = 1e-6) {
  return (a.lo - b.lo).cwiseAbs().maxCoeff() < tol_m && (a.hi - b.hi).cwiseAbs().maxCoeff() < tol_m;
}

std::string text(const Bounds& b) {
  std::ostringstream os;
  os << "[" << b.lo.transpose() << "] .. [" << b.hi.transpose() << "]";
  return os.str();
}

Eigen::Affine3d translate(double x, double y, double z) {
  return Eigen::Affine3d(Eigen::Translation3d(x, y, z));
}
Eigen::Affine3d rotate(const Eigen::Vector3d& axis, double deg) {
  return Eigen::Affine3d(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, axis.normalized()));
}

// Every triangle and every vertex normal of a convex mesh faces away from `centre`.
void expect_outward(const TriangleMesh& m, const Eigen::Vector3f& centre) {
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    const Eigen::Vector3f a = m.vertices[m.indices[t]], b = m.vertices[m.indices[t + 1]],
                          c = m.vertices[m.indices[t + 2]];
    EXPECT_GT((b - a).cross(c - a).dot((a + b + c) / 3 - centre), 0.f) << "triangle " << t / 3 << " faces inward";
  }
  for (size_t v = 0; v < m.vertices.size(); ++v)
    EXPECT_GT(m.normals[v].dot(m.vertices[v] - centre), 0.f) << "normal " << v << " points inward";
}

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_dir("mesh_test"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) { return test::write_file(dir_ / name, text); }
  std::filesystem::path dir_;
};

// Millimetres, Z_UP, two nested nodes each translating and rotating.
const BoxMesh kMmBox = box_mesh({0, 0, 0}, {10, 20, 30});
constexpr char kNestedNodes[] = R"(<node id="outer" name="outer"><translate>100 0 0</translate><rotate>0 0 1 90</rotate>
      <node id="inner" name="inner"><translate>0 0 50</translate><rotate>1 0 0 30</rotate>
        <instance_geometry url="#box"/></node></node>)";

TEST_F(MeshFiles, ColladaMillimetresZUpNestedNodes) {
  const std::string path = write("mm_zup.dae", test::collada(kMmBox, 0.001, "Z_UP", kNestedNodes));
  const TriangleMesh m = load_mesh(path);
  const Bounds want = expected(kMmBox, Eigen::Affine3d(Eigen::Scaling(0.001)) * translate(100, 0, 0) *
                                           rotate({0, 0, 1}, 90) * translate(0, 0, 50) * rotate({1, 0, 0}, 30));
  EXPECT_TRUE(same(bounds_of(m), want)) << text(bounds_of(m)) << " want " << text(want);
  EXPECT_EQ(m.indices.size(), 36u);
  // Every vertex is one of the corners carried through (not merely the bounds).
  const Eigen::Affine3d t = Eigen::Affine3d(Eigen::Scaling(0.001)) * translate(100, 0, 0) * rotate({0, 0, 1}, 90) *
                            translate(0, 0, 50) * rotate({1, 0, 0}, 30);
  for (const Eigen::Vector3f& v : m.vertices) {
    double nearest = 1e300;
    for (const Eigen::Vector3d& c : kMmBox.corners) nearest = std::min(nearest, (t * c - v.cast<double>()).norm());
    EXPECT_LT(nearest, 1e-6) << v.transpose();
  }
}

// The check fails when the scene graph is ignored: raw vertices are the file's numbers.
TEST_F(MeshFiles, RawVerticesMissTheNodeTransformsAndUnit) {
  const std::string path = write("mm_zup.dae", test::collada(kMmBox, 0.001, "Z_UP", kNestedNodes));
  const TriangleMesh raw = load_mesh(path, Eigen::Vector3d::Ones(), MeshFrame::kRawVertices);
  const Bounds want = expected(kMmBox, Eigen::Affine3d(Eigen::Scaling(0.001)) * translate(100, 0, 0) *
                                           rotate({0, 0, 1}, 90) * translate(0, 0, 50) * rotate({1, 0, 0}, 30));
  EXPECT_FALSE(same(bounds_of(raw), want));
  EXPECT_TRUE(same(bounds_of(raw), expected(kMmBox, Eigen::Affine3d::Identity()))) << text(bounds_of(raw));
}

// Y_UP: the file's up (+y) becomes +z, its +z (toward the viewer) -y; a <matrix> node translates first.
TEST_F(MeshFiles, ColladaYUpStandsUp) {
  const BoxMesh box = box_mesh({0, 0, 0}, {0.1, 0.2, 0.3});
  const std::string path =
      write("yup.dae", test::collada(box, 1.0, "Y_UP",
                                     R"(<node id="n" name="n"><matrix>1 0 0 1  0 1 0 2  0 0 1 3  0 0 0 1</matrix>
                                  <instance_geometry url="#box"/></node>)"));
  const Bounds got = bounds_of(load_mesh(path));
  const Bounds want = expected(box, rotate({1, 0, 0}, 90) * translate(1, 2, 3));
  EXPECT_TRUE(same(got, want)) << text(got) << " want " << text(want);
  // Directly: x stays, file y (2..2.2) is height, file z (3..3.3) goes to -y.
  EXPECT_NEAR(got.lo.z(), 2.0, 1e-6);
  EXPECT_NEAR(got.hi.z(), 2.2, 1e-6);
  EXPECT_NEAR(got.lo.y(), -3.3, 1e-6);
  // The URDF's scale acts in the URDF's frame, after the turn: its z scales the file's y.
  const Bounds scaled = bounds_of(load_mesh(path, Eigen::Vector3d(1, 2, 3)));
  const Bounds want_scaled =
      expected(box, Eigen::Affine3d(Eigen::Scaling(1.0, 2.0, 3.0)) * rotate({1, 0, 0}, 90) * translate(1, 2, 3));
  EXPECT_TRUE(same(scaled, want_scaled)) << text(scaled) << " want " << text(want_scaled);
}

// Z_UP keeps the file's axes; X_UP turns the file's +x up, +y to -x, +z to -y (Collada's axis table).
TEST_F(MeshFiles, ColladaZUpKeepsAxesAndXUpTurnsUp) {
  const BoxMesh box = box_mesh({0, 0, 0}, {0.1, 0.2, 0.3});
  const std::string node = R"(<node id="n" name="n"><instance_geometry url="#box"/></node>)";
  const Bounds z = bounds_of(load_mesh(write("zup.dae", test::collada(box, 1.0, "Z_UP", node))));
  EXPECT_TRUE(same(z, expected(box, Eigen::Affine3d::Identity()))) << text(z);
  const Bounds x = bounds_of(load_mesh(write("xup.dae", test::collada(box, 1.0, "X_UP", node))));
  Eigen::Matrix3d x_up;
  x_up << 0, -1, 0, 0, 0, -1, 1, 0, 0;
  EXPECT_TRUE(same(x, expected(box, Eigen::Affine3d(x_up)))) << text(x);
}

// A geometry two nodes instance is there twice; a mirroring node keeps the triangles facing out.
TEST_F(MeshFiles, ColladaInstancedTwiceAndMirrored) {
  const BoxMesh box = box_mesh({0, 0, 0}, {1, 1, 1});
  const std::string twice = write("twice.dae", test::collada(box, 1.0, "Z_UP", R"(
      <node id="a" name="a"><instance_geometry url="#box"/></node>
      <node id="b" name="b"><translate>5 0 0</translate><instance_geometry url="#box"/></node>)"));
  const TriangleMesh m = load_mesh(twice);
  EXPECT_EQ(m.indices.size(), 72u);
  EXPECT_TRUE(same(bounds_of(m), Bounds{{0, 0, 0}, {6, 1, 1}})) << text(bounds_of(m));
  const std::string mirrored = write("mirror.dae", test::collada(box, 1.0, "Z_UP", R"(
      <node id="m" name="m"><scale>-1 1 1</scale><instance_geometry url="#box"/></node>)"));
  const TriangleMesh mm = load_mesh(mirrored);
  EXPECT_TRUE(same(bounds_of(mm), Bounds{{-1, 0, 0}, {0, 1, 1}})) << text(bounds_of(mm));
  expect_outward(mm, Eigen::Vector3f(-0.5f, 0.5f, 0.5f));
  expect_outward(load_mesh(mirrored, Eigen::Vector3d(1, -2, 1)), Eigen::Vector3f(-0.5f, -1.f, 0.5f));
  const std::string once = write(
      "once.dae", test::collada(box, 1.0, "Z_UP", R"(<node id="a" name="a"><instance_geometry url="#box"/></node>)"));
  expect_outward(load_mesh(once), Eigen::Vector3f(0.5f, 0.5f, 0.5f));
}

// STL and OBJ have no unit or up axis: metres as written, then the URDF scale per axis.
TEST_F(MeshFiles, StlAndObjWithScale) {
  const BoxMesh box = box_mesh({-5, 0, 10}, {5, 40, 20});
  const std::string stl = write("box.stl", test::stl(box));
  const Eigen::Vector3d s(0.001, 0.002, 0.003);
  const Bounds got = bounds_of(load_mesh(stl, s));
  EXPECT_TRUE(same(got, expected(box, Eigen::Affine3d(Eigen::Scaling(s))))) << text(got);
  expect_outward(load_mesh(stl), Eigen::Vector3f(0, 20, 15));
  const std::string obj = write("two.obj", test::obj({box_mesh({0, 0, 0}, {1, 1, 1}), box_mesh({2, 0, 0}, {3, 1, 4})}));
  const TriangleMesh o = load_mesh(obj, Eigen::Vector3d(2, 1, 0.5));
  EXPECT_EQ(o.indices.size(), 72u);
  EXPECT_TRUE(same(bounds_of(o), Bounds{{0, 0, 0}, {6, 1, 2}})) << text(bounds_of(o));
}

// The URDF's <mesh scale> reaches the shape, and the loaded vertices are the scaled file.
TEST_F(MeshFiles, UrdfMeshScale) {
  const BoxMesh box = box_mesh({0, 0, 0}, {100, 50, 20});
  write("meshes/box_mm.stl", test::stl(box));
  const std::string urdf = write("robot.urdf", R"(<robot name="r">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="meshes/box_mm.stl" scale="0.001 0.001 0.001"/></geometry></visual>
    <collision><geometry><mesh filename="meshes/box_mm.stl" scale="0.001 0.002 0.001"/></geometry></collision>
  </link>
</robot>)");
  const ModelSpec model = load_urdf(urdf);
  const ShapeSpec& v = model.links[0].visuals[0].shape;
  EXPECT_EQ(v.mesh_scale, Eigen::Vector3d(0.001, 0.001, 0.001));
  EXPECT_TRUE(same(bounds_of(load_mesh(v.mesh_path, v.mesh_scale)), Bounds{{0, 0, 0}, {0.1, 0.05, 0.02}}));
  const ShapeSpec& c = model.links[0].collisions[0];
  EXPECT_TRUE(same(bounds_of(load_mesh(c.mesh_path, c.mesh_scale)), Bounds{{0, 0, 0}, {0.1, 0.1, 0.02}}));
}

TEST_F(MeshFiles, BadFileNamesIt) {
  const std::string path = write("bad.dae", "<COLLADA>not a scene");
  try {
    load_mesh(path);
    FAIL() << "loaded";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": cannot load mesh", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace hyperdog::sim
