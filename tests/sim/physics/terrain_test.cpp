// Terrain in the World against independent oracles: Bullet's own ray casts for the analytic
// heights, bodies at rest for the collision geometry, Coulomb's law on an incline for friction.

#include "sim/terrain/terrain.hpp"

#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>

#include "sim/physics/world.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kG = 9.81;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
// rough_grid({2 x 1 m, cell 0.05, amplitude 0.02, wavelength 0.3, seed 3}): samples 0 and 437.
constexpr double kRoughGolden[2] = {0.014117715076030138, 0.023595988904268041};

ModelSpec ball(double radius_m, double mass_kg = 0.1) {
  const double i = 0.4 * mass_kg * radius_m * radius_m;
  return parse_urdf("<robot name=\"ball\"><link name=\"b\"><inertial><mass value=\"" + std::to_string(mass_kg) +
                        "\"/><inertia ixx=\"" + std::to_string(i) + "\" iyy=\"" + std::to_string(i) + "\" izz=\"" +
                        std::to_string(i) + "\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial><collision><geometry>" +
                        "<sphere radius=\"" + std::to_string(radius_m) + "\"/></geometry></collision></link></robot>",
                    "ball.urdf");
}

// A 1 kg cube of edge 0.1 m.
ModelSpec cube() {
  return parse_urdf(R"(<robot name="cube"><link name="b"><inertial><mass value="1"/>
      <inertia ixx="0.00166667" iyy="0.00166667" izz="0.00166667" ixy="0" ixz="0" iyz="0"/></inertial>
      <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link></robot>)",
                    "cube.urdf");
}

Eigen::Isometry3d at(const Eigen::Vector3d& p, const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = p;
  return t;
}

// Height of the first static surface a vertical ray from above hits; -inf on a miss.
double ray_height(World& w, double x, double y) {
  const btVector3 from(x, y, 10.0), to(x, y, -10.0);
  btCollisionWorld::ClosestRayResultCallback hit(from, to);
  w.bullet().rayTest(from, to, hit);
  return hit.hasHit() ? hit.m_hitPointWorld.z() : -kInf;
}

// A bowl of saddle cells: the diagonal Bullet splits each cell along decides the surface.
TerrainGrid saddle_grid() {
  TerrainGrid g;
  g.surface = "bumps";
  g.origin_m = Eigen::Vector3d(-0.6, 0.3, 0.01);
  g.rows = 5;
  g.cols = 7;
  g.cell_m = 0.1;
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c)
      g.heights_m.push_back(0.03 * ((r + c) % 2) + 0.002 * (c - 3) * (c - 3) + 0.003 * (r - 2) * (r - 2) + 0.001 * c);
  return g;
}

TerrainSpec mixed_terrain() {
  TerrainSpec t;
  SlopeSpec up;
  up.surface = "ramp";
  up.angle_rad = 10 * kDeg;
  up.start_x_m = 0.5;
  up.length_m = 0.8;
  up.width_m = 0.6;
  up.plateau_m = 0.4;
  for (TerrainBox& b : slope_boxes(up)) t.boxes.push_back(b);
  StepsSpec down;
  down.rise_m = 0.05;
  down.run_m = 0.25;
  down.count = 3;
  down.start_x_m = 0.5;
  down.center_y_m = -1.0;
  down.width_m = 0.6;
  down.top_m = 0.3;
  down.down = true;
  for (TerrainBox& b : steps_boxes(down)) t.boxes.push_back(b);
  TerrainBox curb;
  curb.surface = "curb";
  curb.size_m = Eigen::Vector3d(0.3, 0.2, 0.08);
  curb.pose = at(Eigen::Vector3d(-1.0, -1.0, 0.02),
                 (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()))
                     .toRotationMatrix());
  t.boxes.push_back(curb);
  t.grids.push_back(saddle_grid());
  RoughSpec rough;
  rough.origin_m = Eigen::Vector3d(1.0, 1.0, 0.0);
  rough.size_x_m = 1.0;
  rough.size_y_m = 0.6;
  rough.cell_m = 0.05;
  rough.amplitude_m = 0.03;
  rough.seed = 7;
  t.grids.push_back(rough_grid(rough));
  return t;
}

TEST(Terrain, HeightMatchesBulletRayCasts) {
  for (bool ground : {true, false}) {
    World w;
    TerrainSpec t = mixed_terrain();
    t.ground_plane = ground;
    w.add_terrain(t);
    // A deterministic scatter of points over all pieces and the bare ground between them.
    uint64_t state = 12345;
    int on_pieces = 0;
    for (int k = 0; k < 4000; ++k) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const double x = -1.6 + 3.8 * static_cast<double>(state >> 40) / (1ull << 24);
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const double y = -1.6 + 3.4 * static_cast<double>(state >> 40) / (1ull << 24);
      const double h = w.terrain_height(x, y), ray = ray_height(w, x, y);
      if (std::isinf(ray)) {
        EXPECT_EQ(h, -kInf) << x << ", " << y;
      } else {
        ASSERT_NEAR(h, ray, 1e-6) << x << ", " << y;
      }
      on_pieces += h > 1e-9;
    }
    EXPECT_GT(on_pieces, 400);
  }
}

TEST(Terrain, GeneratorsGiveTheAnalyticTops) {
  const double a = 10 * kDeg;
  SlopeSpec s;
  s.angle_rad = a;
  s.start_x_m = 0.4;
  s.length_m = 1.5;
  s.width_m = 1.2;
  s.plateau_m = 1.0;
  const double top = 1.5 * std::tan(a);
  const auto up = slope_boxes(s);
  ASSERT_EQ(up.size(), 2u);
  auto height = [](const std::vector<TerrainBox>& boxes, double x, double y) {
    double h = -kInf;
    for (const TerrainBox& b : boxes) h = std::max(h, box_top_height(b, x, y));
    return h;
  };
  EXPECT_NEAR(height(up, 0.4 + 0.7, 0.5), 0.7 * std::tan(a), 1e-12);
  EXPECT_NEAR(height(up, 2.4, -0.5), top, 1e-12);
  EXPECT_EQ(height(up, 2.4, 0.61), -kInf);  // beyond the width
  EXPECT_EQ(height(up, 3.0, 0.0), -kInf);   // beyond the plateau
  s.down = true;
  const auto down = slope_boxes(s);
  EXPECT_NEAR(height(down, -0.3, 0.0), top, 1e-12);
  EXPECT_NEAR(height(down, 0.4 + 0.5, 0.0), top - 0.5 * std::tan(a), 1e-12);
  EXPECT_EQ(height(down, -0.7, 0.0), -kInf);

  StepsSpec st;
  st.rise_m = 0.04;
  st.run_m = 0.3;
  st.count = 3;
  st.start_x_m = 0.4;
  st.top_m = 1.0;
  const auto stairs = steps_boxes(st);
  ASSERT_EQ(stairs.size(), 3u);
  EXPECT_NEAR(height(stairs, 0.55, 0), 0.04, 1e-12);
  EXPECT_NEAR(height(stairs, 0.85, 0), 0.08, 1e-12);
  EXPECT_NEAR(height(stairs, 1.95, 0), 0.12, 1e-12);
  EXPECT_EQ(height(stairs, 2.05, 0), -kInf);
  st.down = true;
  const auto descent = steps_boxes(st);
  EXPECT_NEAR(height(descent, -0.5, 0), 0.12, 1e-12);
  EXPECT_NEAR(height(descent, 0.55, 0), 0.08, 1e-12);
  EXPECT_NEAR(height(descent, 0.85, 0), 0.04, 1e-12);
  EXPECT_EQ(height(descent, 1.05, 0), -kInf);
  st.count = 1;
  st.down = false;
  const auto single = steps_boxes(st);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_NEAR(height(single, 1.3, 0), 0.04, 1e-12);
  EXPECT_EQ(height(single, 1.5, 0), -kInf);
}

// Settles each body; `damp` adds a linear drag at its centre (spheres roll into dips).
void settle(World& w, std::vector<Robot*> bodies, double seconds, double damp_Nspm = 0.0) {
  const int n = static_cast<int>(std::lround(seconds / w.params().timestep_s));
  for (int k = 0; k < n; ++k) {
    for (Robot* r : bodies)
      if (damp_Nspm > 0.0) r->add_link_force(-1, -damp_Nspm * r->base_linear_velocity(), r->base_pose().translation());
    w.step();
  }
}

TEST(Terrain, BodiesRestOnStepsAndBoxesAtTheAnalyticTop) {
  World w;
  TerrainSpec t;
  StepsSpec st;
  st.rise_m = 0.04;
  st.run_m = 0.3;
  st.count = 3;
  st.top_m = 0.5;
  for (TerrainBox& b : steps_boxes(st)) t.boxes.push_back(b);
  TerrainBox obstacle;
  obstacle.size_m = Eigen::Vector3d(0.4, 0.3, 0.07);
  obstacle.pose =
      at(Eigen::Vector3d(0.0, 1.0, 0.035), Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  t.boxes.push_back(obstacle);
  w.add_terrain(t);
  const double r = 0.02;
  const std::vector<Eigen::Vector2d> spots = {{0.15, 0.0}, {0.45, 0.1}, {0.9, -0.2}, {0.0, 1.0}};
  const std::vector<double> tops = {0.04, 0.08, 0.12, 0.07};
  std::vector<Robot*> balls;
  for (size_t i = 0; i < spots.size(); ++i) {
    RobotOptions o;
    o.base_pose = at(Eigen::Vector3d(spots[i].x(), spots[i].y(), tops[i] + r + 0.005));
    balls.push_back(&w.add_robot(ball(r), o));
  }
  RobotOptions o;
  o.base_pose = at(Eigen::Vector3d(0.05, 1.0, 0.07 + 0.05 + 0.003), obstacle.pose.linear());
  Robot& box = w.add_robot(cube(), o);
  settle(w, {balls.begin(), balls.end()}, 0.6);
  for (size_t i = 0; i < spots.size(); ++i) {
    const Eigen::Vector3d p = balls[i]->base_pose().translation();
    EXPECT_NEAR(w.terrain_height(spots[i].x(), spots[i].y()), tops[i], 1e-12);
    EXPECT_NEAR(p.z() - r, tops[i], 2e-4) << i;
    EXPECT_NEAR((p.head<2>() - spots[i]).norm(), 0.0, 1e-4) << i;
  }
  EXPECT_NEAR(box.base_pose().translation().z() - 0.05, 0.07, 2e-4);
}

// The distance from a point to the surface z = terrain_height(x, y), sampled around it.
double distance_to_surface(const World& w, const Eigen::Vector3d& p, double reach_m) {
  double best = kInf;
  const double step = 2.5e-4;
  for (double dx = -reach_m; dx <= reach_m; dx += step)
    for (double dy = -reach_m; dy <= reach_m; dy += step) {
      const double h = w.terrain_height(p.x() + dx, p.y() + dy);
      best = std::min(best, (Eigen::Vector3d(p.x() + dx, p.y() + dy, h) - p).norm());
    }
  return best;
}

TEST(Terrain, SpheresComeToRestOnTheSurfaceTerrainHeightDescribes) {
  World w;
  TerrainSpec t;
  t.ground_plane = false;
  t.grids.push_back(saddle_grid());
  RoughSpec rough;
  rough.origin_m = Eigen::Vector3d(1.0, 1.0, -0.02);
  rough.size_x_m = 1.0;
  rough.size_y_m = 0.6;
  rough.cell_m = 0.04;
  rough.amplitude_m = 0.04;
  rough.wavelength_m = 0.25;
  rough.seed = 3;
  t.grids.push_back(rough_grid(rough));
  w.add_terrain(t);
  const double r = 0.015;
  const std::vector<Eigen::Vector2d> spots = {{-0.43, 0.52}, {-0.21, 0.44}, {-0.05, 0.61},
                                              {1.23, 1.17},  {1.51, 1.32},  {1.77, 1.41}};
  // Each dropped over a dip (downhill from its spot on a 2 mm lattice), where it can rest.
  std::vector<Robot*> balls;
  for (Eigen::Vector2d s : spots) {
    for (bool moved = true; moved;) {
      moved = false;
      Eigen::Vector2d best = s;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy) {
          const Eigen::Vector2d n = s + 0.002 * Eigen::Vector2d(dx, dy);
          if (w.terrain_height(n.x(), n.y()) < w.terrain_height(best.x(), best.y())) best = n;
        }
      moved = best != s;
      s = best;
    }
    RobotOptions o;
    o.base_pose = at(Eigen::Vector3d(s.x(), s.y(), w.terrain_height(s.x(), s.y()) + r + 0.01));
    balls.push_back(&w.add_robot(ball(r), o));
  }
  // At rest: still within 0.2 mm over the last half second (contacts in a dip buzz at mm/s).
  settle(w, balls, 2.5, 2.0);
  std::vector<Eigen::Vector3d> before;
  for (Robot* b : balls) before.push_back(b->base_pose().translation());
  settle(w, balls, 0.5, 2.0);
  for (size_t i = 0; i < balls.size(); ++i) {
    const Eigen::Vector3d p = balls[i]->base_pose().translation();
    ASSERT_TRUE(std::isfinite(w.terrain_height(p.x(), p.y()))) << i << " rolled off";
    EXPECT_LT((p - before[i]).norm(), 2e-4) << i;
    // At rest the sphere touches the surface: its centre is one radius from it.
    EXPECT_NEAR(distance_to_surface(w, p, 1.2 * r), r, 1e-3) << i;
  }
}

// Two ramps side by side ("left" at y = 0.6, "right" at y = -0.6), a cube resting on each.
struct Incline {
  World world;
  std::vector<Robot*> cubes;
  double angle_rad;
  explicit Incline(double angle) : angle_rad(angle) {
    TerrainSpec t;
    for (const char* name : {"left", "right"}) {
      SlopeSpec s;
      s.surface = name;
      s.angle_rad = angle_rad;
      s.length_m = 2.0;
      s.width_m = 0.8;
      s.center_y_m = std::strcmp(name, "left") == 0 ? 0.6 : -0.6;
      for (TerrainBox& b : slope_boxes(s)) t.boxes.push_back(b);
    }
    world.add_terrain(t);
    const Eigen::Matrix3d tilt = Eigen::AngleAxisd(-angle_rad, Eigen::Vector3d::UnitY()).toRotationMatrix();
    for (double y : {0.6, -0.6}) {
      RobotOptions o;
      const Eigen::Vector3d on_top(1.2, y, 1.2 * std::tan(angle_rad));
      o.base_pose = at(on_top + tilt * Eigen::Vector3d(0, 0, 0.05 + 5e-4), tilt);
      cubes.push_back(&world.add_robot(cube(), o));
    }
  }
  // Distance [m] each cube slides down its incline between 0.05 s and 0.05 s + `seconds`.
  std::vector<double> slid(double seconds) {
    std::vector<Eigen::Vector3d> start;
    settle(world, {}, 0.05);
    for (Robot* c : cubes) start.push_back(c->base_pose().translation());
    settle(world, {}, seconds);
    std::vector<double> out;
    for (size_t i = 0; i < cubes.size(); ++i)
      out.push_back((start[i] - cubes[i]->base_pose().translation()).x() / std::cos(angle_rad));
    return out;
  }
};

TEST(Terrain, CubeOnTenDegreeSlopeHoldsOrSlidesByItsSurfaceFriction) {
  // Coulomb with mu = 0.05 * 1 (Bullet multiplies the two surfaces' coefficients), sliding
  // from the start: the distance covered between 0.05 s and 0.55 s.
  const double a = 10 * kDeg, t0 = 0.05, t = 0.5;
  const double expected_slide = 0.5 * kG * (std::sin(a) - 0.05 * std::cos(a)) * ((t0 + t) * (t0 + t) - t0 * t0);
  {
    Incline both(a);
    for (double d : both.slid(t)) EXPECT_LT(std::abs(d), 1e-3);
  }
  {
    Incline one(a);
    EXPECT_EQ(one.world.set_surface_friction("left", 0.05), 1);
    const auto d = one.slid(t);
    EXPECT_NEAR(d[0], expected_slide, 0.02 * expected_slide);
    EXPECT_LT(std::abs(d[1]), 1e-3);
  }
  {
    Incline all(a);
    EXPECT_EQ(all.world.set_surface_friction("*", 0.05), 3);  // two ramps and the ground
    for (double d : all.slid(t)) EXPECT_NEAR(d, expected_slide, 0.02 * expected_slide);
  }
}

TEST(Terrain, SetSurfaceFrictionCountsBySurfaceName) {
  World w;
  TerrainSpec t = mixed_terrain();  // ramp (incline + plateau), 3 steps, curb, bumps, rough
  t.ground_surface = "floor";
  w.add_terrain(t);
  EXPECT_EQ(w.set_surface_friction("ramp", 0.3), 2);
  EXPECT_EQ(w.set_surface_friction("steps", 0.3), 3);
  EXPECT_EQ(w.set_surface_friction("curb", 0.3), 1);
  EXPECT_EQ(w.set_surface_friction("bumps", 0.3), 1);
  EXPECT_EQ(w.set_surface_friction("floor", 0.3), 1);
  EXPECT_EQ(w.set_surface_friction("ground", 0.3), 0);
  EXPECT_EQ(w.set_surface_friction("nothing", 0.3), 0);
  EXPECT_EQ(w.set_surface_friction("*", 0.3), 9);
  EXPECT_THROW(w.set_surface_friction("*", -1.0), std::invalid_argument);
  World bare;
  t.ground_plane = false;
  bare.add_terrain(t);
  EXPECT_EQ(bare.set_surface_friction("*", 0.3), 8);
  EXPECT_EQ(bare.set_surface_friction("floor", 0.3), 0);
}

TEST(Terrain, GroundCanBeRemovedAndBallsThenFall) {
  World w;
  EXPECT_EQ(w.terrain_height(3.0, 4.0), 0.0);
  TerrainSpec t;
  t.ground_plane = false;
  w.add_terrain(t);
  EXPECT_EQ(w.terrain_height(3.0, 4.0), -kInf);
  RobotOptions o;
  o.base_pose = at(Eigen::Vector3d(0, 0, 0.05));
  Robot& b = w.add_robot(ball(0.02), o);
  settle(w, {}, 0.5);
  EXPECT_LT(b.base_pose().translation().z(), -1.0);
}

TEST(Terrain, RoughGroundIsSeededAndHasItsAmplitude) {
  RoughSpec s;
  s.size_x_m = 2.0;
  s.size_y_m = 1.0;
  s.cell_m = 0.05;
  s.amplitude_m = 0.02;
  s.wavelength_m = 0.3;
  s.seed = 3;
  const TerrainGrid a = rough_grid(s), again = rough_grid(s);
  EXPECT_EQ(a.cols, 41);
  EXPECT_EQ(a.rows, 21);
  ASSERT_EQ(a.heights_m.size(), 41u * 21u);
  EXPECT_EQ(0, std::memcmp(a.heights_m.data(), again.heights_m.data(), a.heights_m.size() * sizeof(double)));
  const auto [lo, hi] = std::minmax_element(a.heights_m.begin(), a.heights_m.end());
  EXPECT_EQ(*lo, 0.0);
  EXPECT_NEAR(*hi, 2 * 0.02, 1e-15);  // +-amplitude about the mid height
  // Another seed: a different surface, same amplitude.
  s.seed = 4;
  const TerrainGrid b = rough_grid(s);
  double max_diff = 0.0;
  for (size_t i = 0; i < a.heights_m.size(); ++i)
    max_diff = std::max(max_diff, std::abs(a.heights_m[i] - b.heights_m[i]));
  EXPECT_GT(max_diff, 0.01);
  const auto [lo_b, hi_b] = std::minmax_element(b.heights_m.begin(), b.heights_m.end());
  EXPECT_NEAR(*hi_b - *lo_b, 2 * 0.02, 1e-15);
  // Smooth at the wavelength: neighbouring samples differ by much less than the amplitude.
  double max_step = 0.0;
  for (int r = 0; r < a.rows; ++r)
    for (int c = 0; c + 1 < a.cols; ++c)
      max_step = std::max(max_step, std::abs(a.heights_m[r * a.cols + c + 1] - a.heights_m[r * a.cols + c]));
  EXPECT_LT(max_step, 0.5 * 2 * s.amplitude_m);
  // The edge fade brings the border down to the base.
  s.seed = 3;
  s.edge_m = 0.2;
  const TerrainGrid faded = rough_grid(s);
  for (int c = 0; c < faded.cols; ++c) {
    EXPECT_EQ(faded.heights_m[c], 0.0);
    EXPECT_EQ(faded.heights_m[(faded.rows - 1) * faded.cols + c], 0.0);
  }
  EXPECT_EQ(faded.heights_m[10 * faded.cols + 20], a.heights_m[10 * a.cols + 20]);  // inside the band
  // Portable: pinned values (integer hashing and + - * only; no library distribution).
  EXPECT_DOUBLE_EQ(a.heights_m[0], kRoughGolden[0]);
  EXPECT_DOUBLE_EQ(a.heights_m[437], kRoughGolden[1]);
}

TEST(Terrain, SameTerrainGivesBitIdenticalRolls) {
  auto run = [] {
    World w;
    TerrainSpec t = mixed_terrain();
    w.add_terrain(t);
    RobotOptions o;
    o.base_pose = at(Eigen::Vector3d(1.3, 1.2, 0.1));
    Robot& b = w.add_robot(ball(0.02), o);
    settle(w, {}, 1.0);
    return b.base_pose().translation();
  };
  const Eigen::Vector3d a = run(), b = run();
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * 3));
}

TEST(Terrain, UnusablePiecesAreRejected) {
  World w;
  TerrainSpec t;
  t.boxes.push_back(TerrainBox{});
  t.boxes.back().size_m.z() = 0.0;
  EXPECT_THROW(w.add_terrain(t), std::invalid_argument);
  t.boxes.clear();
  TerrainGrid g = saddle_grid();
  g.heights_m.pop_back();
  t.grids = {g};
  EXPECT_THROW(w.add_terrain(t), std::invalid_argument);
  g = saddle_grid();
  g.heights_m[3] = std::nan("");
  t.grids = {g};
  EXPECT_THROW(w.add_terrain(t), std::invalid_argument);
  g = saddle_grid();
  g.friction = -0.1;
  t.grids = {g};
  EXPECT_THROW(w.add_terrain(t), std::invalid_argument);
}

}  // namespace
}  // namespace hyperdog::sim
