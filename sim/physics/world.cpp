// Bullet world and the generic ModelSpec -> btMultiBody builder.

#include "sim/physics/world.hpp"

#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btEmptyShape.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "sim/model/mesh.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

// Collision groups: the ground and terrain are static; each robot's links form one group.
constexpr int kStaticGroup = btBroadphaseProxy::StaticFilter;
constexpr int kDynamicGroup = btBroadphaseProxy::DefaultFilter;
constexpr int kRobotGroup = 1 << 6;

btVector3 bt(const Eigen::Vector3d& v) {
  return btVector3(v.x(), v.y(), v.z());
}
Eigen::Vector3d eig(const btVector3& v) {
  return Eigen::Vector3d(v.x(), v.y(), v.z());
}

btMatrix3x3 bt(const Eigen::Matrix3d& m) {
  return btMatrix3x3(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
}
Eigen::Matrix3d eig(const btMatrix3x3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}
btTransform bt(const Eigen::Isometry3d& t) {
  return btTransform(bt(Eigen::Matrix3d(t.linear())), bt(Eigen::Vector3d(t.translation())));
}
Eigen::Isometry3d eig(const btTransform& t) {
  Eigen::Isometry3d r = Eigen::Isometry3d::Identity();
  r.linear() = eig(t.getBasis());
  r.translation() = eig(t.getOrigin());
  return r;
}
btQuaternion bt_quat(const Eigen::Matrix3d& m) {
  const Eigen::Quaterniond q(m);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// Collision margin of a mesh's convex hull [m] (Bullet puts it outside the hull's points).
constexpr double kHullMargin_m = 0.001;

// Joint limits enter the solver only within this distance of a limit (plus two steps of travel).
constexpr double kLimitMarginAngular_rad = 0.05;
constexpr double kLimitMarginLinear_m = 0.002;

// A joint limit that adds solver rows only when the joint is near one of its limits: far
// from both it cannot become active within the step, and each row costs a pass over the tree.
class NearLimitConstraint : public btMultiBodyJointLimitConstraint {
 public:
  // The jacobians are set up here, not when the limit is first reached (Bullet's default), so
  // a step never allocates them.
  NearLimitConstraint(btMultiBody* mb, int link, double lower, double upper, double margin, double dt_s)
      : btMultiBodyJointLimitConstraint(mb, link, lower, upper), link_(link), margin_(margin), dt_s_(dt_s) {
    finalizeMultiDof();
  }

  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    const double q = m_bodyA->getJointPos(link_);
    const double reach = margin_ + 2.0 * std::abs(m_bodyA->getJointVel(link_)) * dt_s_;
    if (q - m_lowerBound > reach && m_upperBound - q > reach) return;
    btMultiBodyJointLimitConstraint::createConstraintRows(rows, data, info);
  }

 private:
  int link_;
  double margin_;
  double dt_s_;
};

// Coulomb friction regularized below this joint speed (a steep linear ramp through zero).
constexpr double kFrictionRegularization_radps = 0.02;

}  // namespace

// ---------------------------------------------------------------------------------------------
// World

namespace {

// Bullet's default pools hold 4096 manifolds and collision algorithms and are zeroed at
// construction: 20 ms of page faults per world, as long as a whole short scenario's physics.
// One robot on a few terrain pieces has some 20 overlapping pairs; beyond the pools Bullet
// allocates from the heap, with the same results.
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 256;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 256;
  return info;
}

// The multibody solver with its per-step row and jacobian arrays reserved for a robot's worth
// of rows, so the first step with many contact or limit rows does not grow them on the heap.
// The arrays keep their capacity between steps; the rows' values are unchanged by it.
class ReservedSolver : public btMultiBodyConstraintSolver {
 public:
  ReservedSolver() {
    constexpr int kRows = 256;       // contact (normal + 2 friction) and limit rows
    constexpr int kDofsPerRow = 64;  // both bodies' degrees of freedom, 6 + joints each
    for (btMultiBodyConstraintArray* a : {&m_multiBodyNonContactConstraints, &m_multiBodyNormalContactConstraints,
                                          &m_multiBodyFrictionContactConstraints})
      a->reserve(kRows);
    m_data.m_jacobians.reserve(kRows * kDofsPerRow);
    m_data.m_deltaVelocitiesUnitImpulse.reserve(kRows * kDofsPerRow);
    m_data.m_deltaVelocities.reserve(kRows * kDofsPerRow);
  }
};

// A static terrain piece in the world: its shape and collision object (a grid's shape reads
// the heights of World::Impl::grids, which therefore never move).
struct TerrainObject {
  std::string surface;
  std::unique_ptr<btCollisionShape> shape;
  btCollisionObject object;
};

// A sphere collider on the compliant contact model, and its friction springs, one per surface
// it touches (a paw on a stair edge touches two).
struct CompliantSphere {
  static constexpr int kSlots = 2;
  struct Slot {
    const btCollisionObject* other = nullptr;  // null: free
    btVector3 stretch{0, 0, 0};                // the friction spring's tangential stretch [m, world]
    double normal_N = 0.0;                     // the normal force of the last step
    double inverse_mass[2] = {0.0, 0.0};       // along the tangents (btPlaneSpace1 of the normal) [1/kg]
    int age = 0;                               // steps since the contact started
    bool seen = false;                         // touched in this step
  };
  int body = 0;
  double radius_m = 0.0;
  Slot slots[kSlots];
};

// The multibody world with two calls added around the forward dynamics of a step, after
// collision detection and before the constraint solver: there the compliant contacts turn this
// step's contact points into forces and impulses (the same contact points, positions and
// velocities that Bullet's solver rows would see).
class CompliantWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  void (*before_dynamics)(void*) = nullptr;  // adds forces for this step's dynamics
  void (*after_dynamics)(void*) = nullptr;   // applies impulses to the velocities it gave
  void* hook_data = nullptr;

  void solveExternalForces(btContactSolverInfo& info) override {
    if (before_dynamics) before_dynamics(hook_data);
    btMultiBodyDynamicsWorld::solveExternalForces(info);
    if (after_dynamics) after_dynamics(hook_data);
  }
};

}  // namespace

struct World::Impl {
  btDefaultCollisionConfiguration config{small_pools()};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  ReservedSolver solver;
  CompliantWorld world{&dispatcher, &broadphase, &solver, &config};
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  btCollisionObject ground;
  bool ground_added = false;
  std::string ground_surface = "ground";
  // This step's compliant contacts, found before the dynamics, pushed apart after it.
  struct Touch {
    Robot::Impl* robot;
    int body;
    btVector3 point, normal;
    double depth_m;
    CompliantSphere::Slot* slot = nullptr;  // null beyond the sphere's slots
  };
  std::vector<Touch> touches;
  double inverse_mass(btMultiBody& mb, int link, const btVector3& point, const btVector3& dir);
  // Scratch of inverse_mass: a contact jacobian and M^-1 J^T.
  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  std::vector<btScalar> jacobian, delta_v;
  // Terrain pieces, in insertion order; boxes and grids as given, for the analytic heights.
  std::vector<TerrainBox> boxes;
  std::vector<std::unique_ptr<TerrainGrid>> grids;
  std::vector<std::unique_ptr<TerrainObject>> objects;

  void set_ground(bool on, int filter_mask) {
    if (on == ground_added) return;
    if (on)
      world.addCollisionObject(&ground, kStaticGroup, filter_mask);
    else
      world.removeCollisionObject(&ground);
    ground_added = on;
  }
  void add_static(std::unique_ptr<TerrainObject> o, const btTransform& pose, double friction, double restitution) {
    o->object.setCollisionShape(o->shape.get());
    o->object.setWorldTransform(pose);
    o->object.setFriction(friction);
    o->object.setRestitution(restitution);
    world.addCollisionObject(&o->object, kStaticGroup, kDynamicGroup | kRobotGroup);
    objects.push_back(std::move(o));
  }
};

World::World(const WorldParams& params) : params_(params), impl_(std::make_unique<Impl>()) {
  btMultiBodyDynamicsWorld& w = impl_->world;
  w.setGravity(bt(params.gravity_mps2));
  btContactSolverInfo& info = w.getSolverInfo();
  info.m_numIterations = params.solver_iterations;
  info.m_leastSquaresResidualThreshold = params.solver_residual;
  info.m_erp = params.joint_erp;
  info.m_erp2 = params.contact_erp;
  info.m_frictionERP = params.contact_erp;
  info.m_globalCfm = 0.0;
  info.m_restitution = params.ground_restitution;
  // Warm starting speeds convergence; friction directions are cached per contact so a
  // resting paw keeps one tangent basis (no jitter); the cone is implicit unless disabled.
  info.m_solverMode = SOLVER_USE_WARMSTARTING | SOLVER_USE_2_FRICTION_DIRECTIONS |
                      SOLVER_ENABLE_FRICTION_DIRECTION_CACHING | SOLVER_USE_ARTICULATED_WARMSTARTING;
  if (!params.cone_friction) info.m_solverMode |= SOLVER_DISABLE_IMPLICIT_CONE_FRICTION;
  info.m_splitImpulse = false;        // multibody contacts use Baumgarte (erp2) correction
  info.m_minimumSolverBatchSize = 1;  // solve each island on its own, in a fixed order
  Impl& i = *impl_;
  i.ground.setCollisionShape(&i.ground_shape);
  i.ground.setFriction(params.ground_friction);
  i.ground.setRestitution(params.ground_restitution);
  i.set_ground(params.ground_plane, kDynamicGroup | kRobotGroup);
  if (params.contact_model == ContactModel::kCompliant) {
    i.world.before_dynamics = [](void* w) { static_cast<World*>(w)->compliant_friction(); };
    i.world.after_dynamics = [](void* w) { static_cast<World*>(w)->compliant_normal(); };
    i.world.hook_data = this;
    i.touches.reserve(64);
  }
}

btMultiBodyDynamicsWorld& World::bullet() {
  return impl_->world;
}

// Terrain: boxes, then grids, each a static object in the order given.
void World::add_terrain(const TerrainSpec& terrain) {
  validate_terrain(terrain);
  Impl& i = *impl_;
  i.set_ground(terrain.ground_plane, kDynamicGroup | kRobotGroup);
  params_.ground_plane = terrain.ground_plane;
  params_.ground_friction = terrain.ground_friction;
  i.ground.setFriction(terrain.ground_friction);
  i.ground_surface = terrain.ground_surface;
  for (const TerrainBox& b : terrain.boxes) {
    auto o = std::make_unique<TerrainObject>();
    o->surface = b.surface;
    auto shape = std::make_unique<btBoxShape>(bt(Eigen::Vector3d(b.size_m / 2)));
    // Bullet's box keeps its full extents but rounds its corners by the margin: at most a
    // quarter of the thinnest half-extent (the default 4 cm would swallow a thin step).
    shape->setMargin(std::min(shape->getMargin(), b.size_m.minCoeff() / 8));
    o->shape = std::move(shape);
    i.add_static(std::move(o), bt(b.pose), b.friction, params_.ground_restitution);
    i.boxes.push_back(b);
  }
  for (const TerrainGrid& g : terrain.grids) {
    i.grids.push_back(std::make_unique<TerrainGrid>(g));
    const TerrainGrid& kept = *i.grids.back();
    const auto [lo, hi] = std::minmax_element(kept.heights_m.begin(), kept.heights_m.end());
    auto o = std::make_unique<TerrainObject>();
    o->surface = g.surface;
    // Columns along x, rows along y; the diagonal of each cell from (r, c) to (r + 1, c + 1).
    auto shape = std::make_unique<btHeightfieldTerrainShape>(kept.cols, kept.rows, kept.heights_m.data(), *lo, *hi, 2,
                                                             /*flipQuadEdges=*/true);
    shape->setLocalScaling(btVector3(kept.cell_m, kept.cell_m, 1.0));
    shape->buildAccelerator();
    o->shape = std::move(shape);
    // Bullet centres the shape on its bounding box: the middle of the grid, halfway between
    // its lowest and highest heights.
    const Eigen::Vector3d centre = kept.origin_m + Eigen::Vector3d((kept.cols - 1) * kept.cell_m / 2,
                                                                   (kept.rows - 1) * kept.cell_m / 2, (*lo + *hi) / 2);
    btTransform pose;
    pose.setIdentity();
    pose.setOrigin(bt(centre));
    i.add_static(std::move(o), pose, g.friction, params_.ground_restitution);
  }
}

double World::terrain_height(double x_m, double y_m) const {
  const Impl& i = *impl_;
  double h = i.ground_added ? 0.0 : -std::numeric_limits<double>::infinity();
  for (const TerrainBox& b : i.boxes) h = std::max(h, box_top_height(b, x_m, y_m));
  for (const auto& g : i.grids) h = std::max(h, grid_height(*g, x_m, y_m));
  return h;
}

int World::set_surface_friction(const std::string& surface, double friction) {
  if (!std::isfinite(friction) || friction < 0.0) throw std::invalid_argument("friction must be >= 0");
  Impl& i = *impl_;
  const bool all = surface == "*";
  int changed = 0;
  if (i.ground_added && (all || surface == i.ground_surface)) {
    i.ground.setFriction(friction);
    ++changed;
  }
  for (auto& o : i.objects)
    if (all || o->surface == surface) {
      o->object.setFriction(friction);
      ++changed;
    }
  // Bullet combines the two surfaces' friction only when a contact point is created or
  // replaced; persisting points (a resting box's corners) would keep the old coefficient.
  if (changed > 0) {
    btDispatcher& d = *i.world.getDispatcher();
    for (int m = 0; m < d.getNumManifolds(); ++m) {
      btPersistentManifold& manifold = *d.getManifoldByIndexInternal(m);
      const btScalar mu = gCalculateCombinedFrictionCallback(manifold.getBody0(), manifold.getBody1());
      for (int c = 0; c < manifold.getNumContacts(); ++c) manifold.getContactPoint(c).m_combinedFriction = mu;
    }
  }
  return changed;
}

// ---------------------------------------------------------------------------------------------
// Robot

// One rigid body of the multibody: a moving link with its fixed-joint descendants merged in.
struct BodyFrame {
  int anchor_link = 0;                                              // the moving link
  Eigen::Isometry3d com_in_anchor = Eigen::Isometry3d::Identity();  // principal COM frame
  double mass_kg = 0.0;
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // kg·m², in the COM frame
};

struct Robot::Impl {
  btMultiBodyDynamicsWorld* world = nullptr;
  double dt_s = 0.001;
  std::unique_ptr<btMultiBody> mb;
  std::vector<BodyFrame> bodies;                  // bodies[0] is the base; body b > 0 is Bullet link b-1
  std::vector<int> body_of_link;                  // ModelSpec link -> body
  std::vector<Eigen::Isometry3d> link_in_anchor;  // ModelSpec link frame in its body's anchor frame
  std::vector<int> body_of_joint;                 // ModelSpec joint -> child body, -1 if fixed
  std::vector<double> damping;                    // per ModelSpec joint [N·m·s/rad or N·s/m]
  std::vector<double> friction;                   // per ModelSpec joint [N·m or N]
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints;
  std::vector<NearLimitConstraint*> limit;       // per ModelSpec joint, null without limits
  std::vector<Eigen::Vector3d> contact_force;    // per body, last step [N]
  std::vector<char> contact;                     // per body, last step
  std::vector<double> penetration;               // per body, last step, deepest [m]
  std::vector<CompliantSphere> spheres;          // the bodies on the compliant contact model
  std::vector<int> sphere_of_body;               // body -> index in spheres, -1 if none
  std::vector<Eigen::Vector3d> compliant_force;  // per body, this step's compliant contact force [N]
  std::vector<char> compliant_contact;           // per body, touching in this step
  // Scratch for forward kinematics, sized once.
  mutable std::vector<btVector3> scratch_omega, scratch_vel;  // per body, local frames
  mutable btAlignedObjectArray<btQuaternion> scratch_q;
  mutable btAlignedObjectArray<btVector3> scratch_m;

  int link_index(int body) const { return body - 1; }  // Bullet link index, -1 = base

  // Link velocities (scratch_omega, scratch_vel) are computed on the first query after a step
  // or a state change, not on every query.
  mutable bool velocities_current = false;
  void update_velocities() const {
    if (velocities_current) return;
    mb->compTreeLinkVelocities(scratch_omega.data(), scratch_vel.data());
    velocities_current = true;
  }
  // A link body's COM frame. Every body has a collider, and Bullet sets the colliders' frames
  // from the positions after each step's integration with the same arithmetic as its forward
  // kinematics (set_base_pose and set_joint_position set them too), so from then on they are
  // read, not recomputed. Before that (a robot just built) forward kinematics computes the
  // frames, once until the state changes.
  mutable bool colliders_current = false;
  mutable bool links_current = false;
  const btTransform& link_frame(int link) const {
    const btMultibodyLink& l = mb->getLink(link);
    if (colliders_current && l.m_collider) {
      return l.m_collider->getWorldTransform();
    }
    if (!links_current) {
      mb->forwardKinematics(scratch_q, scratch_m);
      links_current = true;
    }
    return l.m_cachedWorldTransform;
  }
  Eigen::Isometry3d body_com_pose(int body) const {
    if (body == 0) return eig(mb->getBaseWorldTransform());
    return eig(link_frame(body - 1));
  }
};

Robot::Robot(const ModelSpec& model, World& world, bool fixed_base) : model_(model), impl_(std::make_unique<Impl>()) {
  Impl& r = *impl_;
  r.world = &world.impl_->world;
  r.dt_s = world.params().timestep_s;
  const ModelSpec& m = model_;
  const size_t nl = m.links.size();

  // Bodies: every link reached through a non-fixed joint (and the root) starts one.
  r.body_of_link.assign(nl, 0);
  r.link_in_anchor.assign(nl, Eigen::Isometry3d::Identity());
  r.body_of_joint.assign(m.joints.size(), -1);
  r.bodies.push_back(BodyFrame{0});
  for (size_t l = 1; l < nl; ++l) {
    const JointSpec& j = m.joints[m.links[l].parent_joint];
    if (j.type == JointType::kFixed) {
      r.body_of_link[l] = r.body_of_link[j.parent_link];
      r.link_in_anchor[l] = r.link_in_anchor[j.parent_link] * j.origin;
    } else {
      r.body_of_link[l] = static_cast<int>(r.bodies.size());
      r.body_of_joint[m.links[l].parent_joint] = r.body_of_link[l];
      r.bodies.push_back(BodyFrame{static_cast<int>(l)});
    }
  }

  // Mass, COM and inertia of each body about its COM, in anchor axes, then principal axes.
  std::vector<Eigen::Vector3d> first_moment(r.bodies.size(), Eigen::Vector3d::Zero());
  for (size_t l = 0; l < nl; ++l) {
    BodyFrame& b = r.bodies[r.body_of_link[l]];
    b.mass_kg += m.links[l].mass_kg;
    first_moment[r.body_of_link[l]] +=
        m.links[l].mass_kg * (r.link_in_anchor[l] * m.links[l].inertial_origin).translation();
  }
  std::vector<Eigen::Matrix3d> inertia(r.bodies.size(), Eigen::Matrix3d::Zero());
  for (size_t b = 0; b < r.bodies.size(); ++b)
    r.bodies[b].com_in_anchor.translation() = first_moment[b] / r.bodies[b].mass_kg;
  for (size_t l = 0; l < nl; ++l) {
    if (!m.links[l].has_inertial) continue;
    const int b = r.body_of_link[l];
    const Eigen::Isometry3d frame = r.link_in_anchor[l] * m.links[l].inertial_origin;
    const Eigen::Matrix3d rot = frame.linear();
    const Eigen::Vector3d d = frame.translation() - r.bodies[b].com_in_anchor.translation();
    const double mass = m.links[l].mass_kg;
    inertia[b] += rot * m.links[l].inertia_kgm2 * rot.transpose() +
                  mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  for (size_t b = 0; b < r.bodies.size(); ++b) {
    const Eigen::Matrix3d& in = inertia[b];
    const double off = std::abs(in(0, 1)) + std::abs(in(0, 2)) + std::abs(in(1, 2));
    if (off <= 1e-12 * in.trace()) {
      // Already principal: keep the anchor's axes (no arbitrary reordering).
      r.bodies[b].principal_inertia = in.diagonal();
    } else {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(in);
      Eigen::Matrix3d axes = es.eigenvectors();
      if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
      r.bodies[b].com_in_anchor.linear() = axes;
      r.bodies[b].principal_inertia = es.eigenvalues();
    }
  }

  // The multibody: base, then one Bullet link per moving joint, parents first.
  const BodyFrame& base = r.bodies[0];
  r.mb = std::make_unique<btMultiBody>(static_cast<int>(r.bodies.size()) - 1, base.mass_kg, bt(base.principal_inertia),
                                       fixed_base, /*canSleep=*/false);
  for (size_t b = 1; b < r.bodies.size(); ++b) {
    const BodyFrame& child = r.bodies[b];
    const JointSpec& j = m.joints[m.links[child.anchor_link].parent_joint];
    const int pb = r.body_of_link[j.parent_link];
    const Eigen::Isometry3d joint_in_parent_anchor = r.link_in_anchor[j.parent_link] * j.origin;
    const Eigen::Isometry3d& parent_com = r.bodies[pb].com_in_anchor;
    const Eigen::Matrix3d child_com_rot = joint_in_parent_anchor.linear() * child.com_in_anchor.linear();
    const btQuaternion rot_parent_to_this = bt_quat(child_com_rot.transpose() * parent_com.linear());
    const btVector3 parent_com_to_pivot =
        bt(Eigen::Vector3d(parent_com.inverse() * joint_in_parent_anchor.translation()));
    const btVector3 pivot_to_com =
        bt(Eigen::Vector3d(child.com_in_anchor.linear().transpose() * child.com_in_anchor.translation()));
    const btVector3 axis = bt(Eigen::Vector3d(child.com_in_anchor.linear().transpose() * j.axis));
    const int li = static_cast<int>(b) - 1;
    if (j.type == JointType::kPrismatic)
      r.mb->setupPrismatic(li, child.mass_kg, bt(child.principal_inertia), pb - 1, rot_parent_to_this, axis,
                           parent_com_to_pivot, pivot_to_com, true);
    else
      r.mb->setupRevolute(li, child.mass_kg, bt(child.principal_inertia), pb - 1, rot_parent_to_this, axis,
                          parent_com_to_pivot, pivot_to_com, true);
  }
  r.mb->finalizeMultiDof();
  // No artificial damping: joint damping comes from the model, contact losses from the solver.
  r.mb->setLinearDamping(0.0);
  r.mb->setAngularDamping(0.0);
  r.mb->setUseGyroTerm(true);
  r.mb->setMaxCoordinateVelocity(1000.0);
  r.mb->setHasSelfCollision(false);
  r.mb->setUserPointer(&r);
  r.mb->setBaseWorldTransform(bt(Eigen::Isometry3d(Eigen::Isometry3d::Identity() * base.com_in_anchor)));
  r.world->addMultiBody(r.mb.get());
  r.damping.assign(m.joints.size(), 0.0);
  r.friction.assign(m.joints.size(), 0.0);
  for (size_t j = 0; j < m.joints.size(); ++j) {
    r.damping[j] = m.joints[j].damping;
    r.friction[j] = m.joints[j].friction;
  }
  r.limit.assign(m.joints.size(), nullptr);
  r.scratch_omega.resize(r.bodies.size());
  r.scratch_vel.resize(r.bodies.size());
  r.contact_force.assign(r.bodies.size(), Eigen::Vector3d::Zero());
  r.contact.assign(r.bodies.size(), 0);
  r.penetration.assign(r.bodies.size(), 0.0);
  r.sphere_of_body.assign(r.bodies.size(), -1);
  r.compliant_force.assign(r.bodies.size(), Eigen::Vector3d::Zero());
  r.compliant_contact.assign(r.bodies.size(), 0);
}

Robot::~Robot() {
  Impl& r = *impl_;
  if (!r.world) return;
  for (auto& c : r.constraints) r.world->removeMultiBodyConstraint(c.get());
  for (auto& c : r.colliders) r.world->removeCollisionObject(c.get());
  r.world->removeMultiBody(r.mb.get());
}

Robot& World::add_robot(const ModelSpec& model, const RobotOptions& options) {
  robots_.push_back(std::unique_ptr<Robot>(new Robot(model, *this, options.fixed_base)));
  Robot& robot = *robots_.back();
  Robot::Impl& r = *robot.impl_;
  const ModelSpec& m = robot.model();

  // Collision shapes, one collider per body with all its links' primitives.
  std::map<std::string, btConvexHullShape*> hulls;
  auto make_shape = [&](const ShapeSpec& s) -> btCollisionShape* {
    switch (s.type) {
      case ShapeType::kBox:
        r.shapes.push_back(std::make_unique<btBoxShape>(bt(Eigen::Vector3d(s.box_size_m / 2))));
        break;
      case ShapeType::kCylinder:
        r.shapes.push_back(std::make_unique<btCylinderShapeZ>(btVector3(s.radius_m, s.radius_m, s.length_m / 2)));
        break;
      case ShapeType::kSphere:
        r.shapes.push_back(std::make_unique<btSphereShape>(s.radius_m));
        break;
      case ShapeType::kMesh: {
        // Moving links collide through the convex hull of their mesh. Bullet adds a hull's
        // margin outside its points (4 cm by default: the body would float that high above
        // where its mesh is drawn); kept to 1 mm, as the terrain's.
        const TriangleMesh mesh = load_mesh(s.mesh_path, s.mesh_scale);
        auto hull = std::make_unique<btConvexHullShape>();
        for (const auto& v : mesh.vertices) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
        hull->setMargin(kHullMargin_m);
        hull->recalcLocalAabb();
        hull->optimizeConvexHull();
        r.shapes.push_back(std::move(hull));
        break;
      }
    }
    return r.shapes.back().get();
  };
  const int mask = kStaticGroup | kDynamicGroup | (options.self_collision ? kRobotGroup : 0);
  r.mb->setHasSelfCollision(options.self_collision);
  // Each body's links in link order, in one pass (a body per link in a long chain).
  std::vector<std::vector<size_t>> links_of_body(r.bodies.size());
  for (size_t l = 0; l < m.links.size(); ++l) links_of_body[static_cast<size_t>(r.body_of_link[l])].push_back(l);
  for (size_t b = 0; b < r.bodies.size(); ++b) {
    std::vector<std::pair<Eigen::Isometry3d, const ShapeSpec*>> parts;
    for (size_t l : links_of_body[b])
      for (const ShapeSpec& s : m.links[l].collisions)
        parts.push_back({r.bodies[b].com_in_anchor.inverse() * r.link_in_anchor[l] * s.origin, &s});
    // A body without geometry still gets a collider (empty, colliding with nothing): Bullet
    // assigns constraints such as joint limits to islands through the link colliders.
    btCollisionShape* shape = nullptr;
    if (parts.empty()) {
      r.shapes.push_back(std::make_unique<btEmptyShape>());
      shape = r.shapes.back().get();
    } else if (parts.size() == 1 && parts[0].first.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) {
      shape = make_shape(*parts[0].second);
    } else {
      auto compound =
          std::make_unique<btCompoundShape>(/*enableDynamicAabbTree=*/false, static_cast<int>(parts.size()));
      for (const auto& [pose, spec] : parts) compound->addChildShape(bt(pose), make_shape(*spec));
      r.shapes.push_back(std::move(compound));
      shape = r.shapes.back().get();
    }
    const int li = r.link_index(static_cast<int>(b));
    auto collider = std::make_unique<btMultiBodyLinkCollider>(r.mb.get(), li);
    collider->setCollisionShape(shape);
    // A body that is one sphere at its centre of mass meets the world through the compliant
    // force laws: its contact points stay (collision detection, penetration) but make no
    // solver rows.
    if (params_.contact_model == ContactModel::kCompliant && shape->getShapeType() == SPHERE_SHAPE_PROXYTYPE) {
      collider->setCollisionFlags(collider->getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
      CompliantSphere sphere;
      sphere.body = static_cast<int>(b);
      sphere.radius_m = static_cast<const btSphereShape*>(shape)->getRadius();
      r.sphere_of_body[b] = static_cast<int>(r.spheres.size());
      r.spheres.push_back(sphere);
    }
    collider->setFriction(options.friction);
    collider->setRestitution(options.restitution);
    r.world->addCollisionObject(collider.get(), parts.empty() ? 0 : kRobotGroup, parts.empty() ? 0 : mask);
    if (li < 0)
      r.mb->setBaseCollider(collider.get());
    else
      r.mb->getLink(li).m_collider = collider.get();
    r.colliders.push_back(std::move(collider));
  }

  // Joint limits as unilateral constraints (rows only near a limit).
  for (size_t j = 0; j < m.joints.size(); ++j) {
    const JointSpec& js = m.joints[j];
    const int b = r.body_of_joint[j];
    if (b < 0) continue;
    if (js.has_position_limits) {
      const double margin = js.type == JointType::kPrismatic ? kLimitMarginLinear_m : kLimitMarginAngular_rad;
      auto limit = std::make_unique<NearLimitConstraint>(r.mb.get(), b - 1, js.lower, js.upper, margin, r.dt_s);
      r.limit[j] = limit.get();
      r.constraints.push_back(std::move(limit));
      r.world->addMultiBodyConstraint(r.constraints.back().get());
    }
  }
  robot.set_base_pose(options.base_pose);
  return robot;
}

// Compliant contacts (ContactModel::kCompliant), in two parts around Bullet's forward dynamics
// of the step (gravity, drives, pushes), before its constraint solver (joint limits, the other
// bodies' contacts). Each touching sphere has, per surface it touches, one contact at that
// manifold's deepest point: a sphere touches a smooth surface in one point, and the manifold's
// other points are kept from earlier steps (they lie higher on a sphere that has rolled or slid).
//
// A spring k and damper c along a direction d of the contact, with the contact's velocity v and
// effective inverse mass w = J_d M^-1 J_d^T, give at the end of the step, F = -k (x + dt v') -
// c v' with v' = v + dt w F,
//   F = -(k x + (k dt + c) v) / (1 + (k dt + c) dt w)        (implicit_force)
// which is stable for any stiffness: the paw's 2 kHz mode between the ground and its preload
// stop, which an explicit contact force drives unstable at 1 kHz, is damped out.
//
// Friction (compliant_friction, before the dynamics): x is the friction spring's stretch, which
// follows the contact's material point (a rolling sphere's is still); v is the material point's
// tangential velocity at the start of the step, and w per tangent is refreshed every
// kInverseMassRefresh steps (it follows the legs' configuration, slowly). The force, capped at mu
// times the last step's normal force, is applied at the contact point as a force on the body;
// while it slides the stretch is where the spring alone gives the capped force.
// Normal (compliant_normal, after the dynamics): x = -depth, v the normal velocity that the
// dynamics gave (gravity and drives included, so a standing robot sinks only the depth its
// weight needs), w exact, never pulling; applied as the impulse F dt through M^-1 J^T, as
// Bullet's solver applies a row, one contact after another.
namespace {

constexpr int kInverseMassRefresh = 8;

double implicit_force(double k, double c, double x, double v, double w, double dt) {
  return -(k * x + (k * dt + c) * v) / (1.0 + (k * dt + c) * dt * w);
}

}  // namespace

// J_d M^-1 J_d^T of one direction at a point of a link, with M^-1 J_d^T left in `delta_v`.
double World::Impl::inverse_mass(btMultiBody& mb, int link, const btVector3& point, const btVector3& dir) {
  const size_t ndof = static_cast<size_t>(mb.getNumDofs()) + 6;
  if (jacobian.size() < ndof) {
    jacobian.resize(ndof);
    delta_v.resize(ndof);
  }
  mb.fillContactJacobianMultiDof(link, point, dir, jacobian.data(), scratch_r, scratch_v, scratch_m);
  mb.calcAccelerationDeltasMultiDof(jacobian.data(), delta_v.data(), scratch_r, scratch_v);
  double w = 0.0;
  for (size_t i = 0; i < ndof; ++i) w += jacobian[i] * delta_v[i];
  return w;
}

void World::compliant_friction() {
  const WorldParams& p = params_;
  Impl& im = *impl_;
  const double dt = p.timestep_s;
  im.touches.clear();
  for (auto& robot : robots_) {
    Robot::Impl& r = *robot->impl_;
    for (CompliantSphere& s : r.spheres) {
      for (CompliantSphere::Slot& slot : s.slots) slot.seen = false;
      r.compliant_force[s.body].setZero();
      r.compliant_contact[s.body] = 0;
    }
  }
  btCollisionDispatcher& d = im.dispatcher;
  for (int m = 0; m < d.getNumManifolds(); ++m) {
    const btPersistentManifold* pm = d.getManifoldByIndexInternal(m);
    if (pm->getNumContacts() == 0) continue;
    for (int side = 0; side < 2; ++side) {
      const auto* col = btMultiBodyLinkCollider::upcast(side == 0 ? pm->getBody0() : pm->getBody1());
      if (!col || !col->m_multiBody->getUserPointer()) continue;
      auto& r = *static_cast<Robot::Impl*>(col->m_multiBody->getUserPointer());
      const int body = col->m_link + 1;
      const int si = r.sphere_of_body[body];
      if (si < 0) continue;
      CompliantSphere& s = r.spheres[si];
      int deepest = 0;
      for (int c = 1; c < pm->getNumContacts(); ++c)
        if (pm->getContactPoint(c).getDistance() < pm->getContactPoint(deepest).getDistance()) deepest = c;
      const btManifoldPoint& pt = pm->getContactPoint(deepest);
      const double depth = -pt.getDistance();
      if (depth <= 0.0) continue;
      const btCollisionObject* other = side == 0 ? pm->getBody1() : pm->getBody0();
      // The normal points from body1 to body0: out of the other surface toward the sphere.
      const btVector3 n = side == 0 ? pt.m_normalWorldOnB : -pt.m_normalWorldOnB;
      const btTransform& frame = col->getWorldTransform();  // the body's COM frame
      const btVector3 point = frame.getOrigin() - n * s.radius_m;
      btMultiBody& mb = *r.mb;
      const int link = r.link_index(body);
      im.touches.push_back({&r, body, point, n, depth});

      // The slot of this surface, taken (unstretched) if new; no friction beyond the slots.
      CompliantSphere::Slot* slot = nullptr;
      for (CompliantSphere::Slot& sl : s.slots)
        if (sl.other == other) slot = &sl;
      if (!slot)
        for (CompliantSphere::Slot& sl : s.slots)
          if (!sl.other) {
            slot = &sl;
            *slot = CompliantSphere::Slot{};
            slot->other = other;
            break;
          }
      if (!slot) continue;
      slot->seen = true;
      im.touches.back().slot = slot;
      // Before the first step Bullet has no articulated inertia to give inverse masses from.
      if (steps_ == 0) continue;
      btVector3 t[2];
      btPlaneSpace1(n, t[0], t[1]);
      if (slot->age++ % kInverseMassRefresh == 0)
        for (int i = 0; i < 2; ++i) slot->inverse_mass[i] = im.inverse_mass(mb, link, point, t[i]);
      r.update_velocities();
      const btVector3 w = frame.getBasis() * r.scratch_omega[body];
      const btVector3 v = frame.getBasis() * r.scratch_vel[body] + w.cross(point - frame.getOrigin());
      btVector3 ft(0, 0, 0);
      for (int i = 0; i < 2; ++i)
        ft += t[i] * implicit_force(p.friction_stiffness_N_per_m, p.friction_damping_Ns_per_m, slot->stretch.dot(t[i]),
                                    v.dot(t[i]), slot->inverse_mass[i], dt);
      const double limit = pt.m_combinedFriction * slot->normal_N;
      const double f = ft.length();
      btVector3& stretch = slot->stretch;
      stretch += (v - n * v.dot(n)) * dt;
      stretch -= n * stretch.dot(n);
      if (f > limit) {
        // Sliding: the force at the cone, the stretch where the spring alone gives it.
        ft = f > 0.0 ? ft * (limit / f) : btVector3(0, 0, 0);
        stretch = -ft / p.friction_stiffness_N_per_m;
      }
      const btVector3 torque = (point - frame.getOrigin()).cross(ft);
      if (link < 0) {
        mb.addBaseForce(ft);
        mb.addBaseTorque(torque);
      } else {
        mb.addLinkForce(link, ft);
        mb.addLinkTorque(link, torque);
      }
      r.compliant_force[body] += eig(ft);
    }
  }
  // A surface no longer touched lets go of its friction spring.
  for (auto& robot : robots_)
    for (CompliantSphere& s : robot->impl_->spheres)
      for (CompliantSphere::Slot& slot : s.slots)
        if (!slot.seen) slot.other = nullptr;
}

void World::compliant_normal() {
  const WorldParams& p = params_;
  Impl& im = *impl_;
  for (const Impl::Touch& t : im.touches) {
    Robot::Impl& r = *t.robot;
    btMultiBody& mb = *r.mb;
    const double w = im.inverse_mass(mb, r.link_index(t.body), t.point, t.normal);
    const size_t ndof = static_cast<size_t>(mb.getNumDofs()) + 6;
    const btScalar* vel = mb.getVelocityVector();
    double vn = 0.0;
    for (size_t i = 0; i < ndof; ++i) vn += im.jacobian[i] * vel[i];
    const double fn = std::max(
        0.0, implicit_force(p.contact_stiffness_N_per_m, p.contact_damping_Ns_per_m, -t.depth_m, vn, w, p.timestep_s));
    mb.applyDeltaVeeMultiDof(im.delta_v.data(), fn * p.timestep_s);
    if (t.slot) t.slot->normal_N = fn;
    r.compliant_force[t.body] += eig(t.normal * fn);
    r.compliant_contact[t.body] = 1;
  }
}

World::~World() {
  robots_.clear();
  for (auto& o : impl_->objects) impl_->world.removeCollisionObject(&o->object);
  impl_->set_ground(false, 0);
}

void World::step() {
  // Joint damping and regularized Coulomb friction as explicit generalized forces.
  for (auto& robot : robots_) {
    Robot::Impl& r = *robot->impl_;
    for (size_t j = 0; j < r.damping.size(); ++j) {
      const int b = r.body_of_joint[j];
      if (b <= 0 || (r.damping[j] == 0.0 && r.friction[j] == 0.0)) continue;
      const double qd = r.mb->getJointVel(b - 1);
      const double coulomb = r.friction[j] * std::clamp(qd / kFrictionRegularization_radps, -1.0, 1.0);
      r.mb->addJointTorque(b - 1, -r.damping[j] * qd - coulomb);
    }
  }
  impl_->world.stepSimulation(params_.timestep_s, 0, params_.timestep_s);
  ++steps_;

  // Contact forces per body from the solver's impulses.
  btCollisionDispatcher& d = impl_->dispatcher;
  for (auto& robot : robots_) {
    Robot::Impl& r = *robot->impl_;
    std::fill(r.contact_force.begin(), r.contact_force.end(), Eigen::Vector3d::Zero());
    std::fill(r.contact.begin(), r.contact.end(), 0);
    std::fill(r.penetration.begin(), r.penetration.end(), 0.0);
    for (int i = 0; i < d.getNumManifolds(); ++i) {
      const btPersistentManifold* pm = d.getManifoldByIndexInternal(i);
      for (int side = 0; side < 2; ++side) {
        const auto* col = btMultiBodyLinkCollider::upcast(side == 0 ? pm->getBody0() : pm->getBody1());
        if (!col || col->m_multiBody != r.mb.get()) continue;
        const int body = col->m_link + 1;
        const double sign = side == 0 ? 1.0 : -1.0;  // the normal points from body1 to body0
        for (int p = 0; p < pm->getNumContacts(); ++p) {
          const btManifoldPoint& pt = pm->getContactPoint(p);
          r.penetration[body] = std::max(r.penetration[body], -static_cast<double>(pt.getDistance()));
          if (pt.getDistance() > 0.0 && pt.m_appliedImpulse == 0.0) continue;
          const btVector3 impulse = pt.m_normalWorldOnB * pt.m_appliedImpulse +
                                    pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                                    pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
          r.contact_force[body] += sign * eig(impulse) / params_.timestep_s;
          r.contact[body] = 1;
        }
      }
    }
    for (const CompliantSphere& s : r.spheres) {
      r.contact_force[s.body] += r.compliant_force[s.body];
      if (r.compliant_contact[s.body]) r.contact[s.body] = 1;
    }
    r.colliders_current = true;
    r.links_current = false;
    r.velocities_current = false;
  }
}

double Robot::joint_position(int joint) const {
  const int b = impl_->body_of_joint[joint];
  return b > 0 ? impl_->mb->getJointPos(b - 1) : 0.0;
}

double Robot::joint_velocity(int joint) const {
  const int b = impl_->body_of_joint[joint];
  return b > 0 ? impl_->mb->getJointVel(b - 1) : 0.0;
}

void Robot::set_joint_position(int joint, double q) {
  impl_->velocities_current = false;
  const int b = impl_->body_of_joint[joint];
  if (b <= 0) return;
  impl_->mb->setJointPos(b - 1, q);
  impl_->mb->setJointVel(b - 1, 0.0);
  impl_->mb->forwardKinematics(impl_->scratch_q, impl_->scratch_m);
  impl_->mb->updateCollisionObjectWorldTransforms(impl_->scratch_q, impl_->scratch_m);
  impl_->links_current = true;
  impl_->colliders_current = true;
}

void Robot::add_joint_torque(int joint, double tau) {
  const int b = impl_->body_of_joint[joint];
  if (b > 0) impl_->mb->addJointTorque(b - 1, tau);
}

void Robot::set_joint_limits(int joint, double lower, double upper) {
  if (NearLimitConstraint* c = impl_->limit[joint]) {
    c->setLowerBound(lower);
    c->setUpperBound(upper);
  }
}

double Robot::joint_limit_violation(int joint) const {
  const NearLimitConstraint* c = impl_->limit[joint];
  if (!c) return 0.0;
  const double q = joint_position(joint);
  return std::max({0.0, c->getLowerBound() - q, q - c->getUpperBound()});
}

void Robot::add_link_force(int link, const Eigen::Vector3d& f, const Eigen::Vector3d& p) {
  const int body = link < 0 ? 0 : impl_->body_of_link[link];
  const Eigen::Vector3d com = impl_->body_com_pose(body).translation();
  const btVector3 torque = bt(Eigen::Vector3d((p - com).cross(f)));
  if (body == 0) {
    impl_->mb->addBaseForce(bt(f));
    impl_->mb->addBaseTorque(torque);
  } else {
    impl_->mb->addLinkForce(body - 1, bt(f));
    impl_->mb->addLinkTorque(body - 1, torque);
  }
}

Eigen::Isometry3d Robot::base_pose() const {
  return impl_->body_com_pose(0) * impl_->bodies[0].com_in_anchor.inverse();
}

Eigen::Vector3d Robot::base_linear_velocity() const {
  const Eigen::Vector3d w = eig(impl_->mb->getBaseOmega());
  const Eigen::Vector3d com = impl_->body_com_pose(0).translation();
  return eig(impl_->mb->getBaseVel()) + w.cross(base_pose().translation() - com);
}

Eigen::Vector3d Robot::base_angular_velocity() const {
  return eig(impl_->mb->getBaseOmega());
}

void Robot::set_base_pose(const Eigen::Isometry3d& pose) {
  impl_->velocities_current = false;
  impl_->mb->setBaseWorldTransform(bt(Eigen::Isometry3d(pose * impl_->bodies[0].com_in_anchor)));
  impl_->mb->forwardKinematics(impl_->scratch_q, impl_->scratch_m);
  impl_->mb->updateCollisionObjectWorldTransforms(impl_->scratch_q, impl_->scratch_m);
  impl_->links_current = true;
  impl_->colliders_current = true;
}

void Robot::set_base_velocity(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  impl_->velocities_current = false;
  // The given linear velocity is the root link origin's; Bullet wants the COM's.
  const Eigen::Vector3d com = impl_->body_com_pose(0).translation();
  impl_->mb->setBaseVel(bt(Eigen::Vector3d(v + w.cross(com - base_pose().translation()))));
  impl_->mb->setBaseOmega(bt(w));
}

Eigen::Isometry3d Robot::link_pose(int link) const {
  const int b = impl_->body_of_link[link];
  return impl_->body_com_pose(b) * impl_->bodies[b].com_in_anchor.inverse() * impl_->link_in_anchor[link];
}

Eigen::Vector3d Robot::link_angular_velocity(int link) const {
  const int b = impl_->body_of_link[link];
  impl_->update_velocities();
  // Bullet returns each body's rates in its own (COM) frame.
  return impl_->body_com_pose(b).linear() * eig(impl_->scratch_omega[b]);
}

Eigen::Vector3d Robot::link_point_velocity(int link, const Eigen::Vector3d& p) const {
  const int b = impl_->body_of_link[link];
  impl_->update_velocities();
  const Eigen::Isometry3d com = impl_->body_com_pose(b);
  const Eigen::Vector3d w = com.linear() * eig(impl_->scratch_omega[b]);
  const Eigen::Vector3d v = com.linear() * eig(impl_->scratch_vel[b]);
  return v + w.cross(p - com.translation());
}

Eigen::Vector3d Robot::contact_force(int link) const {
  return impl_->contact_force[impl_->body_of_link[link]];
}
bool Robot::in_contact(int link) const {
  return impl_->contact[impl_->body_of_link[link]] != 0;
}
double Robot::contact_penetration_m(int link) const {
  return impl_->penetration[impl_->body_of_link[link]];
}

double Robot::kinetic_energy_J() const {
  // Bullet's rates per body in its principal COM frame: 1/2 m v.v + 1/2 sum I_k w_k^2.
  const Impl& r = *impl_;
  btMultiBody& mb = *r.mb;
  r.update_velocities();
  double e = 0.0;
  for (size_t b = 0; b < r.bodies.size(); ++b) {
    const int li = r.link_index(static_cast<int>(b));
    const double mass = li < 0 ? mb.getBaseMass() : mb.getLinkMass(li);
    const btVector3& inertia = li < 0 ? mb.getBaseInertia() : mb.getLinkInertia(li);
    const btVector3& w = r.scratch_omega[b];
    e += 0.5 * mass * r.scratch_vel[b].length2() +
         0.5 * (inertia.x() * w.x() * w.x() + inertia.y() * w.y() * w.y() + inertia.z() * w.z() * w.z());
  }
  return e;
}

double Robot::potential_energy_J() const {
  const Impl& r = *impl_;
  btMultiBody& mb = *r.mb;
  const btVector3 g = r.world->getGravity();
  double e = -mb.getBaseMass() * g.dot(mb.getBaseWorldTransform().getOrigin());
  for (int li = 0; li < mb.getNumLinks(); ++li) e -= mb.getLinkMass(li) * g.dot(r.link_frame(li).getOrigin());
  return e;
}

}  // namespace hyperdog::sim
