// The model file as MuJoCo's MJCF text.

#include "sim/mujoco/mjcf.hpp"

#include <cmath>
#include <cstdio>

#include "sim/actuators/actuator_params.hpp"
#include "sim/actuators/paw_spring.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

// A number as MJCF text: 12 significant digits (the URDF's are fewer).
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v == 0.0 ? 0.0 : v);
  return buf;
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

// pos="..." quat="w x y z" of a frame.
std::string frame_attrs(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  return "pos=\"" + vec(t.translation()) + "\" quat=\"" + num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " +
         num(q.z()) + "\"";
}

// What a joint carries besides its URDF dynamics: a servo's gear friction, a paw's spring.
struct JointExtras {
  double frictionloss = 0.0;       // added Coulomb friction [N·m or N]
  bool paw = false;                // the joint is a <paw> spring
  double stiffness_N_per_m = 0.0;  // paw spring rate
  double springref_m = 0.0;        // where the spring force is zero (beyond the preload stop)
  double damping_Ns_per_m = 0.0;   // paw damping (replaces the URDF's)
};

class Writer {
 public:
  Writer(const LoadedModel& file, const MjcfOptions& o) : m_(file.spec), o_(o) {
    extras_.assign(m_.joints.size(), JointExtras{});
    if (file.twin) bind_twin(*file.twin);
  }

  Mjcf write() {
    std::string& x = out_.xml;
    x += "<mujoco model=\"" + m_.name + "\">\n";
    x += "  <!-- Written by hyperdog_bench_vs_mujoco from " + m_.path + " (sim/mujoco/README.md)" +
         (o_.friction_loss ? "" : "; joint and servo friction are applied by the benchmark as explicit forces") +
         " -->\n";
    x += "  <compiler angle=\"radian\" coordinate=\"local\" inertiafromgeom=\"false\"/>\n";
    x += "  <option timestep=\"" + num(o_.timestep_s) + "\" gravity=\"" + vec(o_.gravity_mps2) +
         "\" integrator=\"Euler\" solver=\"" + o_.solver + "\" cone=\"" + o_.cone + "\" iterations=\"" +
         std::to_string(o_.iterations) + "\" tolerance=\"" + num(o_.tolerance) + "\"/>\n";
    x += "  <default>\n";
    x += "    <joint solreflimit=\"" + num(o_.limit_timeconst_s) + " 1\"/>\n";
    // Robot geoms (contype 1, conaffinity 2) meet the ground (2, 1), never each other.
    const double mu = o_.ground_friction * o_.robot_friction;  // Bullet multiplies the two
    x += "    <geom contype=\"1\" conaffinity=\"2\" condim=\"3\" friction=\"" + num(mu) + " 0 0\" solref=\"" +
         num(o_.contact_timeconst_s) + " 1\"/>\n";
    x += "  </default>\n";
    x += "  <worldbody>\n";
    x += "    <geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"2\" conaffinity=\"1\"/>\n";
    body(0, o_.base_pose, 4);
    x += "  </worldbody>\n";
    if (!tendons_.empty()) x += "  <tendon>\n" + tendons_ + "  </tendon>\n";
    if (!actuators_.empty()) x += "  <actuator>\n" + actuators_ + "  </actuator>\n";
    if (!o_.start_joints.empty()) {
      // qpos in MuJoCo's order: the free joint (position, quaternion w x y z), then the joints as written.
      const Eigen::Quaterniond q(o_.base_pose.linear());
      x += "  <keyframe>\n    <key name=\"start\" qpos=\"" + vec(o_.base_pose.translation()) + " " + num(q.w()) + " " +
           num(q.x()) + " " + num(q.y()) + " " + num(q.z()) + start_qpos_ + "\"/>\n  </keyframe>\n";
    }
    x += "</mujoco>\n";
    return out_;
  }

 private:
  int joint_index(const std::string& name, const SpecSource& where) const {
    const int j = m_.find_joint(name);
    if (j < 0) throw ModelError(where.prefix() + ": joint '" + name + "' is not in the URDF");
    return j;
  }

  // Servos: a position actuator each with the servo's linear-band stiffness, back-EMF damping
  // and stall torque; paws: spring, preload and the damping the twin applies.
  void bind_twin(const TwinSpec& twin) {
    const auto servos = servo_params_from(twin);
    for (int c = 0; c < kNumServos; ++c) {
      const ServoSpec& s = twin.servos[c];
      const ServoParams& p = servos[c];
      // Linear band: drive (|e| - deadband) / (full - deadband) of the stall torque; the motor's
      // back-EMF damping kt^2 / R (sim/actuators/servo.hpp).
      const double kp_Nm_per_rad = o_.servo_gain_scale * p.stall_torque_Nm / (p.full_drive_error_rad - p.deadband_rad);
      const double kv_Nms_per_rad =
          o_.servo_gain_scale * p.torque_constant_Nm_per_A * p.torque_constant_Nm_per_A / p.winding_resistance_ohm;
      const int j = joint_index(s.joint, s.source);
      std::string target = "joint=\"" + s.joint + "\"";
      if (s.linkage == Linkage::kKnee) {
        // The knee servo turns upper + knee (sim/actuators/linkage.hpp): a fixed tendon.
        joint_index(s.upper_joint, s.source);
        const std::string tendon = mjcf_servo_actuator_name(s.joint);
        tendons_ += "    <fixed name=\"" + tendon + "\" frictionloss=\"" +
                    num(o_.friction_loss ? p.gear_friction_Nm : 0.0) + "\">\n";
        tendons_ += "      <joint joint=\"" + s.upper_joint + "\" coef=\"1\"/>\n";
        tendons_ += "      <joint joint=\"" + s.joint + "\" coef=\"1\"/>\n    </fixed>\n";
        target = "tendon=\"" + tendon + "\"";
      } else {
        extras_[j].frictionloss += p.gear_friction_Nm;
      }
      actuators_ += "    <general name=\"" + mjcf_servo_actuator_name(s.joint) + "\" " + target +
                    " gaintype=\"fixed\" gainprm=\"" + num(kp_Nm_per_rad) + "\" biastype=\"affine\" biasprm=\"0 " +
                    num(-kp_Nm_per_rad) + " " + num(-kv_Nms_per_rad) +
                    "\" ctrllimited=\"false\" forcelimited=\"true\" " + "forcerange=\"" + num(-p.stall_torque_Nm) +
                    " " + num(p.stall_torque_Nm) + "\"/>\n";
      ++out_.servo_actuators;
    }
    for (const PawSpec& paw : twin.paws) {
      const int j = joint_index(paw.joint, paw.source);
      const JointSpec& js = m_.joints[j];
      if (js.type != JointType::kPrismatic)
        throw ModelError(paw.source.prefix() + ": joint '" + paw.joint + "' must be prismatic");
      // The damping the twin applies: capped for the paw's reduced mass against its lower leg
      // at this step (as make_twin_params computes it, sim/twin/hyperdog_twin.cpp).
      const double m_paw = m_.links[js.child_link].mass_kg, m_leg = m_.links[js.parent_link].mass_kg;
      const PawParams pp = paw_params_from(paw, m_paw * m_leg / (m_paw + m_leg), o_.timestep_s);
      JointExtras& e = extras_[j];
      e.paw = true;
      e.stiffness_N_per_m = pp.stiffness_N_per_m;
      e.springref_m = -pp.preload_N / pp.stiffness_N_per_m;  // k (c - ref) = preload + k c
      e.damping_Ns_per_m = pp.damping_Ns_per_m;
    }
  }

  void joint(int j, int indent) {
    const JointSpec& js = m_.joints[j];
    const JointExtras& e = extras_[j];
    std::string& x = out_.xml;
    x += std::string(indent, ' ') + "<joint name=\"" + js.name + "\" type=\"" +
         (js.type == JointType::kPrismatic ? "slide" : "hinge") + "\" axis=\"" + vec(js.axis) + "\"";
    if (js.has_position_limits && js.type != JointType::kContinuous)
      x += " limited=\"true\" range=\"" + num(js.lower) + " " + num(js.upper) + "\"";
    else
      x += " limited=\"false\"";
    const double damping = e.paw ? e.damping_Ns_per_m : js.damping;
    const double friction = o_.friction_loss ? js.friction + e.frictionloss : 0.0;
    x += " damping=\"" + num(damping) + "\" frictionloss=\"" + num(friction) + "\"";
    if (e.paw) x += " stiffness=\"" + num(e.stiffness_N_per_m) + "\" springref=\"" + num(e.springref_m) + "\"";
    x += "/>\n";
    ++out_.moving_joints;
    if (static_cast<size_t>(j) < o_.start_joints.size()) start_qpos_ += " " + num(o_.start_joints[j]);
  }

  void geom(const LinkSpec& l, const ShapeSpec& s, int n, int indent) {
    std::string type, size;
    switch (s.type) {
      case ShapeType::kBox:
        type = "box", size = vec(s.box_size_m / 2.0);
        break;
      case ShapeType::kCylinder:
        type = "cylinder", size = num(s.radius_m) + " " + num(s.length_m / 2.0);
        break;
      case ShapeType::kSphere:
        type = "sphere", size = num(s.radius_m);
        break;
      case ShapeType::kMesh:
        out_.notes.push_back("link " + l.name + ": collision mesh " + s.mesh_path + " left out (MJCF without assets)");
        return;
    }
    out_.xml += std::string(indent, ' ') + "<geom name=\"" + l.name + "_collision_" + std::to_string(n) + "\" type=\"" +
                type + "\" size=\"" + size + "\" " + frame_attrs(s.origin) + "/>\n";
  }

  // A link as a body at `pose` in its parent, its joint, inertia, collisions and children.
  void body(int link, const Eigen::Isometry3d& pose, int indent) {
    const LinkSpec& l = m_.links[link];
    const std::string pad(indent, ' ');
    std::string& x = out_.xml;
    x += pad + "<body name=\"" + l.name + "\" " + frame_attrs(pose) + ">\n";
    if (l.parent_joint < 0)
      x += pad + "  <freejoint name=\"" + l.name + "_free\"/>\n";
    else if (m_.joints[l.parent_joint].type != JointType::kFixed)
      joint(l.parent_joint, indent + 2);
    if (l.has_inertial && l.mass_kg > 0.0) {
      // The inertia tensor in the link frame: MuJoCo diagonalizes it itself.
      const Eigen::Matrix3d r = l.inertial_origin.linear();
      const Eigen::Matrix3d i = r * l.inertia_kgm2 * r.transpose();
      x += pad + "  <inertial pos=\"" + vec(l.inertial_origin.translation()) + "\" mass=\"" + num(l.mass_kg) +
           "\" fullinertia=\"" + num(i(0, 0)) + " " + num(i(1, 1)) + " " + num(i(2, 2)) + " " + num(i(0, 1)) + " " +
           num(i(0, 2)) + " " + num(i(1, 2)) + "\"/>\n";
    }
    for (size_t g = 0; g < l.collisions.size(); ++g) geom(l, l.collisions[g], static_cast<int>(g), indent + 2);
    for (int cj : l.child_joints) body(m_.joints[cj].child_link, m_.joints[cj].origin, indent + 2);
    x += pad + "</body>\n";
  }

  const ModelSpec& m_;
  const MjcfOptions& o_;
  std::vector<JointExtras> extras_;  // per ModelSpec joint
  std::string tendons_, actuators_;
  std::string start_qpos_;  // the keyframe's joint positions, in the order the joints are written
  Mjcf out_;
};

}  // namespace

std::string mjcf_servo_actuator_name(const std::string& joint) {
  return joint + "_servo";
}

Mjcf write_mjcf(const LoadedModel& model, const MjcfOptions& options) {
  return Writer(model, options).write();
}

}  // namespace hyperdog::sim
