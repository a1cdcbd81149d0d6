// check_render and `hyperdog render-check` on a fixture quadruped whose visuals are meshes in
// every supported form (Collada in millimetres with nested nodes, Collada Y_UP in metres and in
// centimetres, STL in millimetres with <mesh scale>, OBJ in two parts) and whose collisions are
// boxes where the meshes should land: silhouettes and shadows agree, the shadow lies where the
// sun carries the collision box, and the same check fails on raw vertices (no scene graph).
#include "sim/app/render_check.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>

#include "render/renderer.hpp"
#include "sim/app/robot_scene.hpp"
#include "tests/common/run_command.hpp"
#include "tests/sim/model/mesh_fixtures.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;
using test::box_mesh;

constexpr char kInertia[] =
    R"(<inertial><mass value="0.5"/><inertia ixx="0.001" iyy="0.001" izz="0.001" ixy="0" ixz="0" iyz="0"/></inertial>)";

// The body: a 300 x 120 x 60 mm box centred on the base frame, stored as [0,120]x[0,300]x[0,60]
// mm and put in place by two nested nodes (a turn about z, two translations).
std::string body_dae() {
  return test::collada(box_mesh({0, 0, 0}, {120, 300, 60}), 0.001, "Z_UP",
                       R"(<node id="outer" name="outer"><translate>150 -60 0</translate><rotate>0 0 1 90</rotate>
        <node id="inner" name="inner"><translate>0 0 -30</translate><instance_geometry url="#box"/></node></node>)");
}

// One leg: 40 x 40 x 200 mm hanging down from its frame, in the given file form.
std::string leg_link(const std::string& name, const std::string& mesh) {
  return "<link name=\"" + name + "\">" + kInertia + "<visual><geometry>" + mesh +
         "</geometry></visual><collision><origin xyz=\"0 0 -0.1\"/><geometry><box size=\"0.04 0.04 0.2\"/></geometry>"
         "</collision></link>\n";
}
std::string leg_joint(const std::string& name, double x, double y) {
  return "<joint name=\"" + name + "_joint\" type=\"revolute\"><parent link=\"base\"/><child link=\"" + name +
         "\"/><origin xyz=\"" + std::to_string(x) + " " + std::to_string(y) +
         " -0.03\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"5\" velocity=\"5\"/></joint>\n";
}

// The fixture package: PKG/meshdog_description/{urdf/meshdog.urdf, meshes/...}; with
// `legs` false only the body (for the shadow's position).
std::string write_meshdog(const fs::path& root, bool legs = true) {
  const fs::path pkg = root / "meshdog_description";
  test::write_file(pkg / "meshes/body.dae", body_dae());
  // Y_UP in metres: the file's y is up, its z toward the viewer (-y here).
  test::write_file(pkg / "meshes/leg_yup.dae",
                   test::collada(box_mesh({-0.02, -0.2, -0.02}, {0.02, 0, 0.02}), 1.0, "Y_UP",
                                 R"(<node id="n" name="n"><instance_geometry url="#box"/></node>)"));
  // Y_UP in centimetres, the box stored off-centre and moved back by a nested node.
  test::write_file(pkg / "meshes/leg_cm.dae",
                   test::collada(box_mesh({8, -20, -2}, {12, 0, 2}), 0.01, "Y_UP",
                                 R"(<node id="a" name="a"><node id="b" name="b"><translate>-10 0 0</translate>
                                    <instance_geometry url="#box"/></node></node>)"));
  test::write_file(pkg / "meshes/leg_mm.stl", test::stl(box_mesh({-20, -20, -200}, {20, 20, 0})));
  test::write_file(pkg / "meshes/leg.obj", test::obj({box_mesh({-0.02, -0.02, -0.1}, {0.02, 0.02, 0}),
                                                      box_mesh({-0.02, -0.02, -0.2}, {0.02, 0.02, -0.1})}));
  std::string body = "<robot name=\"meshdog\">\n<link name=\"base\">" + std::string(kInertia) +
                     "<visual><geometry><mesh filename=\"package://meshdog_description/meshes/body.dae\"/></geometry>"
                     "</visual><collision><geometry><box size=\"0.3 0.12 0.06\"/></geometry></collision></link>\n";
  if (legs) {
    const std::string uri = "package://meshdog_description/meshes/";
    body += leg_link("fr", "<mesh filename=\"" + uri + "leg_yup.dae\"/>") + leg_joint("fr", 0.1, -0.08);
    body += leg_link("fl", "<mesh filename=\"" + uri + "leg.obj\"/>") + leg_joint("fl", 0.1, 0.08);
    body += leg_link("br", "<mesh filename=\"" + uri + "leg_mm.stl\" scale=\"0.001 0.001 0.001\"/>") +
            leg_joint("br", -0.1, -0.08);
    body += leg_link("bl", "<mesh filename=\"" + uri + "leg_cm.dae\"/>") + leg_joint("bl", -0.1, 0.08);
  }
  return test::write_file(pkg / "urdf/meshdog.urdf", body + "</robot>\n");
}

class RenderCheckTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::fresh_dir("render_check"); }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(RenderCheckTest, MeshVisualsLandOnTheirCollisionBoxes) {
  const ModelSpec model = load_urdf(write_meshdog(dir_));
  const RenderCheck check = check_render(model);
  std::fputs(format_render_check(check, {}).c_str(), stdout);
  EXPECT_TRUE(check.pass);
  ASSERT_EQ(check.views.size(), 10u);  // five links, side and top
  for (const LinkSilhouettes& v : check.views) {
    EXPECT_GT(v.iou, 0.9) << v.link << " " << v.camera;
    EXPECT_LT(v.offset_px, 1.5) << v.link << " " << v.camera;
    EXPECT_GT(v.visual_px, 50) << v.link << " " << v.camera;
  }
  EXPECT_GT(check.shadow_iou, 0.9);
  EXPECT_GT(check.collision_shadow_px, 200);
  EXPECT_TRUE(check.skipped.empty());
}

// Raw vertices, as a loader ignoring the scene graph reads them: millimetres as metres, Y_UP
// lying down, the nested translation lost. The check catches every one of them.
TEST_F(RenderCheckTest, FailsOnRawVertices) {
  const ModelSpec model = load_urdf(write_meshdog(dir_));
  RenderCheckOptions o;
  o.mesh_frame = MeshFrame::kRawVertices;
  const RenderCheck check = check_render(model, o);
  std::fputs(format_render_check(check, o).c_str(), stdout);
  EXPECT_FALSE(check.pass);
  EXPECT_FALSE(check.shadow_pass);
  for (const LinkSilhouettes& v : check.views) {
    // The OBJ and the STL (its unit is the URDF's scale) have no scene graph to lose.
    const bool unaffected = v.link == "fl" || v.link == "br";
    if (unaffected) {
      EXPECT_TRUE(v.pass) << v.link << " " << v.camera;
    } else {
      EXPECT_FALSE(v.pass) << v.link << " " << v.camera << " IoU " << v.iou;
    }
  }
}

// The shadow lies where the sun carries the collision box onto the ground: a box's parallel
// projection is symmetric about its centre's, and the top camera maps the ground plane
// affinely, so the shadow's centroid is the pixel of the centre's projection.
TEST_F(RenderCheckTest, ShadowSitsUnderTheCollisionBox) {
  const ModelSpec model = load_urdf(write_meshdog(dir_, /*legs=*/false));
  RenderCheckOptions o;
  o.base_height_m = 0.3;
  const RenderCheck check = check_render(model, o);
  ASSERT_TRUE(check.pass) << format_render_check(check, o);
  const Eigen::Vector3d sun = render::Renderer::sun_direction();
  const Eigen::Vector3d centre = check.base_pose.translation();
  const Eigen::Vector3d on_ground = centre - sun * (centre.z() / sun.z());
  render::RenderOptions ro;
  ro.width = o.width_px;
  ro.height = o.height_px;
  ro.camera = "top";
  ro.hud = false;
  render::Renderer r({robot_scene(model), {}}, ro);
  render::FrameState f;
  f.base_pose = check.base_pose;
  f.link_poses = {check.base_pose};
  r.render(f);
  const Eigen::Vector2d want = r.project(on_ground).px;
  EXPECT_LT((check.collision_shadow_centroid_px - want).norm(), 1.5)
      << check.collision_shadow_centroid_px.transpose() << " want " << want.transpose();
  EXPECT_LT((check.visual_shadow_centroid_px - want).norm(), 1.5)
      << check.visual_shadow_centroid_px.transpose() << " want " << want.transpose();
  // Raw vertices: the body's shadow is elsewhere.
  o.mesh_frame = MeshFrame::kRawVertices;
  const RenderCheck raw = check_render(model, o);
  EXPECT_FALSE(raw.shadow_pass);
  EXPECT_GT((raw.visual_shadow_centroid_px - want).norm(), 10.0);
}

using Result = hyperdog::test::CommandResult;

Result run(const std::string& args) {
  return hyperdog::test::run_command(std::string(HYPERDOG_BIN) + " " + args);
}

TEST_F(RenderCheckTest, CommandExitCodes) {
  const std::string urdf = write_meshdog(dir_);
  const Result ok = run("render-check " + urdf + " --out " + (dir_ / "views").string());
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_NE(ok.output.find("PASS: 0 of 10 views below IoU 0.50"), std::string::npos) << ok.output;
  EXPECT_TRUE(fs::is_regular_file(dir_ / "views" / "base.top.png"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "views" / "shadow.top.png"));
  const Result raw = run("render-check " + urdf + " --raw-mesh-vertices");
  EXPECT_EQ(raw.code, 1) << raw.output;
  EXPECT_NE(raw.output.find("FAIL"), std::string::npos) << raw.output;
  // A mesh that is not there: exit 2, the file, the line and every path tried.
  fs::remove(dir_ / "meshdog_description/meshes/leg.obj");
  for (const std::string cmd : {"render-check ", "model-info "}) {
    const Result missing = run(cmd + urdf);
    EXPECT_EQ(missing.code, 2) << missing.output;
    EXPECT_NE(missing.output.find("error: " + urdf +
                                  ":5: link 'fl' visual: mesh file "
                                  "'package://meshdog_description/meshes/leg.obj' not found; tried, in order: " +
                                  (dir_ / "meshdog_description/meshes/leg.obj").string() +
                                  " (folder above the URDF named 'meshdog_description'), "),
              std::string::npos)
        << missing.output;
  }
}

}  // namespace
}  // namespace hyperdog::sim
