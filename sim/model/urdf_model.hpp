#pragma once
// A URDF file parsed and validated into a plain, constant model description.
//
// The parser (urdfdom for the standard elements, tinyxml2 for line numbers and structure)
// is generic: nothing here knows about HyperDog. A ModelSpec that exists is complete and
// consistent; every problem is a ModelError naming the file, the line and the element.

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace hyperdog::sim {

enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };
enum class ShapeType { kBox, kCylinder, kSphere, kMesh };

/// One collision or visual primitive, in its link's frame.
struct ShapeSpec {
  ShapeType type = ShapeType::kBox;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // shape frame in link frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();      // full edge lengths (box)
  double radius_m = 0.0;                                     // cylinder, sphere
  double length_m = 0.0;                                     // cylinder, along its z
  std::string mesh_path;                                     // absolute, resolved (mesh)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();      // per-axis scale (mesh)
};

/// A visual element: a shape and its material colour.
struct VisualSpec {
  ShapeSpec shape;
  std::string material;                                        // material name, may be empty
  Eigen::Vector4d rgba = Eigen::Vector4d(0.7, 0.7, 0.7, 1.0);  // colour, 0..1
};

struct LinkSpec {
  std::string name;
  int line = 0;               // line of <link> in the file
  bool has_inertial = false;  // false: massless frame (only valid behind a fixed joint)
  double mass_kg = 0.0;
  Eigen::Isometry3d inertial_origin = Eigen::Isometry3d::Identity();  // COM frame in link frame
  Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();             // about the COM, in inertial-frame axes
  std::vector<ShapeSpec> collisions;
  std::vector<VisualSpec> visuals;
  int parent_joint = -1;          // index into ModelSpec::joints; -1 for the root
  std::vector<int> child_joints;  // in document order
};

struct JointSpec {
  std::string name;
  int line = 0;  // line of <joint> in the file
  JointType type = JointType::kFixed;
  int parent_link = -1;  // index into ModelSpec::links
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // child frame in parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();           // unit, in the child (joint) frame
  bool has_position_limits = false;                          // revolute, prismatic
  double lower = 0.0;                                        // rad or m
  double upper = 0.0;                                        // rad or m
  double effort = 0.0;                                       // N·m or N; 0 = not given
  double velocity = 0.0;                                     // rad/s or m/s; 0 = not given
  double damping = 0.0;                                      // N·m·s/rad or N·s/m
  double friction = 0.0;                                     // N·m or N (Coulomb)
};

/// A whole model. Links are stored in depth-first order from the root (children in
/// document order), so a parent always comes before its children.
struct ModelSpec {
  std::string name;
  std::string path;               // the file it came from (as given)
  std::string directory;          // its folder, for resolving relative paths
  std::vector<LinkSpec> links;    // links[0] is the root
  std::vector<JointSpec> joints;  // in document order

  /// Index of the link or joint with that name, or -1.
  int find_link(const std::string& name) const;
  int find_joint(const std::string& name) const;
  /// Sum of all link masses [kg].
  double total_mass_kg() const;
  /// Mass of a link and everything below it [kg].
  double subtree_mass_kg(int link) const;
  /// Link frame in the root link's frame with every joint at position q (default 0).
  Eigen::Isometry3d link_pose_in_root(int link, const std::vector<double>* q_by_joint = nullptr) const;
};

/// Parses and validates a URDF file. Throws ModelError.
ModelSpec load_urdf(const std::string& path);

/// Parses URDF text; `path` names the source in messages and anchors relative mesh paths.
ModelSpec parse_urdf(const std::string& xml, const std::string& path);

const char* to_string(JointType type);

}  // namespace hyperdog::sim
