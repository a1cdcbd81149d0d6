#pragma once
// One scenario as a running simulation: the world, the robot, and what drives it, stepped
// one physics step at a time in lock-step with simulated time.
//
// One tick (design.md): gamepad state(t) -> controller::step (every control period) ->
// PWM frame (every 20 ms) -> servo models -> joint torques + paw springs -> Bullet step ->
// sensors -> next controller input. Models without a <twin> element get a joint-space PD.
// An external controller (external_controller.hpp; the firmware on an emulated board is one)
// can replace controller::step; the PWM frame then samples its pulses.

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "hyperdog/controller/controller.hpp"
#include "sim/model/feet.hpp"
#include "sim/model/loaded_model.hpp"
#include "sim/physics/world.hpp"
#include "sim/run/disturbance_player.hpp"
#include "sim/run/external_controller.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/twin/hyperdog_twin.hpp"

namespace hyperdog::sim {

/// Per-joint PD hold (models without servo models): targets and gains from the scenario.
struct JointHold {
  std::vector<double> target;  // per ModelSpec joint [rad or m]
  std::vector<double> kp;      // N·m/rad or N/m; 0 for fixed joints
  std::vector<double> kd;      // N·m·s/rad or N·s/m
  std::vector<double> effort;  // torque limit [N·m or N]; 0 = none

  /// Torques for the current state, clamped to the effort limits, added to the robot.
  void apply(Robot& robot, std::vector<double>& torque_out) const;
};

/// Rates of the tick, as whole numbers of physics steps.
struct TickRates {
  int64_t control_steps = 1;    // controller period (1 kHz)
  int64_t pwm_steps = 20;       // servo PWM frame (50 Hz)
  int64_t message_steps = 50;   // gamepad message (scenario's rate)
  uint64_t dt_us = 1000;        // physics step [us]
  int64_t pwm_phase_steps = 0;  // PWM frames at steps = phase mod pwm_steps
};

class ScenarioSim {
 public:
  /// Builds everything at the initial state from the scenario and the loaded model file
  /// (payloads added to the model, the robot placed on the terrain); throws ModelError or
  /// ScenarioError. With `external`, the controller it makes runs the controller drive instead
  /// of controller::step; a scenario without the controller drive is then a ScenarioError.
  ScenarioSim(const Scenario& scenario, const LoadedModel& model, const ExternalControllerFactory& external = {});

  /// One physics step with everything that is due in it.
  void step();
  /// Physics steps done.
  int64_t steps() const { return step_; }

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  Robot& robot() { return *robot_; }
  const Robot& robot() const { return *robot_; }
  const ModelSpec& model() const { return robot_->model(); }
  const Scenario& scenario() const { return scenario_; }
  const TickRates& rates() const { return rates_; }
  /// The links the robot stands on (resolve_feet): the one list of feet for the telemetry,
  /// stance slip, the expectations, the divergence checker and the placement on the terrain.
  const Feet& feet() const { return feet_; }

  /// The twin's parts (servos, paws, battery, sensors); null for models without <twin>.
  const HyperdogTwin* twin() const { return twin_.get(); }
  /// The controller's last output (with an external controller: its output); null unless
  /// the scenario drives the controller.
  const controller::ControllerOutput* controller_output() const {
    return external_ ? &external_->output() : controller_ ? &controller_->output : nullptr;
  }
  /// The external controller; null unless one was given.
  const ExternalController* external_controller() const { return external_.get(); }
  ExternalController* external_controller() { return external_.get(); }
  /// Generalized force the drive applied to each joint in the last step (PD or servos).
  const std::vector<double>& joint_torque() const { return joint_torque_; }
  /// Work [J] the scenario's pushes did on the robot in the last step.
  double push_work_J() const { return disturbances_->push_work_J(); }
  /// The controller's parameters as resolved for this run (model-derived, the scenario's
  /// switches and parameters, then --params) and the model-derived ones alone; null for
  /// models without <twin> or without the actuator models.
  const controller::ControllerParams* controller_params() const { return params_ ? &*params_ : nullptr; }
  const controller::ControllerParams* model_controller_params() const {
    return model_params_ ? &*model_params_ : nullptr;
  }
  /// The joint-space targets of a hold (PD or servo hold).
  JointHold& hold() { return hold_; }
  const JointHold& hold() const { return hold_; }

 private:
  struct Controller {
    controller::ControllerParams params;
    controller::ControllerState state;
    controller::ControllerInput input;
    controller::ControllerOutput output;
  };

  // The build, in order (the constructor calls them).
  void check_drive(const ExternalControllerFactory& external) const;
  void check_payloads(const ModelSpec& model) const;
  void check_initial_joints(const ModelSpec& model) const;
  void check_above_terrain(const ModelSpec& model, const std::vector<double>& q0) const;
  WorldParams build_world();
  void derive_rates();
  std::vector<double> set_up_controller(const LoadedModel& file, const ModelSpec& model, const WorldParams& wp,
                                        const ExternalControllerFactory& external);
  void place_robot(const ModelSpec& model, const std::vector<double>& q0);
  void set_hold(const ModelSpec& model, const std::vector<double>& q0);
  void attach_models(bool external);

  void apply_hold_pulses();
  void run_controller();

  Scenario scenario_;
  std::unique_ptr<World> world_;
  Robot* robot_ = nullptr;
  TickRates rates_;
  Feet feet_;
  JointHold hold_;
  std::unique_ptr<HyperdogTwin> twin_;
  std::optional<TwinParams> twin_params_;
  std::unique_ptr<Controller> controller_;        // parameters (and state, in-process)
  std::unique_ptr<ExternalController> external_;  // replaces controller::step when given
  std::unique_ptr<DisturbancePlayer> disturbances_;
  std::array<controller::ServoCalibration, kNumServos> calibration_{};  // for servo holds
  std::optional<controller::ControllerParams> params_;                  // resolved for this run
  std::optional<controller::ControllerParams> model_params_;            // model-derived defaults
  std::vector<double> joint_torque_;
  int64_t step_ = 0;
};

/// Values for every joint from `*` patterns (later rules win); joints no rule matches get
/// `fallback`. A rule that matches no joint, or a `_deg` rule on a prismatic joint, is a
/// ScenarioError naming the scenario file and line.
std::vector<double> resolve_joint_values(const ModelSpec& model, const std::vector<JointValue>& rules,
                                         const std::vector<double>& fallback, const std::string& scenario_path);

/// A period [s] as a whole number of physics steps, or a ScenarioError naming `what`.
int64_t steps_of(double period_s, double dt_s, const Scenario& scenario, const std::string& what);

/// A ScenarioError unless telemetry.csv at `rate_Hz` with `columns` columns stays within
/// kMaxTelemetryBytes (rows x columns x kTelemetryBytesPerValue) or the scenario allows large
/// telemetry (`telemetry: {allow_large: true}`).
void check_telemetry_size(const Scenario& scenario, size_t columns, double rate_Hz);

/// The feet of a run: the scenario's `model: feet:` in its order, else the model's default rule
/// (sim/model/feet.hpp; `twin` may be null). A named link that is not in the model or has no
/// collision geometry is a ScenarioError naming the scenario file, the line and the key.
Feet resolve_feet(const Scenario& scenario, const ModelSpec& model, const TwinSpec* twin);

}  // namespace hyperdog::sim
