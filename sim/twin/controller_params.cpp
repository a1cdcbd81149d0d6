// ModelSpec + TwinSpec -> ControllerParams, and the generated header.

#include "sim/twin/controller_params.hpp"

#include <charconv>
#include <cmath>
#include <numbers>
#include <sstream>

#include "hyperdog/controller/body_planner.hpp"
#include "hyperdog/controller/ik.hpp"
#include "hyperdog/controller/param_table.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

[[noreturn]] void fail(const ModelSpec& m, int line, const std::string& what) {
  throw ModelError(m.path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

const JointSpec& joint_of(const ModelSpec& m, const std::string& name, JointType type, const LegSpec& leg) {
  const int j = m.find_joint(name);
  if (j < 0)
    fail(m, leg.source.line, "leg '" + leg.name + "' names joint '" + name + "', which the model does not have");
  const JointSpec& js = m.joints[j];
  if (js.type != type)
    fail(m, js.line,
         "joint '" + name + "' must be " + to_string(type) + " for the controller (is " + to_string(js.type) + ")");
  return js;
}

bool is_axis(const Eigen::Vector3d& a, const Eigen::Vector3d& unit) {
  return (a - unit).norm() < 1e-9;
}

std::string f(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

std::string d(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

// Fore-aft body shift that puts the centre of mass over the middle of the neutral paw points
// at the start-up height: the model's masses at the joint angles the controller's own IK
// gives there; the shifted body carries everything above the paws with it (one correction).
double balance_shift_x(const ModelSpec& m, const TwinSpec& twin, const controller::ControllerParams& p) {
  std::vector<double> q(m.joints.size(), 0.0);
  double support_x = 0.0;
  for (int i = 0; i < controller::kNumLegs; ++i) {
    const controller::Vec3f n = controller::neutral_paw_m(p, i, p.teleop.default_height_m);
    support_x += n[0] / controller::kNumLegs;
    const controller::LegIkResult ik = controller::leg_ik(p.leg[i], &p.joint_limit[3 * i], n);
    const LegSpec& leg = twin.legs[i];
    q[m.find_joint(leg.hip_joint)] = ik.joint_rad[0];
    q[m.find_joint(leg.upper_joint)] = ik.joint_rad[1];
    q[m.find_joint(leg.lower_joint)] = ik.joint_rad[2];
  }
  double com_x = 0.0;
  for (size_t l = 0; l < m.links.size(); ++l)
    com_x += m.links[l].mass_kg *
             (m.link_pose_in_root(static_cast<int>(l), &q) * m.links[l].inertial_origin).translation().x();
  return support_x - com_x / m.total_mass_kg();
}

}  // namespace

controller::ControllerParams controller_params_from(const ModelSpec& m, const TwinSpec& twin) {
  controller::ControllerParams p;
  if (twin.legs.size() != static_cast<size_t>(controller::kNumLegs))
    fail(m, 0, "the <twin> element must describe 4 legs");
  for (int i = 0; i < controller::kNumLegs; ++i) {
    const LegSpec& leg = twin.legs[i];
    const JointSpec& hip = joint_of(m, leg.hip_joint, JointType::kRevolute, leg);
    const JointSpec& upper = joint_of(m, leg.upper_joint, JointType::kRevolute, leg);
    const JointSpec& lower = joint_of(m, leg.lower_joint, JointType::kRevolute, leg);
    const JointSpec& paw = joint_of(m, leg.paw_joint, JointType::kPrismatic, leg);
    // The shape the analytic IK assumes: hip about x from the root, pitch joints about ±y,
    // links along -z, no rotated origins.
    if (hip.parent_link != 0 || !is_axis(hip.axis, Eigen::Vector3d::UnitX()))
      fail(m, hip.line, "joint '" + hip.name + "': the controller needs a hip on the root link about +x");
    const double sign = upper.axis.y() > 0 ? 1.0 : -1.0;
    for (const JointSpec* j : {&upper, &lower})
      if (!is_axis(j->axis, sign * Eigen::Vector3d::UnitY()))
        fail(m, j->line, "joint '" + j->name + "': the controller needs the upper and knee axes along the same ±y");
    for (const JointSpec* j : {&hip, &upper, &lower, &paw})
      if (!j->origin.linear().isIdentity(1e-9))
        fail(m, j->line, "joint '" + j->name + "': the controller needs unrotated joint origins");
    controller::LegGeometry& g = p.leg[i];
    const Eigen::Vector3d h = hip.origin.translation();
    g.hip_pos_body_m = {static_cast<float>(h.x()), static_cast<float>(h.y()), static_cast<float>(h.z())};
    g.hip_link_m = static_cast<float>(upper.origin.translation().y());
    g.upper_m = static_cast<float>(-lower.origin.translation().z());
    g.lower_m = static_cast<float>(-paw.origin.translation().z());
    g.pitch_axis_sign = static_cast<float>(sign);
    const JointSpec* joints[3] = {&hip, &upper, &lower};
    for (int k = 0; k < 3; ++k)
      p.joint_limit[3 * i + k] = {static_cast<float>(joints[k]->lower), static_cast<float>(joints[k]->upper)};
  }
  p.neutral_x_front_m = static_cast<float>(twin.gait.neutral_x_front_m);
  p.neutral_x_back_m = static_cast<float>(twin.gait.neutral_x_back_m);
  // Calibration per channel, in servo space.
  if (twin.servos.size() != static_cast<size_t>(controller::kNumJoints))
    fail(m, 0, "the <twin> element must list 12 servos");
  for (int c = 0; c < controller::kNumJoints; ++c) {
    const ServoSpec& s = twin.servos[c];
    controller::ServoCalibration& cal = p.servo[c];
    cal.center_us = static_cast<float>(s.center_us);
    cal.us_per_rad = static_cast<float>(s.us_per_deg / kDegToRad);
    cal.center_rad = static_cast<float>(s.center_deg * kDegToRad);
    cal.direction = static_cast<float>(s.direction);
    cal.min_us = static_cast<float>(s.min_us);
    cal.max_us = static_cast<float>(s.max_us);
  }
  if (!twin.servo_types.empty())
    p.feedback.servo_idle_current_A = static_cast<float>(twin.servo_types[0].idle_current_A);
  p.gait.balance_shift_x_m = static_cast<float>(balance_shift_x(m, twin, p));
  // Leg odometry's rolling paw: the first paw link's collision sphere.
  const int paw_link = twin.legs.empty() ? -1 : m.find_link(twin.legs[0].paw_link);
  if (paw_link >= 0)
    for (const ShapeSpec& s : m.links[paw_link].collisions)
      if (s.type == ShapeType::kSphere) {
        p.velocity.paw_radius_m = static_cast<float>(s.radius_m);
        break;
      }
  return p;
}

LegMassModel leg_masses_from(const ModelSpec& m, const TwinSpec& twin) {
  LegMassModel out;
  out.body_kg = m.links[0].mass_kg;
  for (size_t i = 0; i < twin.legs.size(); ++i) {
    const LegSpec& leg = twin.legs[i];
    auto child_mass = [&](const std::string& joint) {
      return m.links[m.joints[m.find_joint(joint)].child_link].mass_kg;
    };
    const LegMassModel l{out.body_kg, child_mass(leg.hip_joint), child_mass(leg.upper_joint),
                         child_mass(leg.lower_joint), child_mass(leg.paw_joint)};
    if (i == 0) {
      out = l;
    } else if (l.hip_link_kg != out.hip_link_kg || l.upper_kg != out.upper_kg || l.lower_kg != out.lower_kg ||
               l.paw_kg != out.paw_kg) {
      fail(m, leg.source.line, "leg '" + leg.name + "' has other link masses than leg '" + twin.legs[0].name + "'");
    }
  }
  return out;
}

std::string controller_params_header(const ParamsHeaderInput& in, const LegMassModel& m) {
  const controller::ControllerParams& p = in.model;
  std::ostringstream o;
  o << "// Generated from " << in.model_source
    << (in.params_source.empty() ? "" : " and the parameter file " + in.params_source)
    << " by hyperdog_gen_params. Do not edit: edit the model file"
    << (in.params_source.empty() ? "" : " or the parameter file") << ".\n"
    << "#pragma once\n\n#include \"hyperdog/controller/params.hpp\"\n\n"
    << "/// SHA-256 of the parameter set's canonical text (hyperdog params --dump prints the same).\n"
    << "#define HYPERDOG_PARAMS_SHA256 \"" << in.sha256 << "\"\n\nnamespace hyperdog::model {\n\n"
    << "inline constexpr char kParamsSha256[] = HYPERDOG_PARAMS_SHA256;\n\n"
    << "/// The model-derived controller parameters (and a parameter file's values); everything else\n"
    << "/// keeps its named default.\n"
    << "inline controller::ControllerParams controller_params() {\n  controller::ControllerParams p;\n";
  for (int i = 0; i < controller::kNumLegs; ++i) {
    const controller::LegGeometry& g = p.leg[i];
    o << "  p.leg[" << i << "] = {{" << f(g.hip_pos_body_m[0]) << ", " << f(g.hip_pos_body_m[1]) << ", "
      << f(g.hip_pos_body_m[2]) << "}, " << f(g.hip_link_m) << ", " << f(g.upper_m) << ", " << f(g.lower_m) << ", "
      << f(g.pitch_axis_sign) << "};\n";
  }
  for (int j = 0; j < controller::kNumJoints; ++j)
    o << "  p.joint_limit[" << j << "] = {" << f(p.joint_limit[j].min_rad) << ", " << f(p.joint_limit[j].max_rad)
      << "};\n";
  o << "  p.neutral_x_front_m = " << f(p.neutral_x_front_m) << ";\n  p.neutral_x_back_m = " << f(p.neutral_x_back_m)
    << ";\n";
  for (int c = 0; c < controller::kNumJoints; ++c) {
    const controller::ServoCalibration& s = p.servo[c];
    o << "  p.servo[" << c << "] = {" << f(s.center_us) << ", " << f(s.us_per_rad) << ", " << f(s.center_rad) << ", "
      << f(s.direction) << ", " << f(s.min_us) << ", " << f(s.max_us) << "};\n";
  }
  o << "  p.feedback.servo_idle_current_A = " << f(p.feedback.servo_idle_current_A) << ";\n";
  o << "  p.gait.balance_shift_x_m = " << f(p.gait.balance_shift_x_m) << ";\n";
  o << "  p.velocity.paw_radius_m = " << f(p.velocity.paw_radius_m) << ";\n";
  // The parameter file's values, where they differ from the model's.
  for (const controller::ParamDesc& e : controller::kParamTable) {
    const double v = controller::param_value(e, in.params);
    if (v == controller::param_value(e, in.model)) continue;
    o << "  p." << e.member << " = ";
    if (e.type == controller::ParamType::kBool)
      o << (v != 0.0 ? "true" : "false");
    else if (e.type == controller::ParamType::kUint32)
      o << static_cast<uint32_t>(v) << "u";
    else
      o << f(static_cast<float>(v));
    o << ";  // " << e.name << "\n";
  }
  o << "  return p;\n}\n\n"
    << "/// Link masses [kg]: body, and per leg hip link, upper, lower, paw (all legs alike).\n"
    << "struct LegMasses {\n  double body_kg, hip_link_kg, upper_kg, lower_kg, paw_kg;\n};\n"
    << "inline constexpr LegMasses kLegMasses{" << d(m.body_kg) << ", " << d(m.hip_link_kg) << ", " << d(m.upper_kg)
    << ", " << d(m.lower_kg) << ", " << d(m.paw_kg) << "};\n\n}  // namespace hyperdog::model\n";
  return o.str();
}

}  // namespace hyperdog::sim
