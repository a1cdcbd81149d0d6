// URDF loader: structure, merging inputs, and one clear error per malformed input.

#include "sim/model/urdf_model.hpp"

#include <gtest/gtest.h>

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

constexpr char kInertia[] =
    R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";

std::string link(const std::string& name, const std::string& inertial = kInertia, const std::string& extra = "") {
  return "<link name=\"" + name + "\">" + inertial + extra + "</link>\n";
}
std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& extra = R"(<limit lower="-1" upper="1" effort="1" velocity="1"/>)") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/>" + extra + "</joint>\n";
}
std::string robot(const std::string& body) {
  return "<robot name=\"t\">\n" + body + "</robot>\n";
}

// The message of the ModelError that parsing throws; fails the test if none is thrown.
std::string error_of(const std::string& xml, const std::string& path = "bad.urdf") {
  try {
    parse_urdf(xml, path);
  } catch (const ModelError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ModelError for:\n" << xml;
  return "";
}

TEST(UrdfModel, ParsesTreeInDepthFirstOrder) {
  const ModelSpec m =
      parse_urdf(robot(link("base") + link("a") + link("b") + link("c") + joint("ja", "revolute", "base", "a") +
                       joint("jc", "continuous", "base", "c") + joint("jb", "prismatic", "a", "b")),
                 "t.urdf");
  ASSERT_EQ(m.links.size(), 4u);
  EXPECT_EQ(m.links[0].name, "base");
  EXPECT_EQ(m.links[1].name, "a");
  EXPECT_EQ(m.links[2].name, "b");
  EXPECT_EQ(m.links[3].name, "c");
  EXPECT_EQ(m.joints[m.find_joint("jb")].type, JointType::kPrismatic);
  EXPECT_EQ(m.joints[m.find_joint("jc")].type, JointType::kContinuous);
  EXPECT_FALSE(m.joints[m.find_joint("jc")].has_position_limits);
  EXPECT_DOUBLE_EQ(m.total_mass_kg(), 4.0);
  EXPECT_DOUBLE_EQ(m.subtree_mass_kg(m.find_link("a")), 2.0);
}

TEST(UrdfModel, ReadsOffDiagonalInertiaAndDynamics) {
  const ModelSpec m = parse_urdf(
      robot(link("base", R"(<inertial><origin xyz="0.1 0 0" rpy="0 0 0.5"/><mass value="2"/>
            <inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0.001" ixz="-0.002" iyz="0.003"/></inertial>)") +
            link("a") + joint("j", "revolute", "base", "a", R"(<limit lower="-1" upper="2" effort="7" velocity="6"/>
            <dynamics damping="0.1" friction="0.2"/><axis xyz="0 0 2"/>)")),
      "t.urdf");
  const LinkSpec& b = m.links[0];
  EXPECT_DOUBLE_EQ(b.inertia_kgm2(0, 1), 0.001);
  EXPECT_DOUBLE_EQ(b.inertia_kgm2(2, 0), -0.002);
  EXPECT_DOUBLE_EQ(b.inertia_kgm2(1, 2), 0.003);
  EXPECT_NEAR(b.inertial_origin.translation().x(), 0.1, 1e-12);
  const JointSpec& j = m.joints[0];
  EXPECT_DOUBLE_EQ(j.damping, 0.1);
  EXPECT_DOUBLE_EQ(j.friction, 0.2);
  EXPECT_DOUBLE_EQ(j.effort, 7.0);
  EXPECT_NEAR(j.axis.z(), 1.0, 1e-12);  // normalized
}

TEST(UrdfModel, ResolvesRelativeAndPackageMeshPaths) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "hyperdog_urdf_test" / "mypkg";
  fs::create_directories(dir / "meshes");
  std::ofstream(dir / "meshes" / "m.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  const std::string geom_rel = R"(<visual><geometry><mesh filename="meshes/m.obj"/></geometry></visual>)";
  const std::string geom_pkg =
      R"(<collision><geometry><mesh filename="package://mypkg/meshes/m.obj" scale="2 2 2"/></geometry></collision>)";
  const ModelSpec m = parse_urdf(robot(link("base", kInertia, geom_rel + geom_pkg)), (dir / "r.urdf").string());
  EXPECT_EQ(fs::path(m.links[0].visuals[0].shape.mesh_path), fs::path(dir / "meshes" / "m.obj"));
  EXPECT_TRUE(fs::equivalent(m.links[0].collisions[0].mesh_path, dir / "meshes" / "m.obj"));
  EXPECT_DOUBLE_EQ(m.links[0].collisions[0].mesh_scale.x(), 2.0);
}

TEST(UrdfModel, MasslessFrameOnFixedJointIsAllowed) {
  const ModelSpec m =
      parse_urdf(robot(link("base") + link("imu", "") + joint("f", "fixed", "base", "imu", "")), "t.urdf");
  EXPECT_FALSE(m.links[1].has_inertial);
}

// Each malformed input: one message naming the file, the line and the element.
TEST(UrdfModelErrors, MalformedXml) {
  const std::string e = error_of("<robot name=\"t\">\n<link name=\"a\">\n</robot>");

  EXPECT_NE(e.find("bad.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed XML"), std::string::npos) << e;
}

TEST(UrdfModelErrors, MissingParentLink) {
  const std::string e = error_of(robot(link("base") + link("a") + joint("j", "revolute", "nothere", "a")));
  EXPECT_NE(e.find("bad.urdf:4"), std::string::npos) << e;
  EXPECT_NE(e.find("joint 'j'"), std::string::npos) << e;
  EXPECT_NE(e.find("'nothere' does not exist"), std::string::npos) << e;
}

TEST(UrdfModelErrors, MissingChildElement) {
  const std::string e = error_of(robot(link("base") + R"(<joint name="j" type="fixed"><parent link="base"/></joint>)"
                                                      "\n"));
  EXPECT_NE(e.find("joint 'j'"), std::string::npos) << e;
  EXPECT_NE(e.find("missing <child"), std::string::npos) << e;
}

TEST(UrdfModelErrors, Cycle) {
  const std::string e = error_of(robot(link("base") + link("a") + link("b") + joint("j0", "revolute", "base", "a") +
                                       joint("j1", "revolute", "a", "b") + joint("j2", "revolute", "b", "a")));
  EXPECT_NE(e.find("bad.urdf:"), std::string::npos) << e;
  EXPECT_NE(e.find("link 'a' has two parent joints"), std::string::npos) << e;
  const std::string loop =
      error_of(robot(link("a") + link("b") + joint("j1", "revolute", "a", "b") + joint("j2", "revolute", "b", "a")));
  EXPECT_NE(loop.find("cycle"), std::string::npos) << loop;
}

TEST(UrdfModelErrors, TwoRoots) {
  const std::string e = error_of(robot(link("base") + link("other")));
  EXPECT_NE(e.find("bad.urdf:3"), std::string::npos) << e;
  EXPECT_NE(e.find("two root links"), std::string::npos) << e;
}

TEST(UrdfModelErrors, NanOrNonPositiveMass) {
  for (const char* mass : {"nan", "0", "-1"}) {
    const std::string inertial = std::string(R"(<inertial><mass value=")") + mass +
                                 R"("/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>)";
    const std::string e = error_of(robot(link("base") + link("leg", inertial) + joint("j", "revolute", "base", "leg")));
    EXPECT_NE(e.find("bad.urdf"), std::string::npos) << mass << ": " << e;
    EXPECT_NE(e.find("leg"), std::string::npos) << mass << ": " << e;
    EXPECT_NE(e.find("mass"), std::string::npos) << mass << ": " << e;
  }
}

TEST(UrdfModelErrors, NonPositiveDefiniteOrImpossibleInertia) {
  const std::string npd = error_of(robot(
      link("base") +
      link(
          "leg",
          R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="-0.01" ixy="0" ixz="0" iyz="0"/></inertial>)") +
      joint("j", "revolute", "base", "leg")));
  EXPECT_NE(npd.find("bad.urdf:3: link 'leg': inertia matrix is not positive definite"), std::string::npos) << npd;
  const std::string tri = error_of(robot(link(
      "base",
      R"(<inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.05" ixy="0" ixz="0" iyz="0"/></inertial>)")));
  EXPECT_NE(tri.find("link 'base': principal moments of inertia violate the triangle inequality"), std::string::npos)
      << tri;
}

TEST(UrdfModelErrors, LowerAboveUpper) {
  const std::string e = error_of(
      robot(link("base") + link("a") +
            joint("knee", "revolute", "base", "a", R"(<limit lower="1" upper="-1" effort="1" velocity="1"/>)")));
  EXPECT_NE(e.find("bad.urdf:4: joint 'knee': lower limit"), std::string::npos) << e;
}

TEST(UrdfModelErrors, MissingMeshFile) {
  const std::string e = error_of(
      robot(link("base", kInertia, R"(<visual><geometry><mesh filename="meshes/none.obj"/></geometry></visual>)")));
  EXPECT_NE(e.find("bad.urdf:2: link 'base' visual: mesh file 'meshes/none.obj' not found"), std::string::npos) << e;
}

TEST(UrdfModelErrors, MovingLinkWithoutMass) {
  const std::string e = error_of(robot(link("base") + link("a", "") + joint("j", "revolute", "base", "a")));
  EXPECT_NE(e.find("link 'a' moves but has no mass"), std::string::npos) << e;
}

TEST(UrdfModelErrors, RejectedByUrdfdomStillNamesTheFile) {
  // A revolute joint without <limit> is invalid URDF.
  const std::string e = error_of(robot(link("base") + link("a") + joint("j", "revolute", "base", "a", "")));
  EXPECT_EQ(e.rfind("bad.urdf", 0), 0u) << e;
}

// urdfdom logs some parse errors with the offending text as the printf format: a '%' there
// crashed the process (SIGSEGV, or "%n in writable segment"). Every such value is our error.
TEST(UrdfModelErrors, PrintfConversionsInAttributesAreOurErrorNotACrash) {
  const std::string mass = error_of(robot(link(
      "base",
      R"(<inertial><mass value="%s%s%n"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)")));
  EXPECT_NE(mass.find("bad.urdf:2: <mass> attribute 'value' must be a number, got '%s%s%n'"), std::string::npos)
      << mass;
  const std::string xyz =
      error_of(robot(link("base") + link("a") +
                     joint("j", "revolute", "base", "a",
                           R"(<origin xyz="0 %n 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/>)")));
  EXPECT_NE(xyz.find("bad.urdf:4: <origin> attribute 'xyz' must be 3 numbers, got '0 %n 0'"), std::string::npos) << xyz;
  const std::string size =
      error_of(robot(link("base", kInertia, R"(<collision><geometry><box size="1 1"/></geometry></collision>)")));
  EXPECT_NE(size.find("bad.urdf:2: <box> attribute 'size' must be 3 numbers, got '1 1'"), std::string::npos) << size;
  // Names reach urdfdom's messages too (a robot-level material without a colour).
  const std::string name = error_of(robot(link("base") + R"(<material name="%s%n"/>)"
                                                         "\n"));
  EXPECT_NE(name.find("bad.urdf:3: <material> attribute 'name' holds a '%'"), std::string::npos) << name;
  const std::string link_name = error_of(robot(link("%n%n%n")));
  EXPECT_NE(link_name.find("bad.urdf:2: <link> attribute 'name' holds a '%'"), std::string::npos) << link_name;
}

TEST(UrdfModel, NumbersAsUrdfdomReadsThemStillLoad) {
  const ModelSpec m =
      parse_urdf(robot(link("base", R"(<inertial><origin xyz=" +0.5  0 1e-3 " rpy="0 0 0"/><mass value="+2"/>
            <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>)")),
                 "t.urdf");
  EXPECT_DOUBLE_EQ(m.links[0].mass_kg, 2.0);
  EXPECT_DOUBLE_EQ(m.links[0].inertial_origin.translation().x(), 0.5);
}

// A path component longer than NAME_MAX (255) makes std::filesystem throw: a ModelError
// naming the mesh file instead, for a package:// URI and for a path in an existing folder.
TEST(UrdfModelErrors, MeshPathComponentTooLongIsAModelError) {
  const std::string long_name(300, 'a');
  for (const std::string& uri : {"package://x/" + long_name + ".stl", long_name + ".stl"}) {
    const std::string e = error_of(
        robot(link("base", kInertia, "<visual><geometry><mesh filename=\"" + uri + "\"/></geometry></visual>")),
        (std::filesystem::temp_directory_path() / "bad.urdf").string());
    EXPECT_NE(e.find("bad.urdf:2: link 'base' visual: mesh file '" + uri + "'"), std::string::npos) << e;
  }
}

// Model checks are linear in the links: a 20,000-link serial chain loads (it took more than
// 120 s when each link walked to the root).
TEST(UrdfModel, TwentyThousandLinkChainLoads) {
  constexpr int kLinks = 20000;
  // "l<i>" (append, not operator+: GCC 12 warns falsely on the temporary)
  const auto name = [](int i) {
    std::string n = "l";
    n.append(std::to_string(i));
    return n;
  };
  std::string body = link(name(0));
  for (int i = 1; i < kLinks; ++i) {
    std::string jn = "j";
    jn.append(std::to_string(i));
    body += link(name(i)) + joint(jn, "revolute", name(i - 1), name(i));
  }
  const std::filesystem::path file = std::filesystem::temp_directory_path() / "hyperdog_chain_20000.urdf";
  std::ofstream(file) << robot(body);
  const auto start = std::chrono::steady_clock::now();
  const ModelSpec m = load_urdf(file.string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("20,000-link chain: load_urdf %.2f s\n", seconds);
  ASSERT_EQ(m.links.size(), static_cast<size_t>(kLinks));
  ASSERT_EQ(m.joints.size(), static_cast<size_t>(kLinks - 1));
  EXPECT_EQ(m.links.back().name, name(kLinks - 1));
  EXPECT_EQ(m.links.back().parent_joint, kLinks - 2);
  EXPECT_DOUBLE_EQ(m.total_mass_kg(), kLinks * 1.0);
  std::filesystem::remove(file);
}

TEST(UrdfModelErrors, UnreadableFile) {
  try {
    load_urdf("/nonexistent/robot.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf: cannot open"), std::string::npos);
  }
}

// Mesh URIs: a file that is not there names every path tried, in order, and why each was tried,
// at the line of its <mesh> element.
class MeshUri : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("hyperdog_mesh_uri_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    // Two folders above the URDF are named like the package: ROOT/mypkg/ws/mypkg/urdf/robot.urdf.
    urdf_dir_ = root_ / "mypkg" / "ws" / "mypkg" / "urdf";
    fs::create_directories(urdf_dir_);
  }
  void TearDown() override { fs::remove_all(root_); }
  // The URDF with one visual mesh `uri` on line 5; its load error, or "" when it loads.
  std::string load_error(const std::string& uri) {
    const fs::path urdf = urdf_dir_ / "robot.urdf";
    std::ofstream(urdf) << "<robot name=\"t\">\n<link name=\"base\">\n"
                        << kInertia << "\n<visual><geometry>\n<mesh filename=\"" << uri
                        << "\"/>\n</geometry></visual>\n</link>\n</robot>\n";
    try {
      load_urdf(urdf.string());
    } catch (const ModelError& e) {
      return e.what();
    }
    return "";
  }
  static void touch(const fs::path& p) {
    fs::create_directories(p.parent_path());
    std::ofstream(p) << "solid x\nendsolid x\n";
  }
  fs::path root_, urdf_dir_;
};

TEST_F(MeshUri, PackageNotFoundListsEveryCandidateInOrder) {
  const std::string e = load_error("package://mypkg/meshes/none.dae");
  const fs::path near = root_ / "mypkg" / "ws" / "mypkg", far = root_ / "mypkg";
  const std::string want = (urdf_dir_ / "robot.urdf").string() +
                           ":5: link 'base' visual: mesh file 'package://mypkg/meshes/none.dae' not found; tried, in "
                           "order: " +
                           (near / "meshes/none.dae").string() + " (folder above the URDF named 'mypkg'), " +
                           (far / "meshes/none.dae").string() + " (folder above the URDF named 'mypkg'), " +
                           (urdf_dir_ / "meshes/none.dae").string() + " (in the URDF's folder), " +
                           (urdf_dir_ / ".." / "meshes/none.dae").string() + " (in the URDF folder's parent)";
  EXPECT_EQ(e, want);
}

TEST_F(MeshUri, PackageWithoutSuchFolderSaysSo) {
  const std::string e = load_error("package://otherpkg/m.stl");
  EXPECT_NE(e.find("tried, in order: " + (urdf_dir_ / "m.stl").string() + " (in the URDF's folder), " +
                   (urdf_dir_ / ".." / "m.stl").string() +
                   " (in the URDF folder's parent); no folder above the URDF "
                   "is named 'otherpkg'"),
            std::string::npos)
      << e;
}

TEST_F(MeshUri, PackageTakesTheFirstCandidateThatIsAFile) {
  // In the far package folder and in the URDF's folder: the earlier candidate (the package) wins.
  touch(root_ / "mypkg" / "meshes" / "a.stl");
  touch(urdf_dir_ / "meshes" / "a.stl");
  EXPECT_EQ(load_error("package://mypkg/meshes/a.stl"), "");
  const ModelSpec m = load_urdf((urdf_dir_ / "robot.urdf").string());
  EXPECT_EQ(m.links[0].visuals[0].shape.mesh_path, (root_ / "mypkg" / "meshes" / "a.stl").string());
  // No folder named like the package, the file beside the URDF's folder: found, spelt without "..".
  touch(urdf_dir_.parent_path() / "meshes" / "b.stl");
  EXPECT_EQ(load_error("package://otherpkg/meshes/b.stl"), "");
  EXPECT_EQ(load_urdf((urdf_dir_ / "robot.urdf").string()).links[0].visuals[0].shape.mesh_path,
            (urdf_dir_.parent_path() / "meshes" / "b.stl").string());
}

TEST_F(MeshUri, FileAndRelativeUrisNameTheirPath) {
  const std::string file = load_error("file:///no/such/mesh.dae");
  EXPECT_NE(file.find(":5: link 'base' visual: mesh file 'file:///no/such/mesh.dae' not found; tried, in order: "
                      "/no/such/mesh.dae (file:// URI)"),
            std::string::npos)
      << file;
  const std::string rel = load_error("meshes/../m/none.obj");
  EXPECT_NE(rel.find("not found; tried, in order: " + (urdf_dir_ / "m/none.obj").string() +
                     " (relative to the URDF's folder)"),
            std::string::npos)
      << rel;
  fs::create_directories(urdf_dir_ / "dir.stl");
  const std::string folder = load_error("dir.stl");
  EXPECT_NE(folder.find((urdf_dir_ / "dir.stl").string() + " (relative to the URDF's folder: a folder, not a file)"),
            std::string::npos)
      << folder;
}

}  // namespace
}  // namespace hyperdog::sim
