// Checks models/hyperdog.urdf: urdfdom parses it; masses, inertias, joints and geometry
// match models/README.md and the spec; meshes load through assimp; the <twin> element holds
// a complete servo calibration. Oracles: the spec's numbers, a forward-kinematics walk over
// urdfdom's joint origins, a 2-link IK written here, closed-form inertia checks.

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <array>
#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg_rad = kPi / 180.0;

// Robot numbers from the spec (docs/robot.md) and models/README.md.
constexpr double kTotalMass_kg = 5.0;
constexpr double kLegMass_kg = 0.95;
constexpr double kMassTolerance = 0.01;  // relative
constexpr double kHipX_m = 0.175;
constexpr double kHipY_m = 0.066;
constexpr double kHipLink_m = 0.104;
constexpr double kUpper_m = 0.150;
constexpr double kLower_m = 0.150;
constexpr double kPawRadius_m = 0.020;
constexpr double kPawTravel_m = 0.010;
constexpr double kPawForceAtStop_N = 248.0;
constexpr double kServoTorque_Nm = 7.0;
constexpr double kServoSpeed_radps = 60.0 * kDeg_rad / 0.15;

// Legs in project order; s = +1 left, f = +1 front.
constexpr std::array<const char*, 4> kLegs{"FR", "FL", "BR", "BL"};
constexpr std::array<double, 4> kSide{-1, 1, -1, 1};
constexpr std::array<double, 4> kFront{1, 1, -1, -1};

const std::string kModelDir = HYPERDOG_MODEL_DIR;
const std::string kUrdfPath = kModelDir + "/hyperdog.urdf";

// The model, parsed once (null if urdfdom rejects the file).
urdf::ModelInterfaceSharedPtr model() {
  static const urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(kUrdfPath);
  return m;
}

std::string leg_name(int leg, const char* part) {
  return std::string(kLegs[leg]) + part;
}

// Rigid transform of a urdfdom pose (quaternion stored x, y, z, w).
Eigen::Isometry3d to_iso(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translate(Eigen::Vector3d(p.position.x, p.position.y, p.position.z));
  t.rotate(Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z));
  return t;
}

// Pose of a link in the root frame: walks parent joints, origin then joint motion.
Eigen::Isometry3d link_in_root(const urdf::ModelInterface& m, const std::string& link,
                               const std::map<std::string, double>& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  urdf::LinkConstSharedPtr l = m.getLink(link);
  while (l && l->parent_joint) {
    const urdf::Joint& j = *l->parent_joint;
    const auto it = q.find(j.name);
    const double qj = it == q.end() ? 0.0 : it->second;
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      motion.rotate(Eigen::AngleAxisd(qj, axis.normalized()));
    } else if (j.type == urdf::Joint::PRISMATIC) {
      motion.translate(qj * axis);
    }
    t = to_iso(j.parent_to_joint_origin_transform) * motion * t;
    l = m.getLink(j.parent_link_name);
  }
  return t;
}

// Physical inertia: symmetric positive definite, principal moments obey the triangle
// inequality. Returns an empty string when fine, else the reason.
std::string inertia_problem(const urdf::Inertial& in) {
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Vector3d p = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
  if (p.minCoeff() <= 0.0) return "not positive definite";
  const double slack = 1e-12;
  for (int k = 0; k < 3; ++k) {
    if (p[k] > p[(k + 1) % 3] + p[(k + 2) % 3] + slack) return "violates triangle inequality";
  }
  return "";
}

// Signed volume of a triangulated assimp mesh (positive: closed, outward normals), m^3.
double signed_volume_m3(const aiMesh& mesh) {
  double v = 0.0;
  for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
    const aiFace& face = mesh.mFaces[f];
    if (face.mNumIndices != 3) continue;
    const aiVector3D& a = mesh.mVertices[face.mIndices[0]];
    const aiVector3D& b = mesh.mVertices[face.mIndices[1]];
    const aiVector3D& c = mesh.mVertices[face.mIndices[2]];
    v += (a * (b ^ c)) / 6.0;
  }
  return v;
}

// The <twin> element of the model file (null if missing).
const tinyxml2::XMLElement* twin(tinyxml2::XMLDocument& doc) {
  if (doc.LoadFile(kUrdfPath.c_str()) != tinyxml2::XML_SUCCESS) return nullptr;
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  return robot ? robot->FirstChildElement("twin") : nullptr;
}

// Servo calibration read from a <servo> element.
struct ServoCal {
  double center_us = 0;
  double us_per_deg = 0;
  double center_deg = 0;
  double direction = 0;
  double min_us = 0;
  double max_us = 0;
  double pulse_us(double servo_deg) const { return center_us + direction * us_per_deg * (servo_deg - center_deg); }
};

// Calibration per joint name.
std::map<std::string, ServoCal> servo_cals() {
  tinyxml2::XMLDocument doc;
  std::map<std::string, ServoCal> out;
  const tinyxml2::XMLElement* t = twin(doc);
  if (t == nullptr) return out;
  for (auto* s = t->FirstChildElement("servo"); s; s = s->NextSiblingElement("servo")) {
    ServoCal c;
    c.center_us = s->DoubleAttribute("center_us");
    c.us_per_deg = s->DoubleAttribute("us_per_deg");
    c.center_deg = s->DoubleAttribute("center_deg");
    c.direction = s->DoubleAttribute("direction");
    c.min_us = s->DoubleAttribute("min_us");
    c.max_us = s->DoubleAttribute("max_us");
    out[s->Attribute("joint") ? s->Attribute("joint") : ""] = c;
  }
  return out;
}

// --- The checkers themselves can fail (inline fixtures) ---

TEST(ModelCheckers, InertiaCheckRejectsUnphysicalTensors) {
  urdf::Inertial in;
  in.ixx = 1.0, in.iyy = 1.0, in.izz = 1.5;
  EXPECT_EQ(inertia_problem(in), "");
  in.izz = 2.5;
  EXPECT_EQ(inertia_problem(in), "violates triangle inequality");
  in.izz = 1.0, in.ixy = 1.2;
  EXPECT_EQ(inertia_problem(in), "not positive definite");
}

TEST(ModelCheckers, ForwardKinematicsWalkMatchesHandComputation) {
  // Two links: a revolute joint about z at (1, 0, 0), then a 0.5 m offset along x.
  constexpr char kUrdf[] = R"(<robot name="t">
    <link name="a"/><link name="b"/><link name="c"/>
    <joint name="j1" type="revolute"><parent link="a"/><child link="b"/>
      <origin xyz="1 0 0"/><axis xyz="0 0 1"/>
      <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="j2" type="prismatic"><parent link="b"/><child link="c"/>
      <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
      <limit lower="0" upper="1" effort="1" velocity="1"/></joint>
  </robot>)";
  const auto m = urdf::parseURDF(kUrdf);
  ASSERT_NE(m, nullptr);
  const Eigen::Vector3d p = link_in_root(*m, "c", {{"j1", kPi / 2}, {"j2", 0.25}}).translation();
  EXPECT_NEAR((p - Eigen::Vector3d(1.0, 0.5, 0.25)).norm(), 0.0, 1e-12);
}

TEST(ModelCheckers, SignedVolumeSeesInwardWinding) {
  // Unit right tetrahedron, wound outward, then the same faces flipped.
  const std::string kOutward = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  const std::string kInward = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n";
  for (const auto& [text, sign] : {std::pair{kOutward, 1.0}, std::pair{kInward, -1.0}}) {
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFileFromMemory(text.data(), text.size(), aiProcess_Triangulate, "obj");
    ASSERT_NE(s, nullptr) << importer.GetErrorString();
    ASSERT_EQ(s->mNumMeshes, 1u);
    EXPECT_NEAR(signed_volume_m3(*s->mMeshes[0]), sign / 6.0, 1e-9);
  }
}

// --- The model file ---

TEST(HyperdogUrdf, ParsesWithUrdfdom) {
  const auto m = model();
  ASSERT_NE(m, nullptr) << "urdfdom rejected " << kUrdfPath;
  EXPECT_EQ(m->getName(), "hyperdog");
  ASSERT_NE(m->getRoot(), nullptr);
  EXPECT_EQ(m->getRoot()->name, "base_link");
  EXPECT_EQ(m->links_.size(), 17u);
  EXPECT_EQ(m->joints_.size(), 16u);
}

TEST(HyperdogUrdf, TotalMassIsFiveKilograms) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  double total_kg = 0.0;
  for (const auto& [name, link] : m->links_) {
    ASSERT_NE(link->inertial, nullptr) << name << " has no inertial";
    total_kg += link->inertial->mass;
  }
  EXPECT_NEAR(total_kg, kTotalMass_kg, kMassTolerance * kTotalMass_kg);
}

TEST(HyperdogUrdf, EachLegWeighsPaperValue) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  for (int leg = 0; leg < 4; ++leg) {
    double leg_kg = 0.0;
    for (const char* part : {"_hip_link", "_upper_link", "_lower_link", "_paw_link"}) {
      const auto link = m->getLink(leg_name(leg, part));
      ASSERT_NE(link, nullptr) << leg_name(leg, part);
      ASSERT_NE(link->inertial, nullptr) << leg_name(leg, part);
      leg_kg += link->inertial->mass;
    }
    EXPECT_NEAR(leg_kg, kLegMass_kg, kMassTolerance * kLegMass_kg) << kLegs[leg];
  }
}

TEST(HyperdogUrdf, InertiasArePhysical) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  for (const auto& [name, link] : m->links_) {
    ASSERT_NE(link->inertial, nullptr) << name;
    EXPECT_GT(link->inertial->mass, 0.0) << name;
    EXPECT_EQ(inertia_problem(*link->inertial), "") << name;
  }
}

TEST(HyperdogUrdf, JointsFollowReadmeTable) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  // Expected row of the models/README.md table.
  struct Row {
    const char* joint;
    const char* parent;
    const char* child;
    int type;
    Eigen::Vector3d origin_m;
    Eigen::Vector3d axis;
    double lower;
    double upper;
  };
  for (int leg = 0; leg < 4; ++leg) {
    const double s = kSide[leg];
    const double f = kFront[leg];
    const std::string l = kLegs[leg];
    // clang-format off
    const std::vector<Row> rows{
        {"_hip_joint", "base_link", "_hip_link", urdf::Joint::REVOLUTE,
         {f * kHipX_m, s * kHipY_m, 0}, {1, 0, 0}, -90 * kDeg_rad, 90 * kDeg_rad},
        {"_upper_joint", "_hip_link", "_upper_link", urdf::Joint::REVOLUTE,
         {0, s * kHipLink_m, 0}, {0, 1, 0}, -70 * kDeg_rad, 170 * kDeg_rad},
        {"_lower_joint", "_upper_link", "_lower_link", urdf::Joint::REVOLUTE,
         {0, 0, -kUpper_m}, {0, 1, 0}, 30 * kDeg_rad, 130 * kDeg_rad},
        {"_paw_joint", "_lower_link", "_paw_link", urdf::Joint::PRISMATIC,
         {0, 0, -kLower_m}, {0, 0, 1}, 0.0, kPawTravel_m},
    };
    // clang-format on
    for (const Row& r : rows) {
      const auto j = m->getJoint(l + r.joint);
      ASSERT_NE(j, nullptr) << l + r.joint;
      const std::string parent = r.parent[0] == '_' ? l + r.parent : r.parent;
      EXPECT_EQ(j->parent_link_name, parent) << j->name;
      EXPECT_EQ(j->child_link_name, l + r.child) << j->name;
      EXPECT_EQ(j->type, r.type) << j->name;
      const Eigen::Isometry3d o = to_iso(j->parent_to_joint_origin_transform);
      EXPECT_NEAR((o.translation() - r.origin_m).norm(), 0.0, 1e-9) << j->name;
      EXPECT_TRUE(o.rotation().isIdentity(1e-9)) << j->name;
      EXPECT_NEAR((Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z) - r.axis).norm(), 0.0, 1e-12) << j->name;
      ASSERT_NE(j->limits, nullptr) << j->name;
      EXPECT_NEAR(j->limits->lower, r.lower, 1e-6) << j->name;
      EXPECT_NEAR(j->limits->upper, r.upper, 1e-6) << j->name;
      if (r.type == urdf::Joint::REVOLUTE) {
        EXPECT_DOUBLE_EQ(j->limits->effort, kServoTorque_Nm) << j->name;
        EXPECT_NEAR(j->limits->velocity, kServoSpeed_radps, 0.005) << j->name;
      } else {
        EXPECT_GT(j->limits->effort, kPawForceAtStop_N) << j->name;
        EXPECT_GT(j->limits->velocity, 0.0) << j->name;
      }
      ASSERT_NE(j->dynamics, nullptr) << j->name << " has no <dynamics>";
      EXPECT_GE(j->dynamics->damping, 0.0) << j->name;
      EXPECT_GE(j->dynamics->friction, 0.0) << j->name;
    }
  }
}

TEST(HyperdogUrdf, ZeroPosePawsHangBelowHipLinks) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d hip_m(kFront[leg] * kHipX_m, kSide[leg] * kHipY_m, 0);
    const Eigen::Vector3d expected_m = hip_m + Eigen::Vector3d(0, kSide[leg] * kHipLink_m, -(kUpper_m + kLower_m));
    const Eigen::Vector3d paw_m = link_in_root(*m, leg_name(leg, "_paw_link"), {}).translation();
    EXPECT_NEAR((paw_m - expected_m).norm(), 0.0, 1e-9) << kLegs[leg];
  }
}

TEST(HyperdogUrdf, JointSignsFollowConventions) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  for (int leg = 0; leg < 4; ++leg) {
    const std::string paw = leg_name(leg, "_paw_link");
    const std::string lower = leg_name(leg, "_lower_link");
    const Eigen::Vector3d zero_m = link_in_root(*m, paw, {}).translation();
    // Positive upper-leg angle swings the paw backward.
    const Eigen::Vector3d swung_m = link_in_root(*m, paw, {{leg_name(leg, "_upper_joint"), 0.3}}).translation();
    EXPECT_LT(swung_m.x(), zero_m.x() - 0.05) << kLegs[leg];
    // Standing pose (upper -45 deg, knee +90 deg): knee ahead of the hip, paw behind the knee.
    const std::map<std::string, double> stand{{leg_name(leg, "_upper_joint"), -kPi / 4},
                                              {leg_name(leg, "_lower_joint"), kPi / 2}};
    const Eigen::Vector3d knee_m = link_in_root(*m, lower, stand).translation();
    const Eigen::Vector3d stand_paw_m = link_in_root(*m, paw, stand).translation();
    EXPECT_GT(knee_m.x(), zero_m.x() + 0.1) << kLegs[leg];
    EXPECT_LT(stand_paw_m.x(), knee_m.x() - 0.1) << kLegs[leg];
    EXPECT_NEAR(stand_paw_m.z(), -2 * kUpper_m * std::cos(kPi / 4), 1e-9) << kLegs[leg];
    // Paw compression moves the paw toward the knee.
    const Eigen::Vector3d pressed_m =
        link_in_root(*m, paw, {{leg_name(leg, "_paw_joint"), kPawTravel_m}}).translation();
    EXPECT_NEAR(pressed_m.z() - zero_m.z(), kPawTravel_m, 1e-12) << kLegs[leg];
  }
}

TEST(HyperdogUrdf, CollisionGeometryIsPrimitives) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  for (const auto& [name, link] : m->links_) {
    ASSERT_FALSE(link->collision_array.empty()) << name << " has no collision";
    for (const auto& c : link->collision_array) {
      ASSERT_NE(c->geometry, nullptr) << name;
      EXPECT_NE(c->geometry->type, urdf::Geometry::MESH) << name;
    }
  }
  // Body box about 0.30 x 0.13 x 0.08 m.
  const auto body = std::dynamic_pointer_cast<urdf::Box>(m->getRoot()->collision->geometry);
  ASSERT_NE(body, nullptr);
  EXPECT_NEAR(body->dim.x, 0.30, 0.01);
  EXPECT_NEAR(body->dim.y, 0.13, 0.01);
  EXPECT_NEAR(body->dim.z, 0.08, 0.01);
  for (int leg = 0; leg < 4; ++leg) {
    // Paw: sphere r 0.020 m at the paw link origin.
    const auto paw = m->getLink(leg_name(leg, "_paw_link"));
    ASSERT_NE(paw, nullptr);
    const auto ball = std::dynamic_pointer_cast<urdf::Sphere>(paw->collision->geometry);
    ASSERT_NE(ball, nullptr) << kLegs[leg];
    EXPECT_DOUBLE_EQ(ball->radius, kPawRadius_m);
    EXPECT_NEAR(to_iso(paw->collision->origin).translation().norm(), 0.0, 1e-12);
    // Leg links: cylinders.
    for (const char* part : {"_hip_link", "_upper_link", "_lower_link"}) {
      const auto link = m->getLink(leg_name(leg, part));
      ASSERT_NE(link, nullptr);
      EXPECT_NE(std::dynamic_pointer_cast<urdf::Cylinder>(link->collision->geometry), nullptr) << leg_name(leg, part);
    }
  }
}

TEST(HyperdogUrdf, VisualMeshesExistAndLoad) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  std::set<std::string> files;
  for (const auto& [name, link] : m->links_) {
    ASSERT_FALSE(link->visual_array.empty()) << name << " has no visual";
    for (const auto& v : link->visual_array) {
      const auto mesh = std::dynamic_pointer_cast<urdf::Mesh>(v->geometry);
      ASSERT_NE(mesh, nullptr) << name << ": visuals are meshes";
      EXPECT_EQ(mesh->scale.x * mesh->scale.y * mesh->scale.z, 1.0) << name;
      ASSERT_NE(v->material, nullptr) << name << " visual has no material";
      EXPECT_GT(v->material->color.a, 0.0f) << name << ": material " << v->material_name;
      files.insert(mesh->filename);
    }
  }
  EXPECT_EQ(files.size(), 6u);
  for (const std::string& file : files) {
    // Relative to the URDF, present, loadable, closed and outward, metre-sized.
    EXPECT_FALSE(std::filesystem::path(file).is_absolute()) << file;
    const std::filesystem::path path = std::filesystem::path(kModelDir) / file;
    ASSERT_TRUE(std::filesystem::exists(path)) << path;
    Assimp::Importer importer;
    const aiScene* s = importer.ReadFile(path.string(), aiProcess_Triangulate);
    ASSERT_NE(s, nullptr) << path << ": " << importer.GetErrorString();
    ASSERT_GT(s->mNumMeshes, 0u) << path;
    unsigned vertices = 0;
    for (unsigned k = 0; k < s->mNumMeshes; ++k) {
      const aiMesh& mesh = *s->mMeshes[k];
      vertices += mesh.mNumVertices;
      EXPECT_GT(signed_volume_m3(mesh), 0.0) << path << " mesh " << k;
      for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        ASSERT_LT(mesh.mVertices[i].Length(), 0.25) << path << ": not in metres?";
      }
    }
    EXPECT_GT(vertices, 0u) << path;
    EXPECT_LT(std::filesystem::file_size(path), 16u * 1024u) << path;
  }
}

TEST(HyperdogUrdf, TwinElementIsComplete) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLElement* t = twin(doc);
  ASSERT_NE(t, nullptr) << "no <twin> under <robot>";
  EXPECT_EQ(t->IntAttribute("version"), 1);

  // One of each singleton element, four paws and legs, twelve servos.
  std::map<std::string, int> count;
  for (auto* e = t->FirstChildElement(); e; e = e->NextSiblingElement()) ++count[e->Name()];
  for (const char* one : {"servo_type", "pwm", "battery", "electronics", "imu", "current_sensor", "gait"}) {
    EXPECT_EQ(count[one], 1) << one;
  }
  EXPECT_EQ(count["servo"], 12);
  EXPECT_EQ(count["paw"], 4);
  EXPECT_EQ(count["leg"], 4);

  // Servos: channel 3 * leg + k on the matching joint; knee servos through the linkage.
  std::set<int> channels;
  for (auto* s = t->FirstChildElement("servo"); s; s = s->NextSiblingElement("servo")) {
    const int ch = s->IntAttribute("channel", -1);
    ASSERT_TRUE(ch >= 0 && ch < 12) << ch;
    EXPECT_TRUE(channels.insert(ch).second) << "channel " << ch << " twice";
    const int leg = ch / 3;
    const int k = ch % 3;
    const char* joint = s->Attribute("joint");
    ASSERT_NE(joint, nullptr);
    const char* kParts[3] = {"_hip_joint", "_upper_joint", "_lower_joint"};
    EXPECT_EQ(std::string(joint), leg_name(leg, kParts[k])) << "channel " << ch;
    EXPECT_NE(m->getJoint(joint), nullptr) << joint;
    EXPECT_STREQ(s->Attribute("type"), "RDS5160") << joint;
    if (k == 2) {
      EXPECT_STREQ(s->Attribute("linkage"), "knee") << joint;
      EXPECT_EQ(std::string(s->Attribute("upper_joint") ? s->Attribute("upper_joint") : ""),
                leg_name(leg, "_upper_joint"));
    } else {
      EXPECT_EQ(s->Attribute("linkage"), nullptr) << joint;
    }
  }

  // Paws and legs name existing joints and links, in leg order.
  int paw_leg = 0;
  for (auto* p = t->FirstChildElement("paw"); p; p = p->NextSiblingElement("paw"), ++paw_leg) {
    EXPECT_EQ(std::string(p->Attribute("joint")), leg_name(paw_leg, "_paw_joint"));
    EXPECT_DOUBLE_EQ(p->DoubleAttribute("preload_N"), 148.0);
    EXPECT_DOUBLE_EQ(p->DoubleAttribute("stiffness_N_per_m"), 10000.0);
    EXPECT_DOUBLE_EQ(p->DoubleAttribute("travel_m"), kPawTravel_m);
  }
  int leg = 0;
  for (auto* l = t->FirstChildElement("leg"); l; l = l->NextSiblingElement("leg"), ++leg) {
    EXPECT_STREQ(l->Attribute("name"), kLegs[leg]);
    for (const char* attr : {"hip_joint", "upper_joint", "lower_joint", "paw_joint"}) {
      const char* j = l->Attribute(attr);
      ASSERT_NE(j, nullptr) << attr;
      EXPECT_NE(m->getJoint(j), nullptr) << j;
    }
    EXPECT_NE(m->getLink(l->Attribute("paw_link") ? l->Attribute("paw_link") : ""), nullptr);
  }

  // Every element with a numeric attribute says where its numbers come from.
  for (auto* e = t->FirstChildElement(); e; e = e->NextSiblingElement()) {
    bool numeric = false;
    for (auto* a = e->FirstAttribute(); a; a = a->Next()) {
      double v = 0;
      numeric |= std::string(a->Name()) != "channel" && a->QueryDoubleValue(&v) == 0;
    }
    if (numeric) {
      const char* src = e->Attribute("source");
      EXPECT_TRUE(src != nullptr && src[0] != '\0') << "<" << e->Name() << "> without source";
    }
  }
}

TEST(HyperdogUrdf, ServoPulsesCoverHipAndUpperRanges) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  const auto cals = servo_cals();
  ASSERT_EQ(cals.size(), 12u);
  for (const auto& [joint, c] : cals) {
    // 500..2500 us over 270 deg.
    EXPECT_NEAR(c.us_per_deg * 270.0, 2000.0, 0.1) << joint;
    EXPECT_NEAR(std::fabs(c.direction), 1.0, 1e-12) << joint;
    EXPECT_DOUBLE_EQ(c.min_us, 500.0) << joint;
    EXPECT_DOUBLE_EQ(c.max_us, 2500.0) << joint;
  }
  for (int leg = 0; leg < 4; ++leg) {
    for (const char* part : {"_hip_joint", "_upper_joint"}) {
      const std::string name = leg_name(leg, part);
      const auto j = m->getJoint(name);
      ASSERT_NE(j, nullptr);
      ASSERT_EQ(cals.count(name), 1u) << name;
      const ServoCal& c = cals.at(name);
      for (double q_rad : {j->limits->lower, j->limits->upper}) {
        const double us = c.pulse_us(q_rad / kDeg_rad);
        EXPECT_GE(us, c.min_us) << name << " at " << q_rad / kDeg_rad << " deg";
        EXPECT_LE(us, c.max_us) << name << " at " << q_rad / kDeg_rad << " deg";
      }
    }
    // The servo centres named in models/README.md.
    EXPECT_DOUBLE_EQ(cals.at(leg_name(leg, "_hip_joint")).center_deg, 0.0);
    EXPECT_DOUBLE_EQ(cals.at(leg_name(leg, "_upper_joint")).center_deg, 50.0);
    EXPECT_DOUBLE_EQ(cals.at(leg_name(leg, "_lower_joint")).center_deg, 90.0);
  }
}

TEST(HyperdogUrdf, KneeServoCoversTheWorkspace) {
  const auto m = model();
  ASSERT_NE(m, nullptr);
  const auto cals = servo_cals();
  for (int leg = 0; leg < 4; ++leg) {
    const auto upper = m->getJoint(leg_name(leg, "_upper_joint"));
    const auto lower = m->getJoint(leg_name(leg, "_lower_joint"));
    ASSERT_NE(upper, nullptr);
    ASSERT_NE(lower, nullptr);
    ASSERT_EQ(cals.count(lower->name), 1u);
    const ServoCal& knee = cals.at(lower->name);
    const Eigen::Vector3d shoulder_m = link_in_root(*m, leg_name(leg, "_upper_link"), {}).translation();
    // Paw targets below the upper-leg axis: x -0.20..0.20 m, depth 0.08..0.26 m.
    int reachable = 0;
    double sum_min_deg = 1e9;
    double sum_max_deg = -1e9;
    for (int ix = -20; ix <= 20; ++ix) {
      for (int iz = 8; iz <= 26; ++iz) {
        const double x_m = 0.01 * ix;
        const double z_m = -0.01 * iz;
        // Planar 2-link IK about +y (knee ahead of the hip): x = -(a sin q1 + b sin(q1 + q2)).
        const double cos_q2 =
            (x_m * x_m + z_m * z_m - kUpper_m * kUpper_m - kLower_m * kLower_m) / (2 * kUpper_m * kLower_m);
        if (std::fabs(cos_q2) > 1.0) continue;
        const double q2 = std::acos(cos_q2);
        const double q1 =
            std::atan2(-x_m, -z_m) - std::atan2(kLower_m * std::sin(q2), kUpper_m + kLower_m * std::cos(q2));
        if (q1 < upper->limits->lower || q1 > upper->limits->upper) continue;
        if (q2 < lower->limits->lower || q2 > lower->limits->upper) continue;
        ++reachable;
        // The IK agrees with the URDF's own kinematics.
        const Eigen::Vector3d paw_m =
            link_in_root(*m, leg_name(leg, "_paw_link"), {{upper->name, q1}, {lower->name, q2}}).translation();
        ASSERT_NEAR((paw_m - shoulder_m - Eigen::Vector3d(x_m, 0, z_m)).norm(), 0.0, 1e-9);
        // Servo space: knee servo angle = upper + lower.
        const double sum_deg = (q1 + q2) / kDeg_rad;
        sum_min_deg = std::min(sum_min_deg, sum_deg);
        sum_max_deg = std::max(sum_max_deg, sum_deg);
        EXPECT_GE(knee.pulse_us(sum_deg), knee.min_us) << x_m << ", " << z_m;
        EXPECT_LE(knee.pulse_us(sum_deg), knee.max_us) << x_m << ", " << z_m;
      }
    }
    EXPECT_GT(reachable, 200) << kLegs[leg];
    RecordProperty(std::string(kLegs[leg]) + "_knee_servo_deg",
                   std::to_string(sum_min_deg) + ".." + std::to_string(sum_max_deg));
    if (leg == 0) {
      std::printf("knee servo angle over the workspace: %.1f..%.1f deg -> %.0f..%.0f us\n", sum_min_deg, sum_max_deg,
                  knee.pulse_us(sum_min_deg), knee.pulse_us(sum_max_deg));
    }
  }
}

}  // namespace
