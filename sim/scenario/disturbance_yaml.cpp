// The scenario file's `disturbances` list -> Disturbances.

#include "sim/scenario/disturbance_yaml.hpp"

#include <numbers>

#include "sim/model/twin_spec.hpp"  // kNumServos

namespace hyperdog::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

Eigen::Vector3d vector3(YamlMap& m, const std::string& key, const Range& range) {
  const std::vector<double> v = m.numbers(key, 3, range);
  return {v[0], v[1], v[2]};
}

// The time key `t`: in [0, duration_s].
double read_time(YamlMap& m, double duration_s) {
  const double t = m.required_number("t");
  if (t < 0.0) m.fail("t", "must be >= 0");
  if (t > duration_s) m.fail("t", "is after the end of the run (duration_s " + std::to_string(duration_s) + ")");
  return t;
}

// A non-negative number up to `max`, `fallback` when absent.
double non_negative(YamlMap& m, const std::string& key, double fallback, double max, const char* unit) {
  const double v = m.number(key, fallback);
  if (v < 0.0) m.fail(key, "must be >= 0");
  m.check(key, v, {0.0, max, unit});
  return v;
}

const Range kForce{-kMaxForce_N, kMaxForce_N, "N"};
const Range kImpulse{-kMaxImpulse_Ns, kMaxImpulse_Ns, "N·s"};
const Range kOffset{-kMaxOffset_m, kMaxOffset_m, "m"};

// push: {t, force_N, duration_s, point_m} or {t, impulse_Ns, point_m}
Push read_push(YamlMap& m, const Scenario& s) {
  m.allow({"t", "force_N", "duration_s", "impulse_Ns", "point_m"});
  Push p;
  p.t_s = read_time(m, s.duration_s);
  if (m.has("force_N") == m.has("impulse_Ns")) m.fail("force_N", "a push needs exactly one of force_N or impulse_Ns");
  if (m.has("force_N")) {
    p.force_N = vector3(m, "force_N", kForce);
    if (!m.has("duration_s")) m.fail("duration_s", "a force push needs duration_s (an impulse_Ns push needs none)");
    p.duration_s = m.required_number("duration_s");
    if (!(p.duration_s > 0.0)) m.fail("duration_s", "must be positive");
    if (p.t_s + p.duration_s > s.duration_s + 1e-9)
      m.fail("duration_s", "the push ends after the end of the run (duration_s " + std::to_string(s.duration_s) + ")");
  } else {
    if (m.has("duration_s")) m.fail("duration_s", "an impulse_Ns push acts in one physics step: no duration_s");
    p.impulse_Ns = vector3(m, "impulse_Ns", kImpulse);
  }
  if (m.has("point_m")) p.point_m = vector3(m, "point_m", kOffset);
  m.finish();
  return p;
}

// payload: {mass_kg, offset_m}
Payload read_payload(YamlMap& m) {
  m.allow({"mass_kg", "offset_m"});
  Payload p;
  p.mass_kg = m.required_number("mass_kg");
  if (!(p.mass_kg > 0.0)) m.fail("mass_kg", "must be positive");
  m.check("mass_kg", p.mass_kg, {0.0, kMaxPayloadMass_kg, "kg", true});
  if (m.has("offset_m")) p.offset_m = vector3(m, "offset_m", kOffset);
  m.finish();
  return p;
}

// friction: {t, surface, value}
FrictionChange read_friction(YamlMap& m, const Scenario& s) {
  m.allow({"t", "surface", "value"});
  FrictionChange f;
  f.t_s = read_time(m, s.duration_s);
  f.surface = m.string("surface", "*");
  if (f.surface.empty()) m.fail("surface", "must name a terrain surface or be \"*\"");
  f.friction = m.required_number("value");
  if (f.friction < 0.0) m.fail("value", "must be >= 0");
  m.check("value", f.friction, {0.0, kMaxFriction});
  m.finish();
  return f;
}

// servo_fault: {t, servo: channel or joint name, mode: dead|stuck|weak, torque_scale}
ServoFault read_servo_fault(YamlMap& m, const Scenario& s) {
  m.allow({"t", "servo", "mode", "torque_scale"});
  ServoFault f;
  f.t_s = read_time(m, s.duration_s);
  const YAML::Node servo = m.take("servo");
  int channel = -1;
  double number = 0.0;
  if (!servo.IsScalar() || servo.Scalar().empty()) m.fail(servo, "servo", "must be a channel 0..11 or a joint name");
  if (YAML::convert<int>::decode(servo, channel)) {
    if (channel < 0 || channel >= kNumServos)
      m.fail(servo, "servo", "channel must be 0.." + std::to_string(kNumServos - 1) + ", got " + servo.Scalar());
    f.channel = channel;
  } else if (YAML::convert<double>::decode(servo, number)) {
    m.fail(servo, "servo", "must be a channel 0..11 or a joint name, got " + servo.Scalar());
  } else {
    f.joint = servo.Scalar();
  }
  const std::string mode = m.string("mode");
  if (mode == "dead")
    f.kind = ServoFault::Kind::kDead;
  else if (mode == "stuck")
    f.kind = ServoFault::Kind::kStuck;
  else if (mode == "weak")
    f.kind = ServoFault::Kind::kWeak;
  else
    m.fail("mode", "must be dead, stuck or weak, got '" + mode + "'");
  if (f.kind == ServoFault::Kind::kWeak) {
    if (!m.has("torque_scale")) m.fail("torque_scale", "mode weak needs torque_scale in (0, 1)");
    f.torque_scale = m.required_number("torque_scale");
    if (!(f.torque_scale > 0.0 && f.torque_scale < 1.0)) m.fail("torque_scale", "must be in (0, 1)");
  } else if (m.has("torque_scale")) {
    m.fail("torque_scale", "only with mode weak");
  }
  m.finish();
  return f;
}

// imu_fault: {t, mode: stuck|noisy|saturated|drift, gyro_noise_dps, accel_noise_mps2,
// attitude_noise_deg (noisy), gyro_full_scale_dps, accel_full_scale_g (saturated),
// roll_rate_dps, pitch_rate_dps (drift)}
ImuFault read_imu_fault(YamlMap& m, const Scenario& s) {
  m.allow({"t", "mode", "gyro_noise_dps", "accel_noise_mps2", "attitude_noise_deg", "gyro_full_scale_dps",
           "accel_full_scale_g", "roll_rate_dps", "pitch_rate_dps"});
  ImuFault f;
  f.t_s = read_time(m, s.duration_s);
  const std::string mode = m.string("mode");
  if (mode == "stuck")
    f.kind = ImuFault::Kind::kStuck;
  else if (mode == "noisy")
    f.kind = ImuFault::Kind::kNoisy;
  else if (mode == "saturated")
    f.kind = ImuFault::Kind::kSaturated;
  else if (mode == "drift")
    f.kind = ImuFault::Kind::kDrift;
  else
    m.fail("mode", "must be stuck, noisy, saturated or drift, got '" + mode + "'");
  // Keys of one mode only.
  const auto only = [&](ImuFault::Kind kind, const char* name, std::initializer_list<const char*> keys) {
    if (f.kind == kind) return;
    for (const char* key : keys)
      if (m.has(key)) m.fail(key, std::string("only with mode ") + name);
  };
  only(ImuFault::Kind::kSaturated, "saturated", {"gyro_full_scale_dps", "accel_full_scale_g"});
  only(ImuFault::Kind::kDrift, "drift", {"roll_rate_dps", "pitch_rate_dps"});
  if (f.kind == ImuFault::Kind::kSaturated) {
    // Defaults: the MPU-9250's ranges as the firmware sets them up (1000 deg/s, 8 g).
    f.gyro_full_scale_radps = m.number("gyro_full_scale_dps", 1000.0) * kDegToRad;
    m.check("gyro_full_scale_dps", f.gyro_full_scale_radps / kDegToRad, {1.0, kMaxImuGyroFullScale_dps, "deg/s"});
    f.accel_full_scale_mps2 = m.number("accel_full_scale_g", 8.0) * kStandardGravity_mps2;
    m.check("accel_full_scale_g", f.accel_full_scale_mps2 / kStandardGravity_mps2, {0.5, kMaxImuAccelFullScale_g, "g"});
  }
  if (f.kind == ImuFault::Kind::kDrift) {
    const Range rate{-kMaxImuDriftRate_dps, kMaxImuDriftRate_dps, "deg/s"};
    const double roll = m.number("roll_rate_dps", 0.0), pitch = m.number("pitch_rate_dps", 0.0);
    m.check("roll_rate_dps", roll, rate);
    m.check("pitch_rate_dps", pitch, rate);
    if (roll == 0.0 && pitch == 0.0) m.fail("mode", "mode drift needs roll_rate_dps or pitch_rate_dps other than 0");
    f.roll_drift_radps = roll * kDegToRad;
    f.pitch_drift_radps = pitch * kDegToRad;
  }
  if (f.kind == ImuFault::Kind::kNoisy) {
    f.gyro_noise_radps = non_negative(m, "gyro_noise_dps", 0.0, kMaxImuGyroNoise_dps, "deg/s") * kDegToRad;
    f.accel_noise_mps2 = non_negative(m, "accel_noise_mps2", 0.0, kMaxImuAccelNoise_mps2, "m/s^2");
    f.attitude_noise_rad = non_negative(m, "attitude_noise_deg", 0.0, kMaxImuAttitudeNoise_deg, "deg") * kDegToRad;
    if (f.gyro_noise_radps == 0.0 && f.accel_noise_mps2 == 0.0 && f.attitude_noise_rad == 0.0)
      m.fail("mode", "mode noisy needs one of gyro_noise_dps, accel_noise_mps2, attitude_noise_deg > 0");
  } else {
    only(ImuFault::Kind::kNoisy, "noisy", {"gyro_noise_dps", "accel_noise_mps2", "attitude_noise_deg"});
  }
  m.finish();
  return f;
}

}  // namespace

void read_disturbances(YamlMap& top, Scenario& s) {
  if (!top.has("disturbances")) return;
  const YAML::Node list = top.take("disturbances");
  if (!list.IsSequence())
    top.fail(list, "disturbances", "must be a list of {push | payload | friction | servo_fault | imu_fault: {...}}");
  Disturbances& d = s.disturbances;
  for (size_t i = 0; i < list.size(); ++i) {
    // Each entry is a one-key map naming its kind.
    const std::string entry = top.full("disturbances[" + std::to_string(i) + "]");
    YamlMap e(list[i], top.file(), entry);
    const std::string kind =
        e.only_key({"push", "payload", "friction", "servo_fault", "imu_fault"},
                   "an entry needs exactly one of push, payload, friction, servo_fault, imu_fault");
    YamlMap m = e.map(kind);
    const auto with_source = [&](auto v) {
      v.source = {entry + "." + kind, list[i].Mark().line + 1};
      return v;
    };
    if (kind == "push")
      d.pushes.push_back(with_source(read_push(m, s)));
    else if (kind == "payload")
      d.payloads.push_back(with_source(read_payload(m)));
    else if (kind == "friction")
      d.friction_changes.push_back(with_source(read_friction(m, s)));
    else if (kind == "servo_fault")
      d.servo_faults.push_back(with_source(read_servo_fault(m, s)));
    else
      d.imu_faults.push_back(with_source(read_imu_fault(m, s)));
    e.finish();
  }
}

}  // namespace hyperdog::sim
