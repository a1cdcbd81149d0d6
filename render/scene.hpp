#pragma once
// What the renderer draws, independent of Bullet and of any model format: the constant scene
// (robot visuals + terrain) and one frame's state (link poses, HUD values). The caller fills
// these from its model and world (the CLI: sim/app/robot_scene.hpp, terrain_scene.hpp).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "render/mesh.hpp"

namespace hyperdog::render {

enum class TerrainKind { kPlane, kBox, kHeightfield };

/// One piece of terrain. Use the make_* helpers below; fields not used by a kind are ignored.
struct TerrainItem {
  TerrainKind kind = TerrainKind::kPlane;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // plane: z = 0 of this frame is the ground;
                                                           // box: its centre; heightfield: sample (0, 0)
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();        // box full edge lengths
  int rows = 0;                                            // heightfield samples along the frame's y
  int cols = 0;                                            // heightfield samples along the frame's x
  double cell_m = 0.0;                                     // heightfield sample spacing
  std::vector<double> heights_m;  // heightfield, rows * cols, row-major (index = row * cols + col)
  Eigen::Vector3d rgb = Eigen::Vector3d(0.62, 0.64, 0.60);  // base colour, 0..1
  bool checker = true;                                      // 0.25 m world-aligned checker on top of the colour
};

/// The infinite ground z = 0 (drawn around the camera target out to the fog).
TerrainItem make_ground();
/// A box (step, stair tread, obstacle) centred at `pose` with full edge lengths `size_m`.
TerrainItem make_box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size_m);
/// A slope: a thin box whose top face passes through `start_m` rising along +x (world) at
/// `angle_rad`, `length_m` long (along the incline), `width_m` wide, `thickness_m` thick.
TerrainItem make_slope(const Eigen::Vector3d& start_m, double angle_rad, double length_m, double width_m,
                       double thickness_m = 0.05);
/// A heightfield of rows x cols samples `cell_m` apart; sample (0, 0) at `corner` (world).
TerrainItem make_heightfield(const Eigen::Isometry3d& corner, int rows, int cols, double cell_m,
                             std::vector<double> heights_m);

/// Shape of a robot visual: URDF's box, cylinder, sphere, or a triangle mesh.
enum class ShapeKind { kBox, kCylinder, kSphere, kMesh };

/// One visual element of a robot link, drawn at `link_pose * origin`. Boxes, cylinders and
/// spheres are generated (render/primitives.hpp); a mesh comes from RobotScene::meshes.
struct RobotVisual {
  int link = 0;                                              // index into FrameState::link_poses
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // visual frame in the link frame
  ShapeKind kind = ShapeKind::kBox;
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  // box: full edge lengths
  double radius_m = 0.0;                                 // cylinder, sphere
  double length_m = 0.0;                                 // cylinder: along z of the visual frame
  int mesh = -1;                                         // mesh: index into RobotScene::meshes
  Eigen::Vector4d rgba = Eigen::Vector4d::Ones();        // colour 0..1 (alpha ignored)
};

/// The robot as drawn: its visuals and the meshes they share (each uploaded once).
struct RobotScene {
  std::string name;                  // named in errors
  int link_count = 0;                // link poses in every FrameState (at least 1)
  std::vector<Mesh> meshes;          // mesh visuals' triangles in their visual frame, loaded and scaled
  std::vector<RobotVisual> visuals;  // drawn in this order
};

/// The constant scene of a run; the Renderer copies what it needs.
struct SceneStatic {
  RobotScene robot;                  // the robot's visual elements
  std::vector<TerrainItem> terrain;  // usually make_ground() plus obstacles
};

/// An expectation's live state on the HUD: not decided yet (its window has not begun, or its
/// metric has not reached the bound, e.g. a distance still short), passing as it stands, or
/// failed for good.
enum class HudVerdict { kPending, kPassing, kFailed };

/// One expectation's line on the HUD.
struct HudExpectation {
  std::string name;                                         // the expectation's name
  double value = std::numeric_limits<double>::quiet_NaN();  // its metric so far, in `unit`; NaN: none yet
  std::string unit;                                         // "deg", "m", ...
  HudVerdict verdict = HudVerdict::kPending;
};

/// Values the HUD shows (render/README.md: layout). NaN or empty fields are not drawn.
struct Hud {
  std::string scenario;                             // scenario name
  double t_s = 0.0;                                 // simulated time
  double cmd_vx = 0.0, cmd_vy = 0.0, cmd_wz = 0.0;  // commanded body velocity [m/s, m/s, rad/s]
  double vx = 0.0, vy = 0.0, wz = 0.0;              // actual body velocity [m/s, m/s, rad/s]
  int gait = 0;                                     // gait type number (controller::GaitType)
  std::string gait_name;                            // shown instead of the number when not empty ("trot")
  std::array<bool, 4> contact{};                    // paws in contact, FR FL BR BL
  std::string status;                               // "running", "PASS" or "FAIL"

  // Optional lines: a NaN roll, an empty failsafe, no expectations draw nothing.
  double roll_deg = std::numeric_limits<double>::quiet_NaN();   // base roll (NaN: no attitude line)
  double pitch_deg = std::numeric_limits<double>::quiet_NaN();  // base pitch
  double height_m = std::numeric_limits<double>::quiet_NaN();   // base height over the terrain under it
  std::string failsafe;                      // controller failsafe state ("normal", "fallen", ...); empty: none
  std::vector<HudExpectation> expectations;  // a panel at the bottom left, in this order
};

/// One frame's state, read from the world at the frame's step.
struct FrameState {
  double t_s = 0.0;                                             // simulated time of the frame
  std::vector<Eigen::Isometry3d> link_poses;                    // per robot link, link frame in world
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // root link in world (camera target)
  Hud hud;
};

/// An 8-bit RGB image, rows top first, 3 bytes per pixel, no padding.
struct Image {
  int width = 0;             // px
  int height = 0;            // px
  std::vector<uint8_t> rgb;  // width * height * 3

  uint8_t* pixel(int x, int y) { return rgb.data() + (static_cast<size_t>(y) * width + x) * 3; }
  const uint8_t* pixel(int x, int y) const { return rgb.data() + (static_cast<size_t>(y) * width + x) * 3; }
};

}  // namespace hyperdog::render
