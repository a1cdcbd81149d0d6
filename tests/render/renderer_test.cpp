// The renderer on known scenes: colours where the projection puts the parts, shadows darker
// than the lit floor, terrain colours, a mesh visual drawn as its primitive, and clear errors
// for bad input. The HyperDog from its URDF: tests/sim/app/robot_render_test.cpp.
#include <gtest/gtest.h>

#include <set>

#include "render/primitives.hpp"
#include "render/renderer.hpp"
#include "render_test_util.hpp"

namespace hyperdog::render {
namespace {

using test::primitives_robot;

// Small, quick images; HUD off so it cannot cover what a test looks at.
RenderOptions small_options(const std::string& camera = "follow") {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.camera = camera;
  o.hud = false;
  return o;
}

Eigen::Isometry3d at(double x, double y, double z) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(x, y, z);
  return t;
}

TEST(Renderer, PrimitivesAppearInTheirColoursWhereTheyProject) {
  // Top camera over box (red), cylinder (green), sphere (blue) floating at z = 0.3 m: the
  // pixel at each centre's projection is dominated by that colour; the floor between is grey.
  const RobotScene robot = primitives_robot();
  SceneStatic scene{robot, {make_ground()}};
  Renderer r(scene, small_options("top"));
  const Image& img = r.render(test::frame_at(robot, at(0, 0, 0.3)));
  const struct {
    double y_m;
    int channel;
  } parts[] = {{-0.2, 0}, {0.0, 1}, {0.2, 2}};
  for (const auto& part : parts) {
    const Projected p = r.project(Eigen::Vector3d(0, part.y_m, 0.35));  // top face
    ASSERT_TRUE(p.in_front);
    const uint8_t* px = img.pixel(static_cast<int>(p.px.x()), static_cast<int>(p.px.y()));
    for (int c = 0; c < 3; ++c) {
      if (c != part.channel) {
        EXPECT_GT(px[part.channel], 2 * px[c]) << "part at y " << part.y_m << " channel " << c;
      }
    }
  }
  // Floor 0.3 m off to the side (+x is up in the top view): no channel dominates.
  const Projected floor = r.project(Eigen::Vector3d(0.4, 0.1, 0));
  const uint8_t* f = img.pixel(static_cast<int>(floor.px.x()), static_cast<int>(floor.px.y()));
  EXPECT_LT(std::max({f[0], f[1], f[2]}) - std::min({f[0], f[1], f[2]}), 40);
}

TEST(Renderer, ShadowIsDarkerThanTheLitFloor) {
  // A box floating at 0.4 m: where its centre projects along the sun onto the floor, the
  // floor is much darker with shadows on than off; far from it, shadows change nothing.
  const RobotScene robot = primitives_robot();
  SceneStatic scene{robot, {make_ground()}};
  RenderOptions on = small_options("top"), off = on;
  off.shadows = false;
  const FrameState frame = test::frame_at(robot, at(0, 0, 0.4));
  Renderer r_on(scene, on), r_off(scene, off);
  const Image lit_img = r_on.render(frame);
  const Image ref_img = r_off.render(frame);
  const Eigen::Vector3d sun = Renderer::sun_direction();
  const Eigen::Vector3d centre(0, -0.2, 0.4);  // the red box
  const Eigen::Vector3d shadow = centre - sun * (centre.z() / sun.z());
  const Projected p = r_on.project(shadow);
  const int x = static_cast<int>(p.px.x()), y = static_cast<int>(p.px.y());
  const double shadowed = test::mean_luma(lit_img, x, y, 2), lit = test::mean_luma(ref_img, x, y, 2);
  EXPECT_LT(shadowed, 0.7 * lit) << "shadow " << shadowed << " vs lit floor " << lit;
  // A floor point on the sun side of the objects is unshadowed: same as without shadows.
  const Projected q = r_on.project(Eigen::Vector3d(0.3, -0.4, 0));
  const int qx = static_cast<int>(q.px.x()), qy = static_cast<int>(q.px.y());
  EXPECT_NEAR(test::mean_luma(lit_img, qx, qy, 2), test::mean_luma(ref_img, qx, qy, 2), 2.0);
}

TEST(Renderer, TerrainBoxesSlopesAndHeightfields) {
  // Top view over a box (step), a slope and a bumpy heightfield, the robot's links far away
  // (the camera still follows the base at the origin): each shows its own colour.
  const RobotScene robot = primitives_robot();
  std::vector<double> heights(8 * 8);
  for (int i = 0; i < 64; ++i) heights[i] = 0.02 * ((i * 7) % 5);
  SceneStatic scene{robot,
                    {make_ground(), make_box(at(0.35, 0, 0.05), Eigen::Vector3d(0.2, 0.2, 0.1)),
                     make_slope(Eigen::Vector3d(-0.5, -0.1, 0), 0.3, 0.3, 0.2),
                     make_heightfield(at(-0.1, 0.25, 0), 8, 8, 0.03, heights)}};
  Renderer r(scene, small_options("top"));
  FrameState f = test::frame_at(robot, at(100, 100, 0));
  f.base_pose = at(0, 0, 0);
  const Image& img = r.render(f);
  const Projected box = r.project(Eigen::Vector3d(0.35, 0, 0.1));
  const uint8_t* b = img.pixel(static_cast<int>(box.px.x()), static_cast<int>(box.px.y()));
  EXPECT_GT(b[0], b[2] + 15) << "box is tan";
  const Projected slope = r.project(Eigen::Vector3d(-0.35, -0.1, 0.05));
  const uint8_t* s = img.pixel(static_cast<int>(slope.px.x()), static_cast<int>(slope.px.y()));
  EXPECT_GT(s[0], s[2] + 15) << "slope is tan";
  const Projected hf = r.project(Eigen::Vector3d(0.0, 0.35, 0.02));
  const uint8_t* h = img.pixel(static_cast<int>(hf.px.x()), static_cast<int>(hf.px.y()));
  EXPECT_GT(h[1], h[2] + 10) << "heightfield is green";
}

TEST(Renderer, BadInputIsAClearError) {
  const RobotScene robot = primitives_robot();
  SceneStatic scene{robot, {make_ground()}};
  RenderOptions o = small_options();
  o.camera = "orbit";
  try {
    Renderer r(scene, o);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("camera"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Renderer(SceneStatic{}, small_options()), RenderError);
  // A heightfield with the wrong number of samples names the terrain item.
  SceneStatic bad{robot, {make_ground(), make_heightfield(at(0, 0, 0), 3, 3, 0.1, {0, 0})}};
  try {
    Renderer r(bad, small_options());
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("terrain item 1"), std::string::npos) << e.what();
  }
  // A frame that does not match the robot's link count.
  Renderer r(scene, small_options());
  FrameState f;
  EXPECT_THROW(r.render(f), RenderError);
}

TEST(Renderer, MeshVisualIsDrawnLikeItsPrimitive) {
  // Oracle: the box primitive's own triangles given as a mesh visual (shared by two visuals,
  // uploaded once) give the same pixels as the primitives themselves.
  const RobotScene prims = primitives_robot();
  RobotScene meshes = prims;
  meshes.meshes = {box_mesh(Eigen::Vector3d(0.1, 0.1, 0.1))};
  for (int i : {0, 1}) {
    meshes.visuals[i].kind = ShapeKind::kMesh;
    meshes.visuals[i].mesh = 0;
  }
  RobotScene boxes = prims;
  boxes.visuals[1].kind = ShapeKind::kBox;
  boxes.visuals[1].box_size_m = Eigen::Vector3d(0.1, 0.1, 0.1);
  const FrameState f = test::frame_at(prims, at(0, 0, 0.3));
  Renderer a(SceneStatic{meshes, {make_ground()}}, small_options("top"));
  Renderer b(SceneStatic{boxes, {make_ground()}}, small_options("top"));
  Renderer c(SceneStatic{prims, {make_ground()}}, small_options("top"));
  const uint64_t h_mesh = test::hash(a.render(f)), h_boxes = test::hash(b.render(f)), h_prims = test::hash(c.render(f));
  EXPECT_EQ(h_mesh, h_boxes);
  EXPECT_NE(h_boxes, h_prims);  // the cylinder is a box now: the oracle sees the difference
}

TEST(Renderer, BadRobotVisualsNameTheVisual) {
  auto error_of = [](const RobotScene& robot) -> std::string {
    try {
      Renderer r(SceneStatic{robot, {make_ground()}}, small_options());
    } catch (const RenderError& e) {
      return e.what();
    }
    return "no error";
  };
  RobotScene link = primitives_robot();
  link.visuals[2].link = 1;
  EXPECT_NE(error_of(link).find("robot visual 2: link 1"), std::string::npos) << error_of(link);
  RobotScene missing = primitives_robot();
  missing.visuals[1].kind = ShapeKind::kMesh;
  EXPECT_NE(error_of(missing).find("robot visual 1: mesh -1"), std::string::npos) << error_of(missing);
  RobotScene broken = primitives_robot();
  Mesh m = box_mesh(Eigen::Vector3d(0.1, 0.1, 0.1));
  m.indices.back() = static_cast<unsigned>(m.vertices.size());
  broken.meshes = {m};
  broken.visuals[0].kind = ShapeKind::kMesh;
  broken.visuals[0].mesh = 0;
  EXPECT_NE(error_of(broken).find("robot visual 0: mesh 0"), std::string::npos) << error_of(broken);
  EXPECT_EQ(error_of(primitives_robot()), "no error");
}

}  // namespace
}  // namespace hyperdog::render
