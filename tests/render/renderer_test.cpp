// The renderer on known scenes: colours where the projection puts the parts, shadows darker
// than the lit floor, images that are neither blank nor uniform, identical frames on
// identical input, and clear errors for bad input.
#include <gtest/gtest.h>

#include <set>

#include "render/renderer.hpp"
#include "render/tools/stand_pose.hpp"
#include "render_test_util.hpp"

namespace hyperdog::render {
namespace {

using test::hyperdog_model;
using test::primitives_model;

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
  const sim::ModelSpec& model = primitives_model();
  SceneStatic scene{&model, {make_ground()}};
  Renderer r(scene, small_options("top"));
  const Image& img = r.render(test::frame_at(model, at(0, 0, 0.3)));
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

TEST(Renderer, HyperDogLinksAreWhereTheirProjectionSays) {
  // Oracle: the same view with the robot 50 m away. At the projection of the body and of
  // each paw the image changes (and the paws are their blue); at the sky it does not.
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{&model, {make_ground()}};
  RenderOptions o = small_options("side");
  Renderer with(scene, o);
  const FrameState stand = tools::stand_frame(model);
  const Image img = with.render(stand);
  FrameState away = stand;
  for (Eigen::Isometry3d& p : away.link_poses) p.translation() += Eigen::Vector3d(0, 50, 0);
  Renderer without(scene, o);
  // The second renderer must use the same camera: keep the base pose of `stand`.
  const Image empty = without.render(away);
  int checked = 0;
  for (size_t i = 0; i < model.links.size(); ++i) {
    const std::string& name = model.links[i].name;
    const bool paw = name.find("_paw") != std::string::npos;
    if (i != 0 && !paw) continue;
    const Projected p = with.project(stand.link_poses[i].translation());
    const int x = static_cast<int>(p.px.x()), y = static_cast<int>(p.px.y());
    ASSERT_TRUE(p.in_front && x >= 0 && x < o.width && y >= 0 && y < o.height) << name;
    int diff = 0;
    for (int c = 0; c < 3; ++c) diff += std::abs(img.pixel(x, y)[c] - empty.pixel(x, y)[c]);
    EXPECT_GT(diff, 60) << name;
    if (paw) {
      EXPECT_GT(img.pixel(x, y)[2], img.pixel(x, y)[0] + 30) << name;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  EXPECT_EQ(test::luma(img.pixel(o.width / 2, 2)), test::luma(empty.pixel(o.width / 2, 2)));
}

TEST(Renderer, ShadowIsDarkerThanTheLitFloor) {
  // A box floating at 0.4 m: where its centre projects along the sun onto the floor, the
  // floor is much darker with shadows on than off; far from it, shadows change nothing.
  const sim::ModelSpec& model = primitives_model();
  SceneStatic scene{&model, {make_ground()}};
  RenderOptions on = small_options("top"), off = on;
  off.shadows = false;
  const FrameState frame = test::frame_at(model, at(0, 0, 0.4));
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

TEST(Renderer, ImageIsNeitherBlankNorUniform) {
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{&model, {make_ground()}};
  RenderOptions o = small_options();
  o.hud = true;
  Renderer r(scene, o);
  const Image& img = r.render(tools::stand_frame(model));
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  ASSERT_EQ(img.rgb.size(), 320u * 240u * 3u);
  // Many distinct colours, a spread of luma, a bluish sky at the top centre.
  std::set<uint32_t> colours;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < img.width * img.height; ++i) {
    const uint8_t* p = &img.rgb[i * 3];
    colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    const double l = test::luma(p);
    sum += l;
    sum2 += l * l;
  }
  const double n = img.width * img.height, mean = sum / n;
  EXPECT_GT(colours.size(), 500u);
  EXPECT_GT(std::sqrt(sum2 / n - mean * mean), 20.0);
  const uint8_t* sky = img.pixel(img.width / 2, 2);
  EXPECT_GT(sky[2], sky[0]);
}

TEST(Renderer, SameInputGivesIdenticalFrames) {
  // Two renderers (fresh state each) over the same trotting sequence: bit-identical images;
  // the first frame again at the end matches too (no state carried from frame to frame).
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{&model, {make_ground(), make_box(at(0.6, 0, 0.05), Eigen::Vector3d(0.2, 0.6, 0.1))}};
  RenderOptions o = small_options("fixed");
  o.hud = true;
  std::vector<uint64_t> first, second;
  for (std::vector<uint64_t>* hashes : {&first, &second}) {
    Renderer r(scene, o);
    for (int k = 0; k < 4; ++k) {
      FrameState f = tools::trot_frame(model, k / 30.0);
      hashes->push_back(test::hash(r.render(f)));
    }
    hashes->push_back(test::hash(r.render(tools::trot_frame(model, 0.0))));
  }
  EXPECT_EQ(first, second);
  EXPECT_EQ(first.front(), first.back());
  EXPECT_NE(first[0], first[1]);  // the robot moves
}

TEST(Renderer, CameraModesFrameTheRobot) {
  // Every mode keeps the base in the image (follow, side and top near the centre), and the
  // modes give different pictures.
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{&model, {make_ground()}};
  const FrameState f = tools::stand_frame(model, 0.5);
  std::set<uint64_t> hashes;
  for (const char* mode : {"follow", "fixed", "side", "top"}) {
    Renderer r(scene, small_options(mode));
    hashes.insert(test::hash(r.render(f)));
    const Projected p = r.project(f.base_pose.translation());
    EXPECT_TRUE(p.in_front) << mode;
    EXPECT_GE(p.px.x(), 0) << mode;
    EXPECT_LT(p.px.x(), 320) << mode;
    EXPECT_GE(p.px.y(), 0) << mode;
    EXPECT_LT(p.px.y(), 240) << mode;
    if (std::string(mode) != "fixed") {
      EXPECT_LT((p.px - Eigen::Vector2d(160, 120)).norm(), 2.0) << mode;
    }
  }
  EXPECT_EQ(hashes.size(), 4u);
}

TEST(Renderer, TerrainBoxesSlopesAndHeightfields) {
  // Top view over a box (step), a slope and a bumpy heightfield, the model's links far away
  // (the camera still follows the base at the origin): each shows its own colour.
  const sim::ModelSpec& model = primitives_model();
  std::vector<double> heights(8 * 8);
  for (int i = 0; i < 64; ++i) heights[i] = 0.02 * ((i * 7) % 5);
  SceneStatic scene{&model,
                    {make_ground(), make_box(at(0.35, 0, 0.05), Eigen::Vector3d(0.2, 0.2, 0.1)),
                     make_slope(Eigen::Vector3d(-0.5, -0.1, 0), 0.3, 0.3, 0.2),
                     make_heightfield(at(-0.1, 0.25, 0), 8, 8, 0.03, heights)}};
  Renderer r(scene, small_options("top"));
  FrameState f = test::frame_at(model, at(100, 100, 0));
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

TEST(Renderer, MultisamplingAndNoAntialiasingAlsoWork) {
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{&model, {make_ground()}};
  const FrameState f = tools::stand_frame(model);
  RenderOptions msaa = small_options(), none = small_options();
  msaa.antialias = "msaa";
  none.samples = 0;
  Renderer a(scene, msaa), b(scene, none);
  const Image& ia = a.render(f);
  const Image& ib = b.render(f);
  // Same scene, same camera: close overall, different at the edges.
  double diff = 0;
  for (size_t i = 0; i < ia.rgb.size(); ++i) diff += std::abs(ia.rgb[i] - ib.rgb[i]);
  EXPECT_GT(diff, 0);
  EXPECT_LT(diff / ia.rgb.size(), 3.0);
}

TEST(Renderer, BadInputIsAClearError) {
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{&model, {make_ground()}};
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
  SceneStatic bad{&model, {make_ground(), make_heightfield(at(0, 0, 0), 3, 3, 0.1, {0, 0})}};
  try {
    Renderer r(bad, small_options());
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("terrain item 1"), std::string::npos) << e.what();
  }
  // A frame that does not match the model.
  Renderer r(scene, small_options());
  FrameState f;
  EXPECT_THROW(r.render(f), RenderError);
}

}  // namespace
}  // namespace hyperdog::render
