// One scenario as a running simulation.

#include "sim/run/scenario_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "sim/actuators/paw_spring.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/randomize.hpp"
#include "sim/run/telemetry.hpp"
#include "sim/twin/controller_params.hpp"
#include "sim/yaml/yaml_reader.hpp"

namespace hyperdog::sim {
namespace {

Eigen::Isometry3d pose_from(const Eigen::Vector3d& p, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() =
      (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  t.translation() = p;
  return t;
}

bool moving(const JointSpec& j) {
  return j.type != JointType::kFixed;
}

// Lowest point of the feet's collision geometry at joint positions q, in the root link frame.
double lowest_contact_z(const ModelSpec& m, const std::vector<int>& feet, const std::vector<double>& q) {
  double lowest = 0.0;
  for (int l : feet)
    for (const ShapeSpec& c : m.links[l].collisions) {
      const double r = c.type == ShapeType::kSphere ? c.radius_m : 0.0;
      lowest = std::min(lowest, (m.link_pose_in_root(l, &q) * c.origin).translation().z() - r);
    }
  return lowest;
}

// "FILE:LINE: key 'KEY': WHAT" (without the line when the key is not in the file).
[[noreturn]] void fail_at(const Scenario& s, int line, const std::string& key, const std::string& what) {
  throw ScenarioError(s.path + (line > 0 ? ":" + std::to_string(line) : "") + ": key '" + key + "': " + what);
}

// A length or angle for a message, to 9 decimals ("0.0051", not "0.005099999999999976").
std::string rounded(double v) {
  return number_text(std::round(v * 1e9) / 1e9);
}

// The longest whole-µs steps that divide `period_us` and are at most `max_s`: "0.0025, 0.002, ...".
std::string steps_dividing(int64_t period_us, double max_s) {
  std::string out;
  int shown = 0;
  for (int64_t n = 1; n <= period_us && shown < 5; ++n) {
    const double dt_s = static_cast<double>(period_us / n) / 1e6;
    if (period_us % n != 0 || dt_s > max_s) continue;
    out.append(shown++ ? ", " : "").append(number_text(dt_s));
  }
  return out + ", ...";
}

// The step must divide `period_us` (the periods of what runs periodically) into whole steps.
void check_divides(const Scenario& s, int64_t period_us, const std::string& what) {
  const double n = static_cast<double>(period_us) / 1e6 / s.timestep_s;
  if (std::abs(n - std::round(n)) <= 1e-6 && n >= 1.0 - 1e-6) return;
  fail_at(s, s.timestep_line, "timestep_s",
          number_text(s.timestep_s) + " s does not divide " + what + " into whole steps: allowed " +
              steps_dividing(period_us, 1.0));
}

// Every link's mass and inertia times `scale` (the centres of mass stay).
ModelSpec scaled_link_masses(const ModelSpec& model, const std::optional<double>& scale) {
  if (!scale) return model;
  ModelSpec out = model;
  for (LinkSpec& l : out.links) {
    l.mass_kg *= *scale;
    l.inertia_kgm2 *= *scale;
  }
  return out;
}

// The servo and sensor draws on the twin's parameters: stall torque (the winding resistance
// follows, as for a weak servo: no-load speed kept), deadband, noise sigmas.
void apply_variation(const Scenario& s, TwinParams& p) {
  const ModelVariation& v = s.randomize.variation;
  for (ServoParams& servo : p.servo) {
    if (v.servo_torque_scale) {
      servo.stall_torque_Nm *= *v.servo_torque_scale;
      const MotorConstants m =
          derive_motor_constants(servo.stall_torque_Nm, servo.no_load_speed_radps, servo.nominal_voltage_V);
      servo.torque_constant_Nm_per_A = m.torque_constant_Nm_per_A;
      servo.winding_resistance_ohm = m.winding_resistance_ohm;
    }
    if (v.servo_deadband_rad) {
      if (!(*v.servo_deadband_rad < servo.full_drive_error_rad))
        fail_at(s, v.servo_deadband_line, "randomize.servo_deadband_deg",
                "a deadband of " + rounded(*v.servo_deadband_rad * 180.0 / std::numbers::pi) +
                    " deg is not below the servos' full-drive error of " +
                    rounded(servo.full_drive_error_rad * 180.0 / std::numbers::pi) + " deg (the model's <servo_type>)");
      servo.deadband_rad = *v.servo_deadband_rad;
    }
  }
  if (v.sensor_noise_scale) {
    const double k = *v.sensor_noise_scale;
    p.imu.accel_noise_mps2 *= k;
    p.imu.gyro_noise_radps *= k;
    p.imu.orientation_noise_rad *= k;
    for (PotParams& pot : p.pot) pot.noise_rad *= k;
    p.current_sensor.noise_A *= k;
  }
}

}  // namespace

void check_telemetry_size(const Scenario& s, size_t columns, double rate_Hz) {
  const double rows = std::floor(s.duration_s * rate_Hz) + 1.0;
  const double bytes = rows * static_cast<double>(columns) * kTelemetryBytesPerValue;
  if (bytes <= kMaxTelemetryBytes || s.telemetry_allow_large) return;
  char size[64];
  std::snprintf(size, sizeof size, "%.3g GB (%.0f rows x %zu columns x ~%.0f bytes)", bytes * 1e-9, rows, columns,
                kTelemetryBytesPerValue);
  fail_at(
      s, s.telemetry_line > 0 ? s.telemetry_line : s.duration_line, s.telemetry_line > 0 ? "telemetry" : "duration_s",
      std::string("telemetry.csv would be about ") + size + ", above the " + number_text(kMaxTelemetryBytes * 1e-9) +
          " GB limit: lower duration_s or telemetry.rate_Hz, or set telemetry: {allow_large: true}");
}

int64_t steps_of(double period_s, double dt_s, const Scenario& s, const std::string& what) {
  const double n = period_s / dt_s;
  const auto steps = static_cast<int64_t>(std::llround(n));
  if (steps < 1 || std::abs(n - static_cast<double>(steps)) > 1e-6)
    throw ScenarioError(s.path + ": " + what + " (" + std::to_string(1.0 / period_s) +
                        " Hz) is not the physics rate divided by a whole number");
  return steps;
}

std::vector<double> resolve_joint_values(const ModelSpec& model, const std::vector<JointValue>& rules,
                                         const std::vector<double>& fallback, const std::string& path) {
  std::vector<double> out = fallback;
  for (const JointValue& rule : rules) {
    bool any = false;
    for (size_t j = 0; j < model.joints.size(); ++j) {
      const JointSpec& js = model.joints[j];
      if (!moving(js) || !matches(rule.pattern, js.name)) continue;
      if (rule.angular == (js.type == JointType::kPrismatic))
        throw ScenarioError(path + ":" + std::to_string(rule.line) + ": joint pattern '" + rule.pattern + "' matches " +
                            to_string(js.type) + " joint '" + js.name + "': use " +
                            (rule.angular ? "a _m key for prismatic joints" : "a _deg key for revolute joints"));
      out[j] = rule.value;
      any = true;
    }
    if (!any)
      throw ScenarioError(path + ":" + std::to_string(rule.line) + ": joint pattern '" + rule.pattern +
                          "' matches no moving joint of model '" + model.name + "'");
  }
  return out;
}

Feet resolve_feet(const Scenario& s, const ModelSpec& model, const TwinSpec* twin) {
  if (s.feet.empty()) return default_feet(model, twin);
  Feet f;
  f.rule = FeetRule::kNamed;
  for (const FootName& name : s.feet) {
    const std::string problem = foot_problem(model, name.link);
    if (!problem.empty()) {
      std::string ends;
      for (int l : collision_end_links(model)) ends += (ends.empty() ? "" : ", ") + model.links[l].name;
      fail_at(s, name.line, "model.feet",
              "link '" + name.link + "' " + problem + " (the model's end links with collision geometry: " + ends + ")");
    }
    f.links.push_back(model.find_link(name.link));
  }
  return f;
}

void JointHold::apply(Robot& robot, std::vector<double>& torque) const {
  for (size_t j = 0; j < target.size(); ++j) {
    if (kp[j] == 0.0 && kd[j] == 0.0) {
      torque[j] = 0.0;
      continue;
    }
    const int ji = static_cast<int>(j);
    double tau = kp[j] * (target[j] - robot.joint_position(ji)) - kd[j] * robot.joint_velocity(ji);
    if (effort[j] > 0.0) tau = std::clamp(tau, -effort[j], effort[j]);
    robot.add_joint_torque(ji, tau);
    torque[j] = tau;
  }
}

ScenarioSim::ScenarioSim(const Scenario& given, const LoadedModel& file, const ExternalControllerFactory& external)
    : scenario_(resolve_randomization(given)) {
  const Scenario& s = scenario_;
  check_payloads(file.spec);
  // The controller's parameters come from the model file; payloads and a link mass draw are
  // unknown to it.
  const ModelSpec model =
      with_payloads(scaled_link_masses(file.spec, s.randomize.variation.link_mass_scale), s.disturbances.payloads);
  check_drive(external);
  const WorldParams wp = build_world();
  joint_torque_.assign(model.joints.size(), 0.0);
  derive_rates();
  std::vector<double> q0 = set_up_controller(file, model, wp, external);
  q0 = resolve_joint_values(model, s.initial_joints, q0, s.path);
  check_initial_joints(model);
  feet_ = resolve_feet(s, model, file.twin ? &*file.twin : nullptr);
  place_robot(model, q0);
  set_hold(model, q0);
  attach_models(external != nullptr);
  check_telemetry_size(s, TelemetryLayout(*this).columns().size(), s.telemetry_rate_Hz);
}

// All payloads together weigh at most kMaxPayloadRatio times the model.
void ScenarioSim::check_payloads(const ModelSpec& model) const {
  const double max_kg = kMaxPayloadRatio * model.total_mass_kg();
  double total_kg = 0.0;
  const ModelVariation& v = scenario_.randomize.variation;
  for (const Payload& p : scenario_.disturbances.payloads) {
    if (p.source.key == "randomize.payload_mass_kg") continue;  // its range's max, below
    total_kg += p.mass_kg;
    if (total_kg > max_kg)
      fail_at(scenario_, p.source.line, p.source.key + ".mass_kg",
              number_text(p.mass_kg) +
                  (total_kg > p.mass_kg ? " (payloads in all " + number_text(total_kg) + ")" : "") +
                  " is outside (0, " + number_text(max_kg) + "] kg: at most " + number_text(kMaxPayloadRatio) +
                  " times the model's " + number_text(model.total_mass_kg()) + " kg");
  }
  // A randomized payload: the range's max with the others, so that no seed can break the cap.
  if (v.payload_max_kg && total_kg + *v.payload_max_kg > max_kg)
    fail_at(scenario_, v.payload_line, "randomize.payload_mass_kg",
            "max " + number_text(*v.payload_max_kg) +
                (total_kg > 0.0 ? " (payloads in all " + number_text(total_kg + *v.payload_max_kg) + ")" : "") +
                " is above " + number_text(max_kg) + " kg: at most " + number_text(kMaxPayloadRatio) +
                " times the model's " + number_text(model.total_mass_kg()) + " kg");
}

// Joint values the file gives lie within the joints' limits.
void ScenarioSim::check_initial_joints(const ModelSpec& model) const {
  for (const JointValue& rule : scenario_.initial_joints)
    for (const JointSpec& j : model.joints) {
      if (!moving(j) || !j.has_position_limits || !matches(rule.pattern, j.name)) continue;
      constexpr double kTolerance = 1e-6;  // rad or m: limits are often written to 7 digits
      if (rule.value >= j.lower - kTolerance && rule.value <= j.upper + kTolerance) continue;
      const double unit = rule.angular ? 180.0 / std::numbers::pi : 1.0;
      char limits[64];
      std::snprintf(limits, sizeof limits, "[%.6g, %.6g] %s", j.lower * unit, j.upper * unit,
                    rule.angular ? "deg" : "m");
      fail_at(scenario_, rule.line,
              std::string("initial.") + (rule.angular ? "joints_deg." : "joints_m.") + rule.pattern,
              rounded(rule.value * unit) + " is outside joint '" + j.name + "''s limits " + limits);
    }
}

void ScenarioSim::check_drive(const ExternalControllerFactory& external) const {
  if (external && scenario_.drive != Drive::kController)
    throw ScenarioError(scenario_.path + ": firmware-in-the-loop needs the controller drive (a gamepad section)");
}

// The world: physics settings, the ground and the scenario's terrain.
WorldParams ScenarioSim::build_world() {
  const Scenario& s = scenario_;
  WorldParams wp;
  wp.timestep_s = s.timestep_s;
  wp.ground_plane = s.terrain.ground_plane;
  wp.ground_friction = s.terrain.ground_friction;
  if (s.contact_model)
    wp.contact_model = *s.contact_model == PawContact::kCompliant ? ContactModel::kCompliant : ContactModel::kSolver;
  world_ = std::make_unique<World>(wp);
  try {
    world_->add_terrain(s.terrain);
  } catch (const std::invalid_argument& e) {
    throw ScenarioError(s.path + ": terrain: " + e.what());
  }
  return wp;
}

// Rates of the tick that do not depend on the model.
void ScenarioSim::derive_rates() {
  const Scenario& s = scenario_;
  rates_.dt_us = static_cast<uint64_t>(std::llround(s.timestep_s * 1e6));
  if (std::abs(static_cast<double>(rates_.dt_us) - s.timestep_s * 1e6) > 1e-6)
    throw ScenarioError(s.path + ": timestep_s must be a whole number of microseconds");
}

// HyperDog's actuator and sensor models and the controller, when the model file has them;
// returns the initial joint positions (the controller's first command, else zeros).
std::vector<double> ScenarioSim::set_up_controller(const LoadedModel& file, const ModelSpec& model,
                                                   const WorldParams& wp, const ExternalControllerFactory& external) {
  const Scenario& s = scenario_;
  std::vector<double> q0(model.joints.size(), 0.0);
  if (!(s.actuator_models && file.twin)) {
    const ModelVariation& v = s.randomize.variation;
    if (!v.twin_key.empty())
      fail_at(s, v.twin_line, "randomize." + v.twin_key,
              "needs the actuator and sensor models of a <twin> element (" + model.path +
                  (s.actuator_models ? " has none)" : ": model.actuator_models is false)"));
    if (s.drive == Drive::kController)
      throw ScenarioError(s.path + ": the controller drive needs the actuator models of a <twin> element (" +
                          model.path + (s.actuator_models ? " has none)" : ": model.actuator_models is false)"));
    return q0;
  }
  controller::ControllerParams cp = controller_params_from(file.spec, *file.twin);
  model_params_ = cp;
  // Over the model-derived parameters: the scenario's switches, then its parameters and
  // the command line's (in the order the scenario lists them), then the rules between fields.
  if (!s.body_lean) {  // the walk gait without its balance shift and sideways lean
    cp.gait.balance_shift_x_m = 0.0f;
    cp.gait.walk_lean_m = 0.0f;
  }
  cp.feedback.attitude_enabled = s.attitude_feedback;
  apply_params(s.controller_params, cp, s.path + ": controller parameters");
  params_ = cp;
  // The step divides what runs periodically into whole steps: the controller (controller
  // drive, every 1 ms), the IMU's samples and the PWM frame (every 20 ms); and is short enough
  // for the paw springs.
  const bool control = s.drive == Drive::kController;
  const int64_t imu_us = std::llround(1e6 / file.twin->imu.rate_Hz);
  int64_t period_us = std::gcd(int64_t{20000}, imu_us);
  std::string periods = "the IMU's " + rounded(static_cast<double>(imu_us) / 1e6) + " s and the PWM frame's 0.02 s";
  if (control) {
    period_us = std::gcd(period_us, static_cast<int64_t>(cp.control_period_us));
    periods = "the controller's period " + rounded(cp.control_period_us / 1e6) + " s, " + periods;
  }
  check_divides(s, period_us, periods);
  try {
    twin_params_ = make_twin_params(model, *file.twin, wp);
  } catch (const PawTimestepError& e) {
    fail_at(s, s.timestep_line, "timestep_s",
            number_text(s.timestep_s) + " s is too long for the actuator models' paw springs (" + e.what() +
                "): allowed " + steps_dividing(period_us, e.max_dt_s * (1.0 - 1e-12)));
  }
  apply_variation(s, *twin_params_);
  calibration_ = cp.servo;
  rates_.pwm_steps = steps_of(0.020, s.timestep_s, s, "the 50 Hz servo PWM");
  const ModelVariation& v = s.randomize.variation;
  if (v.pwm_phase_steps) {
    if (external)
      fail_at(s, v.pwm_phase_line, "randomize.pwm_phase_ms",
              "the firmware in the loop sets its own PWM phase: drop the range for --firmware");
    rates_.pwm_phase_steps = *v.pwm_phase_steps;
  }
  if (s.drive != Drive::kController) return q0;

  controller_ = std::make_unique<Controller>();
  controller_->params = cp;
  controller::init(controller_->params, controller_->state);
  rates_.control_steps = steps_of(cp.control_period_us * 1e-6, s.timestep_s, s, "the controller rate");
  rates_.message_steps = steps_of(1.0 / s.gamepad.rate_Hz, s.timestep_s, s, "gamepad.rate_Hz");
  // The initial stance is the controller's own first command (no jump at t = 0).
  controller::ControllerState probe = controller_->state;
  controller::ControllerInput in;
  in.gamepad = s.gamepad.state_at(0.0);
  controller::ControllerOutput out;
  controller::step(controller_->params, probe, in, out);
  for (int c = 0; c < kNumServos; ++c) q0[twin_params_->servo_joint[c]] = out.joint_angle_rad[c];
  if (external) {
    external_ = external(controller_->params, *twin_params_);
    rates_.pwm_phase_steps = external_->pwm_phase_ticks() * rates_.control_steps;
  }
  return q0;
}

// The robot: on the terrain at its initial joints unless a height is given (the highest
// surface under its base and its feet at the start pose).
void ScenarioSim::place_robot(const ModelSpec& model, const std::vector<double>& q0) {
  const Scenario& s = scenario_;
  RobotOptions ro;
  Eigen::Vector3d base = s.base_position_m;
  if (!s.base_height_given) {
    const Eigen::Isometry3d start = pose_from(Eigen::Vector3d(base.x(), base.y(), 0.0), s.base_rpy_rad);
    double ground = world_->terrain_height(base.x(), base.y());
    for (int l : feet_.links) {
      const Eigen::Vector3d p = start * model.link_pose_in_root(l, &q0).translation();
      ground = std::max(ground, world_->terrain_height(p.x(), p.y()));
    }
    if (!std::isfinite(ground)) ground = 0.0;
    base.z() = ground - lowest_contact_z(model, feet_.links, q0) + s.drop_m;
  } else {
    check_above_terrain(model, q0);
  }
  ro.base_pose = pose_from(base, s.base_rpy_rad);
  ro.self_collision = s.self_collision;
  ro.fixed_base = s.fixed_base;
  ro.friction = s.robot_friction;
  robot_ = &world_->add_robot(model, ro);
  for (size_t j = 0; j < q0.size(); ++j) robot_->set_joint_position(static_cast<int>(j), q0[j]);
}

// A given start position: the base origin and the feet not below the terrain under them.
void ScenarioSim::check_above_terrain(const ModelSpec& model, const std::vector<double>& q0) const {
  const Scenario& s = scenario_;
  const std::string key = "initial.base_position_m";
  const Eigen::Vector3d& base = s.base_position_m;
  const double under = world_->terrain_height(base.x(), base.y());
  if (std::isfinite(under) && base.z() < under)
    fail_at(s, s.base_position_line, key,
            "the base at z " + number_text(base.z()) + " m is below the terrain under it (" + number_text(under) +
                " m at x " + number_text(base.x()) + ", y " + number_text(base.y()) + ")");
  // Contact geometry may start at most this deep in the terrain.
  constexpr double kMaxStartDepth_m = 0.005;
  const Eigen::Isometry3d start = pose_from(base, s.base_rpy_rad);
  for (int l : feet_.links)
    for (const ShapeSpec& c : model.links[l].collisions) {
      const Eigen::Vector3d p = start * (model.link_pose_in_root(l, &q0) * c.origin).translation();
      const double low = p.z() - (c.type == ShapeType::kSphere ? c.radius_m : 0.0);
      const double ground = world_->terrain_height(p.x(), p.y());
      if (std::isfinite(ground) && low < ground - kMaxStartDepth_m)
        fail_at(s, s.base_position_line, key,
                "link '" + model.links[l].name + "' starts " + rounded(ground - low) +
                    " m below the terrain under it (more than " + number_text(kMaxStartDepth_m) +
                    " m): raise the base or give drop_m instead");
    }
}

// Hold targets (default: the initial joints) and PD gains for models without servos.
void ScenarioSim::set_hold(const ModelSpec& model, const std::vector<double>& q0) {
  const Scenario& s = scenario_;
  const size_t nj = model.joints.size();
  hold_.target = resolve_joint_values(model, s.joint_targets, q0, s.path);
  hold_.kp.assign(nj, 0.0);
  hold_.kd.assign(nj, 0.0);
  hold_.effort.assign(nj, 0.0);
  for (size_t j = 0; j < nj && !twin_params_; ++j) {
    const JointSpec& js = model.joints[j];
    if (!moving(js)) continue;
    const bool linear = js.type == JointType::kPrismatic;
    hold_.kp[j] = linear ? s.prismatic_kp : s.hold_kp;
    hold_.kd[j] = linear ? s.prismatic_kd : s.hold_kd;
    hold_.effort[j] = js.effort;
  }
}

// The twin's models on the built robot, and the disturbance player.
void ScenarioSim::attach_models(bool external) {
  if (twin_params_) twin_ = std::make_unique<HyperdogTwin>(*twin_params_, *robot_, scenario_.seed);
  disturbances_ = std::make_unique<DisturbancePlayer>(scenario_, *world_, *robot_, twin_.get(), external);
}

void ScenarioSim::apply_hold_pulses() {
  // Joint-space targets -> servo space (knee linkage) -> pulses through the calibration.
  std::array<float, kNumServos> joint{}, pulse{};
  for (int c = 0; c < kNumServos; ++c) joint[c] = static_cast<float>(hold_.target[twin_params_->servo_joint[c]]);
  const std::array<float, kNumServos> servo = controller::servo_from_joint(joint);
  for (int c = 0; c < kNumServos; ++c) pulse[c] = controller::pulse_us_from_servo_angle(calibration_[c], servo[c]);
  twin_->set_pulses(pulse);
}

void ScenarioSim::run_controller() {
  Controller& c = *controller_;
  const double t = static_cast<double>(step_) * scenario_.timestep_s;
  c.input.time_us = static_cast<uint64_t>(step_) * rates_.dt_us;
  c.input.gamepad_message = step_ % rates_.message_steps == 0 && !scenario_.gamepad.link_down(t);
  if (c.input.gamepad_message) c.input.gamepad = scenario_.gamepad.state_at(t);
  if (external_) {
    external_->tick(c.input.time_us, c.input.gamepad_message, c.input.gamepad, *twin_, *robot_);
    return;
  }
  c.input.sensors = twin_->sensors();
  controller::step(c.params, c.state, c.input, c.output);
}

void ScenarioSim::step() {
  // Disturbances, controller and PWM frames when they are due, then actuators, physics, sensors.
  disturbances_->before_step(step_);
  if (controller_ && step_ % rates_.control_steps == 0) run_controller();
  if (twin_) {
    if (step_ >= rates_.pwm_phase_steps && (step_ - rates_.pwm_phase_steps) % rates_.pwm_steps == 0) {
      if (external_) {
        twin_->set_pulses(external_->pulses());
      } else if (controller_) {
        std::array<float, kNumServos> pulse{};
        if (controller_->output.servos_enabled) pulse = controller_->output.pulse_us;
        twin_->set_pulses(pulse);
      } else {
        apply_hold_pulses();
      }
    }
    twin_->apply_actuators();
    const TwinReadout& r = twin_->readout();
    for (int c = 0; c < kNumServos; ++c) joint_torque_[twin_params_->servo_joint[c]] = r.joint_torque_Nm[c];
    for (int l = 0; l < kNumLegs; ++l) joint_torque_[twin_params_->paw_joint[l]] = r.paw_joint_force_N[l];
  } else {
    hold_.apply(*robot_, joint_torque_);
  }
  world_->step();
  if (twin_) twin_->update_sensors();
  ++step_;
}

}  // namespace hyperdog::sim
