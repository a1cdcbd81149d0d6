// The adapter from a ModelSpec's visuals to render::RobotScene: every visual with its link,
// origin, shape and colour; each mesh file loaded once per file and scale, its triangles as
// load_mesh gives them; a mesh that does not load names the link and the file.
#include "sim/app/robot_scene.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>

#include "render/options.hpp"
#include "sim/model/mesh.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

constexpr char kPrimitivesUrdf[] = R"(<robot name="primitives">
  <material name="red"><color rgba="0.9 0.1 0.1 1"/></material>
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 -0.2 0"/><geometry><box size="0.1 0.2 0.3"/></geometry><material name="red"/></visual>
  </link>
  <link name="arm">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.1" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.05" length="0.4"/></geometry></visual>
    <visual><geometry><sphere radius="0.07"/></geometry></visual>
  </link>
  <joint name="j" type="revolute"><parent link="base"/><child link="arm"/><origin xyz="0 0 0.5"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";

TEST(RobotScene, EveryVisualWithItsLinkOriginShapeAndColour) {
  const ModelSpec model = parse_urdf(kPrimitivesUrdf, "primitives.urdf");
  const render::RobotScene scene = robot_scene(model);
  EXPECT_EQ(scene.name, "primitives");
  EXPECT_EQ(scene.link_count, 2);
  EXPECT_TRUE(scene.meshes.empty());
  ASSERT_EQ(scene.visuals.size(), 3u);
  const render::RobotVisual& box = scene.visuals[0];
  EXPECT_EQ(box.link, 0);
  EXPECT_EQ(box.kind, render::ShapeKind::kBox);
  EXPECT_EQ(box.box_size_m, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(box.origin.translation(), Eigen::Vector3d(0, -0.2, 0));
  EXPECT_EQ(box.rgba, model.links[0].visuals[0].rgba);
  EXPECT_TRUE(box.rgba.isApprox(Eigen::Vector4d(0.9, 0.1, 0.1, 1), 1e-6)) << box.rgba.transpose();
  const render::RobotVisual& cyl = scene.visuals[1];
  const int arm = model.find_link("arm");
  EXPECT_EQ(cyl.link, arm);
  EXPECT_EQ(cyl.kind, render::ShapeKind::kCylinder);
  EXPECT_EQ(cyl.radius_m, 0.05);
  EXPECT_EQ(cyl.length_m, 0.4);
  EXPECT_TRUE(cyl.origin.isApprox(model.links[arm].visuals[0].shape.origin, 0.0));
  EXPECT_EQ(cyl.rgba, model.links[arm].visuals[0].rgba);  // the parser's default colour
  EXPECT_EQ(scene.visuals[2].kind, render::ShapeKind::kSphere);
  EXPECT_EQ(scene.visuals[2].radius_m, 0.07);
  EXPECT_EQ(scene.visuals[2].link, arm);
}

TEST(RobotScene, HyperDogMeshesAreLoadedOncePerFileAndScale) {
  const ModelSpec model = load_urdf(HYPERDOG_MODEL);
  const render::RobotScene scene = robot_scene(model);
  EXPECT_EQ(scene.link_count, static_cast<int>(model.links.size()));
  // Visuals in link then document order; mesh visuals point at one mesh per (file, scale).
  std::set<std::pair<std::string, std::string>> files;
  size_t k = 0;
  for (size_t link = 0; link < model.links.size(); ++link) {
    for (const VisualSpec& v : model.links[link].visuals) {
      ASSERT_LT(k, scene.visuals.size());
      const render::RobotVisual& r = scene.visuals[k++];
      EXPECT_EQ(r.link, static_cast<int>(link));
      if (v.shape.type != ShapeType::kMesh) continue;
      ASSERT_EQ(r.kind, render::ShapeKind::kMesh);
      ASSERT_GE(r.mesh, 0);
      ASSERT_LT(r.mesh, static_cast<int>(scene.meshes.size()));
      const Eigen::Vector3d& s = v.shape.mesh_scale;
      files.insert(
          {v.shape.mesh_path, std::to_string(s.x()) + "," + std::to_string(s.y()) + "," + std::to_string(s.z())});
      // The triangles exactly as load_mesh gives them (same vertex order).
      const TriangleMesh ref = load_mesh(v.shape.mesh_path, s);
      const render::Mesh& m = scene.meshes[r.mesh];
      EXPECT_EQ(m.vertices, ref.vertices) << v.shape.mesh_path;
      EXPECT_EQ(m.normals, ref.normals) << v.shape.mesh_path;
      EXPECT_EQ(m.indices, ref.indices) << v.shape.mesh_path;
    }
  }
  EXPECT_EQ(k, scene.visuals.size());
  EXPECT_FALSE(files.empty());
  EXPECT_EQ(scene.meshes.size(), files.size());
}

TEST(RobotScene, MeshThatDoesNotLoadNamesLinkAndFile) {
  const fs::path dir = fs::temp_directory_path() / ("hyperdog_robot_scene_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path bad = dir / "bad.obj";
  std::ofstream(bad) << "this is not a mesh\n";
  const std::string urdf = R"(<robot name="r"><link name="shell">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><geometry><mesh filename="bad.obj"/></geometry></visual></link></robot>)";
  const ModelSpec model = parse_urdf(urdf, (dir / "r.urdf").string());
  try {
    robot_scene(model);
    FAIL() << "no error";
  } catch (const render::RenderError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("loading a visual mesh of link shell: ", 0), 0u) << what;
    EXPECT_NE(what.find("bad.obj"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hyperdog::sim
