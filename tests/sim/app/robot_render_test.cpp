// The HyperDog from its URDF through the adapter (sim/app/robot_scene) into the renderer:
// its body and paws where the projection says, images neither blank nor uniform, identical
// frames on identical input, every camera mode framing it, MSAA and no-AA paths.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include "render/renderer.hpp"
#include "sim/app/robot_scene.hpp"
#include "sim/app/tools/stand_pose.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::render {
namespace {

/// The bundled model, loaded once.
const sim::ModelSpec& hyperdog_model() {
  static const sim::ModelSpec model = sim::load_urdf(HYPERDOG_MODEL);
  return model;
}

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

double luma(const uint8_t* p) {
  return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
}

// FNV-1a over the pixels.
uint64_t hash(const Image& img) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : img.rgb) h = (h ^ b) * 1099511628211ull;
  return h;
}

TEST(HyperDogRender, HyperDogLinksAreWhereTheirProjectionSays) {
  // Oracle: the same view with the robot 50 m away. At the projection of the body and of
  // each paw the image changes (and the paws are their blue); at the sky it does not.
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{sim::robot_scene(model), {make_ground()}};
  RenderOptions o = small_options("side");
  Renderer with(scene, o);
  const FrameState stand = sim::tools::stand_frame(model);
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
  EXPECT_EQ(luma(img.pixel(o.width / 2, 2)), luma(empty.pixel(o.width / 2, 2)));
}

TEST(HyperDogRender, ImageIsNeitherBlankNorUniform) {
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{sim::robot_scene(model), {make_ground()}};
  RenderOptions o = small_options();
  o.hud = true;
  Renderer r(scene, o);
  const Image& img = r.render(sim::tools::stand_frame(model));
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  ASSERT_EQ(img.rgb.size(), 320u * 240u * 3u);
  // Many distinct colours, a spread of luma, a bluish sky at the top centre.
  std::set<uint32_t> colours;
  double sum = 0, sum2 = 0;
  for (int i = 0; i < img.width * img.height; ++i) {
    const uint8_t* p = &img.rgb[i * 3];
    colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    const double l = luma(p);
    sum += l;
    sum2 += l * l;
  }
  const double n = img.width * img.height, mean = sum / n;
  EXPECT_GT(colours.size(), 500u);
  EXPECT_GT(std::sqrt(sum2 / n - mean * mean), 20.0);
  const uint8_t* sky = img.pixel(img.width / 2, 2);
  EXPECT_GT(sky[2], sky[0]);
}

TEST(HyperDogRender, SameInputGivesIdenticalFrames) {
  // Two renderers (fresh state each) over the same trotting sequence: bit-identical images;
  // the first frame again at the end matches too (no state carried from frame to frame).
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{sim::robot_scene(model),
                    {make_ground(), make_box(at(0.6, 0, 0.05), Eigen::Vector3d(0.2, 0.6, 0.1))}};
  RenderOptions o = small_options("fixed");
  o.hud = true;
  std::vector<uint64_t> first, second;
  for (std::vector<uint64_t>* hashes : {&first, &second}) {
    Renderer r(scene, o);
    for (int k = 0; k < 4; ++k) {
      FrameState f = sim::tools::trot_frame(model, k / 30.0);
      hashes->push_back(hash(r.render(f)));
    }
    hashes->push_back(hash(r.render(sim::tools::trot_frame(model, 0.0))));
  }
  EXPECT_EQ(first, second);
  EXPECT_EQ(first.front(), first.back());
  EXPECT_NE(first[0], first[1]);  // the robot moves
}

TEST(HyperDogRender, CameraModesFrameTheRobot) {
  // Every mode keeps the base in the image (follow, side and top near the centre), and the
  // modes give different pictures.
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{sim::robot_scene(model), {make_ground()}};
  const FrameState f = sim::tools::stand_frame(model, 0.5);
  std::set<uint64_t> hashes;
  for (const char* mode : {"follow", "fixed", "side", "top"}) {
    Renderer r(scene, small_options(mode));
    hashes.insert(hash(r.render(f)));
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

TEST(HyperDogRender, MultisamplingAndNoAntialiasingAlsoWork) {
  const sim::ModelSpec& model = hyperdog_model();
  SceneStatic scene{sim::robot_scene(model), {make_ground()}};
  const FrameState f = sim::tools::stand_frame(model);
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

}  // namespace
}  // namespace hyperdog::render
