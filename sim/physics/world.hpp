#pragma once
// The Bullet world: a fixed-timestep btMultiBody simulation with a ground plane, holding
// robots built from ModelSpecs. Nothing here knows about HyperDog.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/model/urdf_model.hpp"
#include "sim/terrain/terrain.hpp"

class btMultiBodyDynamicsWorld;

namespace hyperdog::sim {

/// How sphere colliders (the paws) meet the ground and terrain (sim/README.md, "Paw contact").
enum class ContactModel {
  kSolver,     // Bullet's constraint rows: a normal and two friction rows per contact point
  kCompliant,  // spring-damper normal and friction-spring forces of their own, no solver rows
};

/// Constant world settings. Each solver choice is explained in sim/README.md.
struct WorldParams {
  double timestep_s = 0.001;  // fixed physics step (1 kHz)
  Eigen::Vector3d gravity_mps2 = Eigen::Vector3d(0, 0, -9.81);
  int solver_iterations = 10;       // sequential-impulse sweeps per step (at most)
  double solver_residual = 1e-6;    // stop sweeping below this squared residual
  double contact_erp = 0.2;         // contact penetration correction per step
  double joint_erp = 0.2;           // joint-limit violation correction per step
  bool cone_friction = true;        // implicit friction cone, not a pyramid
  double ground_friction = 1.0;     // Coulomb coefficient of the ground
  double ground_restitution = 0.0;  // no bounce
  bool ground_plane = true;         // add the z = 0 plane
  ContactModel contact_model = ContactModel::kSolver;
  // kCompliant: the laws of a sphere collider's contact with anything it touches, each solved
  // implicitly (sim/README.md, "Paw contact"). Normal: a spring on the depth and a damper, never
  // pulling. Friction: a tangential spring that stretches with the contact's material point, and
  // a damper, capped at mu times the normal force.
  double contact_stiffness_N_per_m = 150000.0;
  double contact_damping_Ns_per_m = 100.0;
  double friction_stiffness_N_per_m = 150000.0;
  double friction_damping_Ns_per_m = 100.0;
};

/// Per-robot build options.
struct RobotOptions {
  Eigen::Isometry3d base_pose = Eigen::Isometry3d::Identity();  // root link frame in world at start
  bool fixed_base = false;      // root link welded to the world (arms, pendulums, test rigs)
  bool self_collision = false;  // collisions between the robot's own links (parent-child never)
  double friction = 1.0;        // Coulomb coefficient of the robot's surfaces
  double restitution = 0.0;
};

class World;

/// One robot in a World. Joints are addressed by their ModelSpec index; fixed joints read 0.
class Robot {
 public:
  const ModelSpec& model() const { return model_; }

  /// Joint coordinate [rad or m] and rate [rad/s or m/s].
  double joint_position(int joint) const;
  double joint_velocity(int joint) const;
  /// Places a joint (zero velocity); for initial states, before stepping.
  void set_joint_position(int joint, double q);
  /// Adds a generalized force [N·m or N] for the next step only.
  void add_joint_torque(int joint, double tau);
  /// Replaces a joint's position limits (rad or m), e.g. where an actuator model provides a
  /// stop itself.
  void set_joint_limits(int joint, double lower, double upper);
  /// How far [rad or m] a joint is past its position limits (the URDF's or set_joint_limits');
  /// 0 within them or without limits. The next step's limit correction drives it back.
  double joint_limit_violation(int joint) const;
  /// Force [N] at a world point [m] on a link (-1 or the root link: the base), next step only.
  void add_link_force(int link, const Eigen::Vector3d& force_world_N, const Eigen::Vector3d& point_world_m);

  /// Root link frame in world, and the velocity of its origin and its angular velocity (world).
  Eigen::Isometry3d base_pose() const;
  Eigen::Vector3d base_linear_velocity() const;
  Eigen::Vector3d base_angular_velocity() const;
  void set_base_pose(const Eigen::Isometry3d& pose);
  void set_base_velocity(const Eigen::Vector3d& linear_mps, const Eigen::Vector3d& angular_radps);

  /// A link's frame in world (fixed-merged links included).
  Eigen::Isometry3d link_pose(int link) const;
  /// Velocity [m/s, world] of a world point [m] moving with a link, and the link's angular
  /// velocity [rad/s, world].
  Eigen::Vector3d link_point_velocity(int link, const Eigen::Vector3d& point_world_m) const;
  Eigen::Vector3d link_angular_velocity(int link) const;
  /// Sum of contact forces on a link's body during the last step [N, world frame].
  Eigen::Vector3d contact_force(int link) const;
  /// Whether the link's body touched anything during the last step.
  bool in_contact(int link) const;
  /// Deepest penetration [m] of the link's body into anything it touched in the last step, as
  /// that step's collision detection measured it (at the start of the step); 0 when none.
  double contact_penetration_m(int link) const;

  /// Kinetic energy [J] of the robot: each body's COM translation and its rotation with its
  /// inertia (fixed-joint children merged into their body).
  double kinetic_energy_J() const;
  /// Gravitational potential energy [J] of the robot: -m g . p_com summed over the bodies
  /// (world gravity; zero with every COM at the world origin).
  double potential_energy_J() const;

  ~Robot();

 private:
  friend class World;
  struct Impl;
  Robot(const ModelSpec& model, World& world, bool fixed_base);
  ModelSpec model_;
  std::unique_ptr<Impl> impl_;
};

class World {
 public:
  explicit World(const WorldParams& params = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Builds a robot from a model; throws ModelError when a part cannot be built (a mesh).
  Robot& add_robot(const ModelSpec& model, const RobotOptions& options = {});
  /// Advances one fixed timestep.
  void step();

  /// Adds static terrain (boxes and height grids; the spec's ground plane settings replace
  /// WorldParams' ground). Throws std::invalid_argument for an unusable piece.
  void add_terrain(const TerrainSpec& terrain);
  /// Height [m] of the highest terrain surface (ground included) above (x, y); -infinity
  /// where there is none.
  double terrain_height(double x_m, double y_m) const;
  /// Sets the friction of the terrain surfaces named `surface` ("*": all of them, ground
  /// included); returns how many surfaces changed.
  int set_surface_friction(const std::string& surface, double friction);

  const WorldParams& params() const { return params_; }
  int64_t steps() const { return steps_; }
  double time_s() const { return static_cast<double>(steps_) * params_.timestep_s; }
  /// The Bullet world, for terrain and tools; stepping it directly bypasses the robots' forces.
  btMultiBodyDynamicsWorld& bullet();

 private:
  friend class Robot;
  struct Impl;
  // ContactModel::kCompliant: this step's contacts of the sphere colliders, friction before
  // Bullet's forward dynamics of the step, the normal after it.
  void compliant_friction();
  void compliant_normal();
  WorldParams params_;
  int64_t steps_ = 0;
  std::unique_ptr<Impl> impl_;
  std::vector<std::unique_ptr<Robot>> robots_;
};

}  // namespace hyperdog::sim
