// Checks models/minidog/minidog.urdf, the bundled third-party model: urdfdom parses it, it has
// no <twin> element, its mass is that of a small quadruped and every inertia is the closed form
// of the link's collision primitive (computed here from the collision geometry, rotated boxes
// included); and its meshes (models/minidog/meshes/README.md), read with assimp and placed with
// their node transforms, their Collada unit and up axis and the URDF's <mesh scale>, cover
// exactly their link's collision primitive, while the same vertices without those transforms
// lie centimetres away (a renderer that skips one draws the part visibly wrong).

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

const fs::path kDir = fs::path(HYPERDOG_MODEL_DIR) / "minidog";
const std::string kUrdf = (kDir / "minidog.urdf").string();

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

urdf::ModelInterfaceSharedPtr model() {
  static const urdf::ModelInterfaceSharedPtr m = urdf::parseURDF(text_of(kUrdf));
  return m;
}

Eigen::Matrix3d rotation_of(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
}

// An axis-aligned box in the link frame: low and high corners [m].
struct Box {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-1e9);
  void add(const Eigen::Vector3d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

// The bounding box of a collision primitive, in the link frame.
Box bounds_of(const urdf::Collision& c) {
  const Eigen::Matrix3d r = rotation_of(c.origin.rotation);
  const Eigen::Vector3d t(c.origin.position.x, c.origin.position.y, c.origin.position.z);
  Eigen::Vector3d half;
  const urdf::Geometry& g = *c.geometry;
  Box b;
  if (g.type == urdf::Geometry::BOX) {
    const auto& s = static_cast<const urdf::Box&>(g).dim;
    half = 0.5 * Eigen::Vector3d(s.x, s.y, s.z);
    for (int i = 0; i < 8; ++i)
      b.add(t + r * Eigen::Vector3d(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                                    i & 4 ? half.z() : -half.z()));
  } else if (g.type == urdf::Geometry::CYLINDER) {
    const auto& cyl = static_cast<const urdf::Cylinder&>(g);
    // Extent of a cylinder along each axis: the axis part of its half length plus its radius
    // across the axis.
    const Eigen::Vector3d axis = r.col(2);
    for (int k = 0; k < 3; ++k) {
      const double e = 0.5 * cyl.length * std::abs(axis[k]) + cyl.radius * std::sqrt(1.0 - axis[k] * axis[k]);
      b.lo[k] = t[k] - e;
      b.hi[k] = t[k] + e;
    }
  } else if (g.type == urdf::Geometry::SPHERE) {
    const double rad = static_cast<const urdf::Sphere&>(g).radius;
    b.lo = t - Eigen::Vector3d::Constant(rad);
    b.hi = t + Eigen::Vector3d::Constant(rad);
  }
  return b;
}

// The closed-form inertia of a solid primitive of mass m about its centre, in the link frame.
Eigen::Matrix3d inertia_of(const urdf::Collision& c, double m) {
  const urdf::Geometry& g = *c.geometry;
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  if (g.type == urdf::Geometry::BOX) {
    const auto& s = static_cast<const urdf::Box&>(g).dim;
    d = m / 12.0 * Eigen::Vector3d(s.y * s.y + s.z * s.z, s.x * s.x + s.z * s.z, s.x * s.x + s.y * s.y);
  } else if (g.type == urdf::Geometry::CYLINDER) {
    const auto& cyl = static_cast<const urdf::Cylinder&>(g);
    const double across = m * (3.0 * cyl.radius * cyl.radius + cyl.length * cyl.length) / 12.0;
    d = Eigen::Vector3d(across, across, m * cyl.radius * cyl.radius / 2.0);
  } else if (g.type == urdf::Geometry::SPHERE) {
    const double rad = static_cast<const urdf::Sphere&>(g).radius;
    d = Eigen::Vector3d::Constant(0.4 * m * rad * rad);
  }
  const Eigen::Matrix3d r = rotation_of(c.origin.rotation);
  return r * d.asDiagonal() * r.transpose();
}

TEST(Minidog, IsAGenericUrdfOfASmallQuadruped) {
  ASSERT_TRUE(model()) << "urdfdom cannot parse " << kUrdf;
  EXPECT_EQ(model()->getName(), "minidog");
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(kUrdf.c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_EQ(doc.FirstChildElement("robot")->FirstChildElement("twin"), nullptr) << "no <twin>: the generic path";
  std::vector<urdf::LinkSharedPtr> links;
  model()->getLinks(links);
  EXPECT_EQ(links.size(), 22u);
  double total_kg = 0.0;
  for (const auto& l : links)
    if (l->inertial) total_kg += l->inertial->mass;
  EXPECT_NEAR(total_kg, 3.701, 1e-9);
  EXPECT_GE(total_kg, 2.0);
  EXPECT_LE(total_kg, 4.0);
}

TEST(Minidog, EveryInertiaIsItsCollisionPrimitivesClosedForm) {
  std::vector<urdf::LinkSharedPtr> links;
  model()->getLinks(links);
  int checked = 0;
  for (const auto& l : links) {
    if (!l->inertial) continue;
    SCOPED_TRACE(l->name);
    ASSERT_EQ(l->collision_array.size(), 1u);
    const urdf::Collision& c = *l->collision_array[0];
    const urdf::Inertial& in = *l->inertial;
    // The centre of mass is the primitive's centre; the URDF gives the inertia in link axes.
    EXPECT_NEAR((Eigen::Vector3d(in.origin.position.x, in.origin.position.y, in.origin.position.z) -
                 Eigen::Vector3d(c.origin.position.x, c.origin.position.y, c.origin.position.z))
                    .norm(),
                0.0, 1e-12);
    Eigen::Matrix3d given;
    given << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::Matrix3d expected = inertia_of(c, in.mass);
    EXPECT_LT((given - expected).norm(), 1e-4 * expected.norm()) << "given\n" << given << "\nexpected\n" << expected;
    ++checked;
  }
  EXPECT_EQ(checked, 18) << "the trunk, the imu board and 4 x (hip, thigh, calf, foot)";
}

// Every mesh of a file in the link frame: each node's meshes through the node's transform
// chain (the file's unit is in assimp's root node), then, for Collada, assimp's Y-up frame
// turned onto the URDF's z up (+90 deg about x), then the URDF's <mesh scale>. With `raw`, the
// vertices as stored (no transform, unit, up axis or scale). Keyed by node name.
std::map<std::string, Box> parts_of(const fs::path& file, const Eigen::Vector3d& scale, bool raw) {
  Assimp::Importer importer;
  const aiScene* s = importer.ReadFile(file.string(), aiProcess_Triangulate);
  EXPECT_NE(s, nullptr) << file << ": " << importer.GetErrorString();
  std::map<std::string, Box> out;
  if (!s) return out;
  const bool collada = file.extension() == ".dae";
  Eigen::Matrix3d up = Eigen::Matrix3d::Identity();
  if (collada) up = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto walk = [&](const auto& self, const aiNode* n, const aiMatrix4x4& above) -> void {
    const aiMatrix4x4 t = above * n->mTransformation;
    for (unsigned i = 0; i < n->mNumMeshes; ++i) {
      const aiMesh* m = s->mMeshes[n->mMeshes[i]];
      Box& b = out[n->mName.C_Str()];
      for (unsigned v = 0; v < m->mNumVertices; ++v) {
        const aiVector3D p = raw ? m->mVertices[v] : t * m->mVertices[v];
        const Eigen::Vector3d q(p.x, p.y, p.z);
        b.add(raw ? q : Eigen::Vector3d((up * q).cwiseProduct(scale)));
      }
    }
    for (unsigned c = 0; c < n->mNumChildren; ++c) self(self, n->mChildren[c], t);
  };
  walk(walk, s->mRootNode, aiMatrix4x4());
  return out;
}

double distance(const Box& a, const Box& b) {
  return std::max((a.lo - b.lo).cwiseAbs().maxCoeff(), (a.hi - b.hi).cwiseAbs().maxCoeff());
}

TEST(Minidog, MeshesPlacedWithUnitsUpAxisNodesAndScaleCoverTheirCollisionPrimitive) {
  std::vector<urdf::LinkSharedPtr> links;
  model()->getLinks(links);
  std::map<std::string, int> formats;
  int visuals = 0;
  for (const auto& l : links) {
    for (const auto& v : l->visual_array) {
      SCOPED_TRACE(l->name);
      ASSERT_EQ(v->geometry->type, urdf::Geometry::MESH);
      const auto& mesh = static_cast<const urdf::Mesh&>(*v->geometry);
      const std::string prefix = "package://minidog/meshes/";
      ASSERT_EQ(mesh.filename.rfind(prefix, 0), 0u) << mesh.filename;
      const fs::path file = kDir / "meshes" / mesh.filename.substr(prefix.size());
      ASSERT_TRUE(fs::is_regular_file(file)) << file;
      ++formats[file.extension().string()];
      ++visuals;
      const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
      const std::map<std::string, Box> placed = parts_of(file, scale, false), raw = parts_of(file, scale, true);
      ASSERT_FALSE(placed.empty());
      // The part named after the file's stem (trunk, thigh; STL has one unnamed part) covers
      // the collision primitive to within 0.1 mm.
      const std::string stem = file.stem().string();
      const Box& part = placed.count(stem) ? placed.at(stem) : placed.begin()->second;
      const Box collision = bounds_of(*l->collision_array.at(0));
      EXPECT_LT(distance(part, collision), 1e-4)
          << file << ": placed " << part.lo.transpose() << " .. " << part.hi.transpose() << ", collision "
          << collision.lo.transpose() << " .. " << collision.hi.transpose();
      // As stored, the Collada parts and the millimetre STL are off by centimetres at least.
      const Box& stored = raw.count(stem) ? raw.at(stem) : raw.begin()->second;
      if (file.extension() == ".dae" || scale.x() != 1.0) {
        EXPECT_GT(distance(stored, collision), 0.01) << file << ": the transforms would not show";
      }
    }
  }
  EXPECT_EQ(visuals, 17) << "the trunk and 4 x (hip, thigh, calf, foot)";
  EXPECT_EQ(formats[".dae"], 5);
  EXPECT_EQ(formats[".stl"], 12);
  // The trunk's head block: a child node whose own transform composes with its parent's.
  const Box head = parts_of(kDir / "meshes" / "trunk.dae", Eigen::Vector3d::Ones(), false).at("head");
  Box expected;
  expected.add({0.115, -0.035, 0.02});
  expected.add({0.145, 0.035, 0.05});
  EXPECT_LT(distance(head, expected), 1e-6) << head.lo.transpose() << " .. " << head.hi.transpose();
}

TEST(Minidog, TheStlFilesAreOneBinaryAndOneAsciiAtLeast) {
  const std::string calf = text_of(kDir / "meshes" / "calf.stl");
  EXPECT_EQ(calf.rfind("solid calf", 0), 0u) << "ASCII STL";
  const std::string hip = text_of(kDir / "meshes" / "hip.stl");
  ASSERT_GT(hip.size(), 84u);
  EXPECT_NE(hip.rfind("solid", 0), 0u) << "a binary STL header must not start with 'solid'";
  uint32_t triangles = 0;
  for (int i = 0; i < 4; ++i) triangles |= static_cast<uint32_t>(static_cast<unsigned char>(hip[80 + i])) << (8 * i);
  EXPECT_EQ(hip.size(), 84u + 50u * triangles);
}

}  // namespace
