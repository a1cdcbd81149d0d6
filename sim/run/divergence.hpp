#pragma once
// Divergence: a state that no physical robot can be in (a non-finite number, a speed far past
// what the robot can reach, a body deep in the ground, energy from nowhere) means the
// integration has blown up. The checker reads one sample of the state after every physics step
// and reports the first quantity past its limit; the run stops there (sim/README.md,
// "Divergence").

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sim/model/twin_spec.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim {

class ScenarioSim;

/// Limits past which a state is taken as diverged. The defaults are far past anything the
/// HyperDog reaches (a 0.3 m drop lands at 2.4 m/s; a servo turns at most 7 rad/s; paws sink at
/// most 1.5 mm; a step gains at most 0.009 J unexplained) and far below what a blown-up step
/// gives (a 1e9 N push: 1,700 m/s). Measured figures: sim/README.md, "Divergence".
struct DivergenceLimits {
  double max_base_speed_mps = 50.0;             // base origin, world frame (a 127 m free fall)
  double max_link_speed_mps = 50.0;             // each foot's origin, world frame
  double max_base_angular_speed_radps = 200.0;  // base angular speed (Bullet clamps at 1000)
  /// A joint's speed limit is this factor times its rated speed: the no-load speed of its
  /// servo (the model's <twin> servo type), else the URDF <limit velocity>.
  double joint_speed_factor = 20.0;
  double max_unrated_joint_speed = 200.0;  // rad/s or m/s: joints with neither
  /// Penetration [m] of any body into what it touches. Unset: the largest travel of the
  /// model's <twin> paws (HyperDog: 0.010 m; a paw pressed deeper than its spring travels has
  /// gone into the ground, not onto it), else kDefaultMaxPenetration_m.
  std::optional<double> max_penetration_m;
  /// Rise [J] of the robot's mechanical energy (kinetic + gravitational) in one step beyond the
  /// work the joint drives and the scenario's pushes did in it: 118 times the bundled
  /// scenarios' largest, about 1 % of the kinetic energy in a crash at 8 m/s.
  double max_energy_jump_J = 1.0;

  /// Penetration limit of models without <twin> paws [m]: a fifth of a 10 cm foot, far below
  /// a body sunk into the ground and far above the sub-millimetre depth at which Bullet's
  /// contacts (ERP 0.2 per step) hold a robot's weight.
  static constexpr double kDefaultMaxPenetration_m = 0.02;
  /// The energy check skips the step after a joint is further than this past its position
  /// limits [rad; m for prismatic joints]: the limit's position correction (ERP 0.2 of the
  /// violation per step) then adds energy on purpose (knees started at 0, 30 deg past their
  /// stops: 7 J in the first step). Joints resting on a limit sit within 2 mrad of it; the
  /// correction of 10 mrad or 1 mm moves a joint at 2 rad/s or 0.2 m/s.
  static constexpr double kEnergyLimitSlack_rad = 0.01;
  static constexpr double kEnergyLimitSlack_m = 0.001;
};

/// One step's state as the checker reads it; the vectors are sized by the checker (sample()).
struct DivergenceSample {
  Eigen::Vector3d base_position_m = Eigen::Vector3d::Zero();
  Eigen::Vector4d base_orientation = Eigen::Vector4d(0, 0, 0, 1);  // quaternion x, y, z, w
  Eigen::Vector3d base_velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angular_velocity_radps = Eigen::Vector3d::Zero();
  std::vector<double> q;               // per checked joint [rad or m]
  std::vector<double> qd;              // per checked joint [rad/s or m/s]
  std::vector<double> tau;             // per checked joint [N·m or N], the drive's generalized force
  std::vector<double> link_speed_mps;  // per checked link
  std::vector<double> penetration_m;   // per checked body, deepest in the last step
  double energy_J = 0.0;               // robot's kinetic + gravitational potential energy
  double push_work_J = 0.0;            // work of the scenario's pushes during the last step
  bool joint_past_limit = false;       // a checked joint is past its limits by more than the slack
};

/// The first quantity that tripped, and when.
struct Divergence {
  int64_t step = 0;      // physics steps done
  double t_s = 0.0;      // simulated time
  std::string quantity;  // a telemetry column (base_vx_mps, FR_hip_joint_qd), a speed (base_speed_mps,
                         // FR_hip_joint_speed_radps, FR_paw_link_speed_mps), a penetration
                         // (FR_paw_link_penetration_m) or energy_jump_J
  double value = 0.0;    // NaN or infinity for a non-finite one
  double limit = 0.0;    // NaN for a non-finite one (the limit is "finite")
  std::string unit;      // of value and limit
  /// "run diverged at t = 1.000 s (step 1000): base_speed_mps = 1729 m/s > 50 m/s"
  std::string reason() const;
};

class DivergenceChecker {
 public:
  /// Checks the moving joints, the feet (ModelSpec link indices: ScenarioSim::feet().links) and
  /// the bodies (each moving link with its fixed-joint children) of `model`; the joints' rated
  /// speeds and the paws' travel come from `twin` (may be null) and the URDF.
  DivergenceChecker(const ModelSpec& model, const TwinSpec* twin, const std::vector<int>& feet,
                    const DivergenceLimits& limits = {});

  /// A sample with every vector sized for this checker.
  DivergenceSample make_sample() const;
  /// Reads the simulation's state into `out` (made by make_sample()). Allocates nothing.
  void sample(const ScenarioSim& sim, DivergenceSample& out) const;
  /// True while the sample is finite and within the limits; the first time it is not, records
  /// the divergence (the only allocation) and returns false, and keeps returning false. The
  /// energy jump is the rise of energy_J since the previous checked sample less push_work_J and
  /// the drives' work sum tau (qd_previous + qd) / 2 (t_s - t_previous); the first sample is only
  /// the reference (the run loop checks the initial state, so the first step is checked too).
  bool check(const DivergenceSample& s, int64_t step, double t_s);
  /// sample() then check().
  bool check(const ScenarioSim& sim);

  const std::optional<Divergence>& divergence() const { return divergence_; }
  /// The largest fraction of its limit each quantity has reached so far.
  struct Peaks {
    double base_speed = 0.0;
    double base_angular_speed = 0.0;
    double link_speed = 0.0;
    double joint_speed = 0.0;
    double penetration = 0.0;
    double energy_jump = 0.0;  // of an energy rise; a step that loses energy stays at 0
  };
  const Peaks& peaks() const { return peaks_; }
  /// The speed limit of each checked joint [rad/s or m/s], in the sample's order.
  const std::vector<double>& joint_speed_limits() const { return joint_limit_; }
  /// The penetration limit [m] of every body.
  double penetration_limit_m() const { return penetration_limit_; }
  const std::vector<int>& joints() const { return joints_; }  // ModelSpec joint indices
  const std::vector<int>& links() const { return links_; }    // the feet, ModelSpec link indices
  /// The bodies by their moving link (the root link first), ModelSpec link indices.
  const std::vector<int>& bodies() const { return bodies_; }

 private:
  bool trip(int64_t step, double t_s, std::string quantity, double value, double limit, std::string unit);

  DivergenceLimits limits_;
  std::vector<int> joints_;
  std::vector<std::string> joint_names_;
  std::vector<bool> joint_prismatic_;
  std::vector<double> joint_limit_;
  std::vector<int> links_;
  std::vector<std::string> link_names_;
  std::vector<int> bodies_;
  std::vector<std::string> body_names_;
  double penetration_limit_ = 0.0;
  // The previous checked sample: the energy check's reference.
  bool has_previous_ = false;
  bool previous_past_limit_ = false;
  double previous_t_s_ = 0.0;
  double previous_energy_J_ = 0.0;
  std::vector<double> previous_qd_;
  Peaks peaks_;
  std::optional<Divergence> divergence_;
  DivergenceSample scratch_;
};

}  // namespace hyperdog::sim
