#pragma once
// Divergence: a state that no physical robot can be in (a non-finite number, a speed far past
// what the robot can reach) means the integration has blown up. The checker reads one sample
// of the state after every physics step and reports the first quantity past its limit; the run
// stops there (sim/README.md, "Divergence and interrupts").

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
/// HyperDog reaches (a 0.3 m drop lands at 2.4 m/s; a servo turns at most 7 rad/s) and far below
/// what a blown-up step gives (a 1e9 N push: 1,700 m/s).
struct DivergenceLimits {
  double max_base_speed_mps = 50.0;             // base origin, world frame (a 127 m free fall)
  double max_link_speed_mps = 50.0;             // each contact (leaf) link's origin, world frame
  double max_base_angular_speed_radps = 200.0;  // base angular speed (Bullet clamps at 1000)
  /// A joint's speed limit is this factor times its rated speed: the no-load speed of its
  /// servo (the model's <twin> servo type), else the URDF <limit velocity>.
  double joint_speed_factor = 20.0;
  double max_unrated_joint_speed = 200.0;  // rad/s or m/s: joints with neither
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
};

/// The first quantity that tripped, and when.
struct Divergence {
  int64_t step = 0;      // physics steps done
  double t_s = 0.0;      // simulated time
  std::string quantity;  // a telemetry column (base_vx_mps, FR_hip_joint_qd) or a speed (base_speed_mps,
                         // FR_hip_joint_speed_radps, FR_paw_link_speed_mps)
  double value = 0.0;    // NaN or infinity for a non-finite one
  double limit = 0.0;    // NaN for a non-finite one (the limit is "finite")
  std::string unit;      // of value and limit
  /// "run diverged at t = 1.000 s (step 1000): base_speed_mps = 1729 m/s > 50 m/s"
  std::string reason() const;
};

class DivergenceChecker {
 public:
  /// Checks the moving joints and the contact links of `model`; the joints' rated speeds come
  /// from `twin` (may be null) and the URDF.
  DivergenceChecker(const ModelSpec& model, const TwinSpec* twin, const DivergenceLimits& limits = {});

  /// A sample with every vector sized for this checker.
  DivergenceSample make_sample() const;
  /// Reads the simulation's state into `out` (made by make_sample()). Allocates nothing.
  void sample(const ScenarioSim& sim, DivergenceSample& out) const;
  /// True while the sample is finite and within the limits; the first time it is not, records
  /// the divergence (the only allocation) and returns false, and keeps returning false.
  bool check(const DivergenceSample& s, int64_t step, double t_s);
  /// sample() then check().
  bool check(const ScenarioSim& sim);

  const std::optional<Divergence>& divergence() const { return divergence_; }
  /// The largest fraction of its limit each speed has reached so far.
  struct Peaks {
    double base_speed = 0.0;
    double base_angular_speed = 0.0;
    double link_speed = 0.0;
    double joint_speed = 0.0;
  };
  const Peaks& peaks() const { return peaks_; }
  /// The speed limit of each checked joint [rad/s or m/s], in the sample's order.
  const std::vector<double>& joint_speed_limits() const { return joint_limit_; }
  const std::vector<int>& joints() const { return joints_; }  // ModelSpec joint indices
  const std::vector<int>& links() const { return links_; }    // ModelSpec link indices

 private:
  bool trip(int64_t step, double t_s, std::string quantity, double value, double limit, std::string unit);

  DivergenceLimits limits_;
  std::vector<int> joints_;
  std::vector<std::string> joint_names_;
  std::vector<bool> joint_prismatic_;
  std::vector<double> joint_limit_;
  std::vector<int> links_;
  std::vector<std::string> link_names_;
  Peaks peaks_;
  std::optional<Divergence> divergence_;
  DivergenceSample scratch_;
};

}  // namespace hyperdog::sim
