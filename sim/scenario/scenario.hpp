#pragma once
// A scenario file: which model, how long, where the robot starts, what it is told to do.
//
// scenarios/README.md documents the format: model, terrain, initial state, gamepad timeline,
// disturbances and faults, expectations, telemetry. Every problem is a ScenarioError naming
// the file, the line and the key.

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/expect/expectation.hpp"
#include "sim/scenario/disturbance.hpp"
#include "sim/scenario/gamepad.hpp"
#include "sim/scenario/params_yaml.hpp"
#include "sim/scenario/randomize.hpp"
#include "sim/terrain/terrain.hpp"
#include "sim/yaml/scenario_error.hpp"

namespace hyperdog::sim {

/// Valid ranges of the scenario's numbers (scenarios/README.md, "Ranges", says why).
inline constexpr double kMinTimestep_s = 1e-6;          // one microsecond: the tick counts whole µs
inline constexpr double kMaxTimestep_s = 0.01;          // 100 Hz physics
inline constexpr double kMaxDuration_s = 86400.0;       // one simulated day
inline constexpr double kMaxFriction = 10.0;            // Coulomb coefficients
inline constexpr double kMaxForce_N = 5000.0;           // push force, per component
inline constexpr double kMaxImpulse_Ns = 100.0;         // push impulse, per component
inline constexpr double kMaxOffset_m = 1.0;             // push points and payload offsets in the base frame
inline constexpr double kMaxPayloadMass_kg = 1000.0;    // per payload; the build also caps the total
inline constexpr double kMaxPayloadRatio = 3.0;         // all payloads together: at most 3x the model's mass
inline constexpr double kMaxPosition_m = 1000.0;        // |x|, |y|, |z| of a start position
inline constexpr double kMaxAngle_deg = 360.0;          // start attitude and joint angles, per value
inline constexpr double kMaxJoint_m = 10.0;             // prismatic joint positions
inline constexpr double kMaxHoldKp = 1e5;               // N·m/rad
inline constexpr double kMaxHoldKd = 1e3;               // N·m·s/rad
inline constexpr double kMaxPrismaticKp = 1e7;          // N/m
inline constexpr double kMaxPrismaticKd = 1e5;          // N·s/m
inline constexpr double kMaxImuGyroNoise_dps = 1000.0;  // 1 sigma
inline constexpr double kMaxImuAccelNoise_mps2 = 100.0;
inline constexpr double kMaxImuAttitudeNoise_deg = 180.0;
inline constexpr double kMaxImuDriftRate_dps = 360.0;       // |roll_rate_dps|, |pitch_rate_dps| of a drift fault
inline constexpr double kStandardGravity_mps2 = 9.80665;    // 1 g of accel_full_scale_g
inline constexpr double kMaxImuGyroFullScale_dps = 5000.0;  // a saturated fault's gyro rail
inline constexpr double kMaxImuAccelFullScale_g = 64.0;     // a saturated fault's accelerometer rail
inline constexpr double kMaxTelemetryBytes = 2e9;           // telemetry.csv beyond this needs telemetry.allow_large
inline constexpr double kTelemetryBytesPerValue = 18.0;     // measured: 17.5 on trot_forward, comma included

/// A joint-target rule: every joint whose name matches `pattern` (`*` matches any run of
/// characters) gets `value` (rad for revolute joints, m for prismatic ones).
struct JointValue {
  std::string pattern;
  double value = 0.0;   // rad (angular) or m (linear)
  bool angular = true;  // given under a `_deg` key: applies to revolute joints only
  int line = 0;         // 1-based line in the scenario file
};

/// A link named as a foot (`model: feet:`).
struct FootName {
  std::string link;
  int line = 0;  // 1-based line in the scenario file
};

/// What commands the robot: joint targets held by the servos (or a PD for models without
/// a <twin> element), or the controller library driven by the scripted gamepad.
enum class Drive { kHold, kController };

/// How the paws meet the ground: Bullet's constraint rows (`solver`) or compliant contact
/// forces (`compliant`). The scenario's own name for the physics' ContactModel, which this
/// folder does not include; run/scenario_sim.cpp maps one to the other.
enum class PawContact { kSolver, kCompliant };
const char* to_string(PawContact c);  // "solver", "compliant"
/// "solver" or "compliant" as a PawContact (a scenario's `contact_model`, `--contact-model`);
/// false if it is neither.
bool parse_paw_contact(std::string_view text, PawContact& contact);

struct Scenario {
  std::string path;  // the file (as given)
  std::string name;  // defaults to the file's stem
  std::string description;
  std::string model_path;        // resolved against the scenario's folder
  bool self_collision = false;   // collisions between the robot's own links
  bool fixed_base = false;       // root link welded to the world (test rigs)
  bool actuator_models = true;   // servo/paw/battery/sensor models when the model has <twin>
  double robot_friction = 1.0;   // Coulomb coefficient of the robot's surfaces
  double ground_friction = 1.0;  // Coulomb coefficient of the ground
  std::vector<FootName> feet;    // the links the robot stands on; empty: the default rule (sim/model/feet.hpp)
  uint64_t seed = 1;
  double duration_s = 0.0;
  double timestep_s = 0.001;                // physics step
  Drive drive = Drive::kHold;               // default: kController when there is a `gamepad` section
  std::optional<PawContact> contact_model;  // `contact_model`; none: the physics' default
  // Initial state.
  bool base_height_given = false;  // false: paws placed drop_m above the ground
  double drop_m = 0.0;             // initial paw clearance when the height is not given [m]
  Eigen::Vector3d base_position_m = Eigen::Vector3d(0, 0, 0.3);
  Eigen::Vector3d base_rpy_rad = Eigen::Vector3d::Zero();  // roll, pitch, yaw
  std::vector<JointValue> initial_joints;
  // Joint-space hold (models without servo models get a PD): targets and gains.
  std::vector<JointValue> joint_targets;
  double hold_kp = 100.0;         // N·m/rad (N/m for prismatic)
  double hold_kd = 1.0;           // N·m·s/rad
  double prismatic_kp = 20000.0;  // N/m
  double prismatic_kd = 20.0;     // N·s/m
  // Controller drive.
  GamepadTimeline gamepad;
  bool attitude_feedback = true;  // the controller's IMU levelling
  bool body_lean = true;          // the walk gait's balance shift away from the swing leg
  // Controller parameters over the model-derived ones (after the two switches above): the
  // scenario's `controller: params:` (a file or an inline map), then `--params` (CLI).
  ParamSettings controller_params;
  // The world around the robot, what happens to it, and what the run must show.
  TerrainSpec terrain;  // default: the z = 0 plane with ground_friction
  Disturbances disturbances;
  std::vector<Expectation> expectations;
  Randomization randomize;  // ranges drawn per seed (sim/run/randomize.hpp resolves them)
  // Outputs.
  double telemetry_rate_Hz = 100.0;
  bool telemetry_allow_large = false;  // telemetry.csv may exceed kMaxTelemetryBytes
  // Lines (1-based, 0: not in the file) of keys the build checks against the model.
  int duration_line = 0;
  int timestep_line = 0;
  int base_position_line = 0;
  int telemetry_line = 0;
};

/// Values a caller sets in place of the file's own, applied while the file is parsed, so that
/// everything derived from them follows (a rough terrain without its own `seed` takes `seed`).
struct ScenarioOverrides {
  std::optional<uint64_t> seed;  // replaces the top-level `seed` (the file's value is still checked)
  std::string params_file;       // a controller parameter file applied after the scenario's own (empty: none)
  std::optional<PawContact> contact_model;  // replaces the top-level `contact_model` (the file's is still checked)
  // --draw-pwm-phase: a controller-drive scenario without a `randomize.pwm_phase_ms` range gets
  // one over the whole 20 ms frame (its whole physics steps), drawn from the run's seed.
  bool draw_pwm_phase = false;
};

/// Reads and validates a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::string& path, const ScenarioOverrides& overrides = {});
/// Same from text; `path` names it in messages and anchors relative paths.
Scenario parse_scenario(const std::string& yaml, const std::string& path, const ScenarioOverrides& overrides = {});

/// A seed as text (a command line's `--seed`): what the scenario's `seed` accepts, a
/// non-negative integer of at most 64 bits, here in decimal digits only. False if it is not one.
bool parse_seed(std::string_view text, uint64_t& seed);

/// Whether `name` matches a `*` pattern.
bool matches(const std::string& pattern, const std::string& name);

}  // namespace hyperdog::sim
