// Disturbances and faults played into a running simulation.

#include "sim/run/disturbance_player.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/scenario/scenario.hpp"
#include "sim/twin/hyperdog_twin.hpp"

namespace hyperdog::sim {
namespace {

// Inertia of a point mass m at offset d about the origin: m (|d|^2 E - d d^T).
Eigen::Matrix3d point_inertia(double mass_kg, const Eigen::Vector3d& d) {
  return mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

[[noreturn]] void fail(const std::string& path, const DisturbanceSource& at, const std::string& key,
                       const std::string& what) {
  throw ScenarioError(path + ":" + std::to_string(at.line) + ": key '" + at.key + (key.empty() ? "" : "." + key) +
                      "': " + what);
}

ServoFaultMode servo_mode(ServoFault::Kind kind) {
  switch (kind) {
    case ServoFault::Kind::kDead:
      return ServoFaultMode::kDead;
    case ServoFault::Kind::kStuck:
      return ServoFaultMode::kStuck;
    case ServoFault::Kind::kWeak:
      return ServoFaultMode::kWeak;
  }
  return ServoFaultMode::kNone;
}

// The terrain surface names a friction change may use.
std::vector<std::string> surface_names(const TerrainSpec& t) {
  std::vector<std::string> out;
  if (t.ground_plane) out.push_back(t.ground_surface);
  for (const TerrainBox& b : t.boxes) out.push_back(b.surface);
  for (const TerrainGrid& g : t.grids) out.push_back(g.surface);
  return out;
}

}  // namespace

ModelSpec with_payloads(const ModelSpec& model, const std::vector<Payload>& payloads) {
  if (payloads.empty()) return model;
  ModelSpec out = model;
  LinkSpec& root = out.links.at(0);
  // Mass and centre of mass, in the root link frame.
  double mass = root.has_inertial ? root.mass_kg : 0.0;
  Eigen::Vector3d moment =
      root.has_inertial ? Eigen::Vector3d(mass * root.inertial_origin.translation()) : Eigen::Vector3d::Zero();
  for (const Payload& p : payloads) {
    if (!(p.mass_kg > 0.0)) throw std::invalid_argument("payload mass must be positive");
    mass += p.mass_kg;
    moment += p.mass_kg * p.offset_m;
  }
  const Eigen::Vector3d com = moment / mass;
  // Inertia about the new COM in the root link's axes: each part's own (rotated) inertia plus
  // its mass at its offset from the COM.
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  if (root.has_inertial) {
    const Eigen::Matrix3d r = root.inertial_origin.linear();
    inertia +=
        r * root.inertia_kgm2 * r.transpose() + point_inertia(root.mass_kg, root.inertial_origin.translation() - com);
  }
  for (const Payload& p : payloads) inertia += point_inertia(p.mass_kg, p.offset_m - com);
  root.has_inertial = true;
  root.mass_kg = mass;
  root.inertial_origin = Eigen::Isometry3d::Identity();
  root.inertial_origin.translation() = com;
  root.inertia_kgm2 = 0.5 * (inertia + inertia.transpose());
  return out;
}

DisturbancePlayer::DisturbancePlayer(const Scenario& s, World& world, Robot& robot, HyperdogTwin* twin,
                                     bool firmware_in_loop)
    : d_(s.disturbances), world_(world), robot_(robot), twin_(twin) {
  if (d_.empty()) return;
  const double dt = world.params().timestep_s;
  const auto step_of = [dt](double t_s) { return static_cast<int64_t>(std::llround(t_s / dt)); };

  // Pushes: a start and an end step each, and the force applied in between.
  for (size_t i = 0; i < d_.pushes.size(); ++i) {
    const Push& p = d_.pushes[i];
    const int64_t start = step_of(p.t_s);
    const bool impulse = p.duration_s <= 0.0;
    const int64_t steps = impulse ? 1 : std::max<int64_t>(1, step_of(p.duration_s));
    push_force_.push_back({impulse ? Eigen::Vector3d(p.impulse_Ns / dt) : p.force_N, p.point_m});
    events_.push_back({start, EventType::kPushStart, static_cast<int>(i)});
    events_.push_back({start + steps, EventType::kPushEnd, static_cast<int>(i)});
  }
  active_pushes_.reserve(d_.pushes.size());
  push_lever_m_.assign(d_.pushes.size(), Eigen::Vector3d::Zero());
  push_from_mps_.assign(d_.pushes.size(), Eigen::Vector3d::Zero());

  // Friction changes: the surface must exist in the scenario's terrain.
  const std::vector<std::string> surfaces = surface_names(s.terrain);
  for (size_t i = 0; i < d_.friction_changes.size(); ++i) {
    const FrictionChange& f = d_.friction_changes[i];
    if (surfaces.empty()) fail(s.path, f.source, "surface", "the terrain has no surfaces");
    if (f.surface != "*" && std::find(surfaces.begin(), surfaces.end(), f.surface) == surfaces.end()) {
      std::string known;
      for (const std::string& n : surfaces) known += (known.empty() ? "" : ", ") + n;
      fail(s.path, f.source, "surface", "no terrain surface '" + f.surface + "' (surfaces: " + known + ", or \"*\")");
    }
    events_.push_back({step_of(f.t_s), EventType::kFriction, static_cast<int>(i)});
  }

  // Servo faults: need the twin's servos; a joint name resolves to the channel driving it.
  for (size_t i = 0; i < d_.servo_faults.size(); ++i) {
    ServoFault& f = d_.servo_faults[i];
    if (!twin)
      fail(s.path, f.source, "servo",
           "servo faults need the servo models of a <twin> element (model " + s.model_path +
               (s.actuator_models ? " has none)" : ": model.actuator_models is false)"));
    if (!f.joint.empty()) {
      const ModelSpec& m = robot.model();
      for (int c = 0; c < kNumServos; ++c)
        if (m.joints[twin->params().servo_joint[c]].name == f.joint) f.channel = c;
      if (f.channel < 0) {
        std::string known;
        for (int c = 0; c < kNumServos; ++c) known += (c ? ", " : "") + m.joints[twin->params().servo_joint[c]].name;
        fail(s.path, f.source, "servo", "no servo drives a joint '" + f.joint + "' (" + known + ")");
      }
    }
    events_.push_back({step_of(f.t_s), EventType::kServoFault, static_cast<int>(i)});
  }

  // IMU faults: the twin's IMU (the firmware in the loop reads its own emulated MPU-9250).
  for (size_t i = 0; i < d_.imu_faults.size(); ++i) {
    const ImuFault& f = d_.imu_faults[i];
    if (!twin)
      fail(s.path, f.source, "",
           "IMU faults need the sensor models of a <twin> element (model " + s.model_path +
               (s.actuator_models ? " has none)" : ": model.actuator_models is false)"));
    if (firmware_in_loop)
      fail(s.path, f.source, "",
           "IMU faults act on the twin's IMU model; the firmware in the loop reads its emulated MPU-9250");
    events_.push_back({step_of(f.t_s), EventType::kImuFault, static_cast<int>(i)});
  }

  // In step order; within a step, in the order above (file order within each kind).
  std::stable_sort(events_.begin(), events_.end(), [](const Event& a, const Event& b) { return a.step < b.step; });
}

void DisturbancePlayer::play_events(int64_t step) {
  for (; next_event_ < events_.size() && events_[next_event_].step <= step; ++next_event_) {
    const Event& e = events_[next_event_];
    switch (e.type) {
      case EventType::kPushStart:
        active_pushes_.push_back(e.index);
        break;
      case EventType::kPushEnd:
        active_pushes_.erase(std::find(active_pushes_.begin(), active_pushes_.end(), e.index));
        break;
      case EventType::kFriction: {
        const FrictionChange& f = d_.friction_changes[e.index];
        world_.set_surface_friction(f.surface, f.friction);
        break;
      }
      case EventType::kServoFault: {
        const ServoFault& f = d_.servo_faults[e.index];
        twin_->set_servo_fault(f.channel, servo_mode(f.kind), f.torque_scale);
        break;
      }
      case EventType::kImuFault: {
        const ImuFault& f = d_.imu_faults[e.index];
        ImuFaultParams p;
        switch (f.kind) {
          case ImuFault::Kind::kStuck:
            p.mode = ImuFaultMode::kStuck;
            break;
          case ImuFault::Kind::kNoisy:
            p.mode = ImuFaultMode::kNoisy;
            break;
          case ImuFault::Kind::kSaturated:
            p.mode = ImuFaultMode::kSaturated;
            break;
          case ImuFault::Kind::kDrift:
            p.mode = ImuFaultMode::kDrift;
            break;
        }
        p.accel_noise_mps2 = f.accel_noise_mps2;
        p.gyro_noise_radps = f.gyro_noise_radps;
        p.orientation_noise_rad = f.attitude_noise_rad;
        p.gyro_full_scale_radps = f.gyro_full_scale_radps;
        p.accel_full_scale_mps2 = f.accel_full_scale_mps2;
        p.roll_drift_radps = f.roll_drift_radps;
        p.pitch_drift_radps = f.pitch_drift_radps;
        twin_->set_imu_fault(p);
        break;
      }
    }
  }
}

void DisturbancePlayer::apply_pushes() {
  // Each active push at its base-frame point, moved with the base (next step only); for its
  // work, the point's offset from the base origin and its velocity before the step.
  const Eigen::Isometry3d base = robot_.base_pose();
  const Eigen::Vector3d v = robot_.base_linear_velocity(), w = robot_.base_angular_velocity();
  for (int i : active_pushes_) {
    const PushForce& p = push_force_[i];
    const Eigen::Vector3d point = base * p.point_base_m;
    robot_.add_link_force(-1, p.force_world_N, point);
    push_lever_m_[i] = point - base.translation();
    push_from_mps_[i] = v + w.cross(push_lever_m_[i]);
  }
}

double DisturbancePlayer::push_work_J() const {
  // The base's velocity after the step at the offset the force acted at (the torque it got).
  if (!pushed_) return 0.0;
  const Eigen::Vector3d v = robot_.base_linear_velocity(), w = robot_.base_angular_velocity();
  double work_J = 0.0;
  for (int i : active_pushes_) {
    const Eigen::Vector3d after = v + w.cross(push_lever_m_[i]);
    work_J += push_force_[i].force_world_N.dot(0.5 * (push_from_mps_[i] + after)) * world_.params().timestep_s;
  }
  return work_J;
}

}  // namespace hyperdog::sim
