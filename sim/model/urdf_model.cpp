// URDF -> ModelSpec: structure checks on the XML (with line numbers), the standard elements
// through urdfdom, then physical consistency checks on the result.

#include "sim/model/urdf_model.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

// Where each named element sits in the file, for messages.
struct ElementLines {
  std::map<std::string, int> link_line;
  std::map<std::string, int> joint_line;
  std::vector<std::string> joint_order;  // document order
  // Per link, the line of each <collision> and <visual> shape (its <geometry>'s element), in
  // document order, as urdfdom keeps them.
  std::map<std::string, std::vector<int>> collision_lines;
  std::map<std::string, std::vector<int>> visual_lines;
};

// Line of the shape inside a <collision> or <visual>: its <geometry>'s element, else the nearest one there is.
int shape_line(const tinyxml2::XMLElement* e) {
  const tinyxml2::XMLElement* g = e->FirstChildElement("geometry");
  if (!g) return e->GetLineNum();
  const tinyxml2::XMLElement* shape = g->FirstChildElement();
  return (shape ? shape : g)->GetLineNum();
}

// Collects urdfdom's console output while it parses, instead of printing it.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors_ += (errors_.empty() ? "" : "; ") + text;
  }
  const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

class ScopedHandler {
 public:
  explicit ScopedHandler(console_bridge::OutputHandler* handler) : previous_(console_bridge::getOutputHandler()) {
    console_bridge::useOutputHandler(handler);
  }
  ~ScopedHandler() { console_bridge::useOutputHandler(previous_); }

 private:
  console_bridge::OutputHandler* previous_;
};

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  std::ostringstream os;
  os << path;
  if (line > 0) os << ':' << line;
  os << ": " << what;
  throw ModelError(os.str());
}

std::string in_quotes(const std::string& s) {
  return "'" + s + "'";
}

// Attributes urdfdom reads as numbers, by element: the attribute and how many numbers it holds.
struct NumberAttribute {
  const char* element;
  const char* attribute;
  int count;
};
constexpr NumberAttribute kNumberAttributes[] = {
    {"origin", "xyz", 3},
    {"origin", "rpy", 3},
    {"mass", "value", 1},
    {"inertia", "ixx", 1},
    {"inertia", "ixy", 1},
    {"inertia", "ixz", 1},
    {"inertia", "iyy", 1},
    {"inertia", "iyz", 1},
    {"inertia", "izz", 1},
    {"box", "size", 3},
    {"cylinder", "radius", 1},
    {"cylinder", "length", 1},
    {"sphere", "radius", 1},
    {"mesh", "scale", 3},
    {"color", "rgba", 4},
    {"axis", "xyz", 3},
    {"limit", "lower", 1},
    {"limit", "upper", 1},
    {"limit", "effort", 1},
    {"limit", "velocity", 1},
    {"dynamics", "damping", 1},
    {"dynamics", "friction", 1},
    {"safety_controller", "soft_lower_limit", 1},
    {"safety_controller", "soft_upper_limit", 1},
    {"safety_controller", "k_position", 1},
    {"safety_controller", "k_velocity", 1},
    {"calibration", "rising", 1},
    {"calibration", "falling", 1},
    {"mimic", "multiplier", 1},
    {"mimic", "offset", 1},
};

// `count` numbers separated by white space (a leading '+' allowed, as urdfdom's istream reads
// it). No stricter than urdfdom: what it rejects beyond this (nan, inf) holds no '%'.
bool holds_numbers(std::string_view text, int count) {
  int found = 0;
  for (size_t at = 0;;) {
    at = text.find_first_not_of(" \t\n\r", at);
    if (at == std::string_view::npos) break;
    size_t end = text.find_first_of(" \t\n\r", at);
    if (end == std::string_view::npos) end = text.size();
    std::string_view token = text.substr(at, end - at);
    if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
    double v = 0.0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if (r.ec == std::errc::invalid_argument || r.ptr != token.data() + token.size()) return false;
    ++found;
    at = end;
  }
  return found == count;
}

// A value for a message: quoted, cut to a readable length.
std::string quoted_value(std::string_view v) {
  constexpr size_t kMax = 40;
  return "'" + std::string(v.substr(0, kMax)) + (v.size() > kMax ? "...'" : "'");
}

// urdfdom 3.0 logs many of its parse errors with the offending text inside the printf format
// (console_bridge), so a '%' it reads becomes a conversion and crashes the process before our
// handler sees the message. Everything it reads is screened first: in <robot> and its <link>,
// <joint> and <material> elements, numbers must be numbers (our own FILE:LINE error) and no
// attribute may hold a '%'.
void screen_for_urdfdom(const tinyxml2::XMLElement* robot, const std::string& path) {
  const auto screen_attributes = [&](const tinyxml2::XMLElement* e) {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string_view value = a->Value();
      for (const NumberAttribute& n : kNumberAttributes)
        if (std::string_view(e->Name()) == n.element && std::string_view(a->Name()) == n.attribute &&
            !holds_numbers(value, n.count))
          fail(path, e->GetLineNum(),
               "<" + std::string(n.element) + "> attribute '" + n.attribute + "' must be " +
                   (n.count == 1 ? std::string("a number") : std::to_string(n.count) + " numbers") + ", got " +
                   quoted_value(value));
      if (value.find('%') != std::string_view::npos)
        fail(path, e->GetLineNum(),
             "<" + std::string(e->Name()) + "> attribute '" + a->Name() + "' holds a '%' (" + quoted_value(value) +
                 "): not allowed in the URDF elements, which urdfdom would pass to printf");
    }
  };
  screen_attributes(robot);
  // Depth-first over the subtrees urdfdom reads, without recursion (a deep document is input too).
  std::vector<const tinyxml2::XMLElement*> stack;
  for (auto* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string_view name = e->Name();
    if (name == "link" || name == "joint" || name == "material") stack.push_back(e);
  }
  while (!stack.empty()) {
    const tinyxml2::XMLElement* e = stack.back();
    stack.pop_back();
    screen_attributes(e);
    for (auto* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) stack.push_back(c);
  }
}

// Structure of the tree from the raw XML: names, parents, one root, no cycles. Linear in the
// number of links and joints (up to the maps' logarithm).
ElementLines check_structure(const tinyxml2::XMLDocument& doc, const std::string& path) {
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) fail(path, 1, "no <robot> root element");
  ElementLines lines;
  for (auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const char* name = e->Attribute("name");
    if (!name || !*name) fail(path, e->GetLineNum(), "<link> without a name");
    if (!lines.link_line.emplace(name, e->GetLineNum()).second)
      fail(path, e->GetLineNum(), "link " + in_quotes(name) + " is defined twice");
    for (auto* c = e->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision"))
      lines.collision_lines[name].push_back(shape_line(c));
    for (auto* v = e->FirstChildElement("visual"); v; v = v->NextSiblingElement("visual"))
      lines.visual_lines[name].push_back(shape_line(v));
  }
  if (lines.link_line.empty()) fail(path, robot->GetLineNum(), "robot has no links");
  screen_for_urdfdom(robot, path);
  std::map<std::string, std::string> parent_of;              // child link -> joint
  std::map<std::string, std::vector<std::string>> children;  // parent link -> child links
  for (auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const char* name = e->Attribute("name");
    const int line = e->GetLineNum();
    if (!name || !*name) fail(path, line, "<joint> without a name");
    const std::string jn = name;
    if (!lines.joint_line.emplace(jn, line).second) fail(path, line, "joint " + in_quotes(jn) + " is defined twice");
    lines.joint_order.push_back(jn);
    auto link_of = [&](const char* tag) -> std::string {
      const tinyxml2::XMLElement* c = e->FirstChildElement(tag);
      const char* link = c ? c->Attribute("link") : nullptr;
      if (!link || !*link) fail(path, line, "joint " + in_quotes(jn) + ": missing <" + tag + " link=...>");
      if (!lines.link_line.count(link))
        fail(path, line, "joint " + in_quotes(jn) + ": " + tag + " link " + in_quotes(link) + " does not exist");
      return link;
    };
    const std::string parent = link_of("parent");
    const std::string child = link_of("child");
    if (parent == child) fail(path, line, "joint " + in_quotes(jn) + ": parent and child are the same link");
    const auto [it, fresh] = parent_of.emplace(child, jn);
    if (!fresh)
      fail(path, line,
           "link " + in_quotes(child) + " has two parent joints: " + in_quotes(it->second) + " and " + in_quotes(jn));
    children[parent].push_back(child);
  }
  // Exactly one root, and every link reached from it (a link that is not hangs on a cycle).
  std::vector<std::string> roots;
  for (const auto& [link, line] : lines.link_line)
    if (!parent_of.count(link)) roots.push_back(link);
  if (roots.size() > 1)
    fail(path, lines.link_line[roots[1]],
         "two root links: " + in_quotes(roots[0]) + " and " + in_quotes(roots[1]) +
             " (every link but one needs a parent joint)");
  std::set<std::string> reached;
  std::vector<std::string> stack(roots.begin(), roots.end());
  while (!stack.empty()) {
    const std::string at = std::move(stack.back());
    stack.pop_back();
    reached.insert(at);
    if (const auto c = children.find(at); c != children.end())
      stack.insert(stack.end(), c->second.begin(), c->second.end());
  }
  for (const auto& [link, line] : lines.link_line)
    if (!reached.count(link))
      fail(path, lines.joint_line[parent_of[link]], "kinematic cycle through link " + in_quotes(link));
  if (roots.empty()) fail(path, robot->GetLineNum(), "kinematic cycle: no root link");
  return lines;
}

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

bool finite(const Eigen::Isometry3d& t) {
  return t.matrix().allFinite();
}

// One place a mesh URI may name, and why it is tried (said when none holds the file).
struct MeshCandidate {
  fs::path path;
  std::string why;
  bool shorten = false;  // found: reported in its shortest spelling (no "..")
};

// Where a mesh URI may point, in the order tried. package://NAME/REST: REST under each
// ancestor of the URDF's folder named NAME (nearest first), then under the URDF's folder, then
// under its parent (a package's urdf/ beside its meshes/). file://ABS: ABS. Anything else: a
// path, relative to the URDF's folder unless absolute.
std::vector<MeshCandidate> mesh_candidates(const std::string& uri, const std::string& dir, std::string& note) {
  const std::string pkg = "package://", file = "file://";
  if (uri.rfind(file, 0) == 0) return {{uri.substr(file.size()), "file:// URI"}};
  if (uri.rfind(pkg, 0) != 0) {
    const fs::path p(uri);
    if (p.is_absolute()) return {{p.lexically_normal(), "absolute path"}};
    return {{(fs::path(dir) / p).lexically_normal(), "relative to the URDF's folder"}};
  }
  const std::string rest = uri.substr(pkg.size());
  const auto slash = rest.find('/');
  const std::string name = rest.substr(0, slash);
  const std::string sub = slash == std::string::npos ? "" : rest.substr(slash + 1);
  std::vector<MeshCandidate> out;
  // File-system errors (a name too long, no permission) make a folder count as "not there".
  std::error_code ec;
  fs::path start = fs::absolute(dir, ec);
  if (ec) start = dir;
  for (fs::path p = start; !p.empty(); p = p.parent_path()) {
    if (p.filename() == name) out.push_back({p / sub, "folder above the URDF named " + in_quotes(name)});
    if (p == p.parent_path()) break;
  }
  if (out.empty()) note = "no folder above the URDF is named " + in_quotes(name);
  out.push_back({fs::path(dir) / sub, "in the URDF's folder", true});
  out.push_back({fs::path(dir) / ".." / sub, "in the URDF folder's parent", true});
  return out;
}

// The first candidate that is a file, as a path string; throws naming every candidate tried.
std::string resolve_mesh(const std::string& uri, const std::string& dir, const std::string& path, int line,
                         const std::string& what) {
  std::string note;
  const std::vector<MeshCandidate> candidates = mesh_candidates(uri, dir, note);
  std::string tried;
  for (const MeshCandidate& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c.path, ec)) {
      if (!c.shorten) return c.path.string();
      const fs::path canonical = fs::weakly_canonical(c.path, ec);
      return (ec ? c.path.lexically_normal() : canonical).string();
    }
    const bool missing = !ec || ec == std::errc::no_such_file_or_directory || ec == std::errc::not_a_directory;
    std::error_code ec_dir;
    const std::string state = !missing                           ? ": " + ec.message()
                              : fs::is_directory(c.path, ec_dir) ? ": a folder, not a file"
                                                                 : "";
    tried += (tried.empty() ? "" : ", ") + c.path.string() + " (" + c.why + state + ")";
  }
  fail(path, line,
       what + ": mesh file " + in_quotes(uri) + " not found; tried, in order: " + tried +
           (note.empty() ? "" : "; " + note));
}

ShapeSpec convert_geometry(const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const std::string& dir,
                           const std::string& path, int line, const std::string& what) {
  if (!g) fail(path, line, what + ": missing <geometry>");
  ShapeSpec s;
  s.origin = to_isometry(origin);
  if (!finite(s.origin)) fail(path, line, what + ": origin is not finite");
  auto positive = [&](double v, const char* field) {
    if (!(std::isfinite(v) && v > 0.0)) fail(path, line, what + ": " + field + " must be positive and finite");
  };
  switch (g->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*g);
      s.type = ShapeType::kBox;
      s.box_size_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      for (int i = 0; i < 3; ++i) positive(s.box_size_m[i], "box size");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(*g);
      s.type = ShapeType::kCylinder;
      s.radius_m = c.radius;
      s.length_m = c.length;
      positive(s.radius_m, "cylinder radius");
      positive(s.length_m, "cylinder length");
      break;
    }
    case urdf::Geometry::SPHERE: {
      s.type = ShapeType::kSphere;
      s.radius_m = static_cast<const urdf::Sphere&>(*g).radius;
      positive(s.radius_m, "sphere radius");
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*g);
      s.type = ShapeType::kMesh;
      s.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      for (int i = 0; i < 3; ++i) positive(s.mesh_scale[i], "mesh scale");
      s.mesh_path = resolve_mesh(m.filename, dir, path, line, what);
      break;
    }
  }
  return s;
}

// Mass and inertia of one link: finite, positive, physically possible.
void check_inertial(const LinkSpec& l, const std::string& path) {
  const std::string what = "link " + in_quotes(l.name);
  if (!(std::isfinite(l.mass_kg) && l.mass_kg > 0.0))
    fail(path, l.line, what + ": mass must be positive and finite (got " + std::to_string(l.mass_kg) + ")");
  if (!l.inertia_kgm2.allFinite() || !finite(l.inertial_origin))
    fail(path, l.line, what + ": inertial origin or inertia is not finite");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(l.inertia_kgm2);
  const Eigen::Vector3d m = eig.eigenvalues();
  if (m.minCoeff() <= 0.0) fail(path, l.line, what + ": inertia matrix is not positive definite");
  // Principal moments of a real body satisfy the triangle inequality (with a little slack).
  const double tol = 1e-9 + 1e-6 * m.maxCoeff();
  if (m[0] + m[1] < m[2] - tol || m[1] + m[2] < m[0] - tol || m[0] + m[2] < m[1] - tol)
    fail(path, l.line, what + ": principal moments of inertia violate the triangle inequality");
}

void check_joint(const JointSpec& j, const std::string& path) {
  const std::string what = "joint " + in_quotes(j.name);
  if (!finite(j.origin)) fail(path, j.line, what + ": origin is not finite");
  if (j.type != JointType::kFixed && (!j.axis.allFinite() || j.axis.norm() < 1e-9))
    fail(path, j.line, what + ": axis must be a finite non-zero vector");
  if (j.has_position_limits) {
    if (!std::isfinite(j.lower) || !std::isfinite(j.upper)) fail(path, j.line, what + ": limits must be finite");
    if (j.lower > j.upper)
      fail(path, j.line,
           what + ": lower limit " + std::to_string(j.lower) + " > upper limit " + std::to_string(j.upper));
  }
  for (auto [v, field] :
       {std::pair{j.effort, "effort"}, {j.velocity, "velocity"}, {j.damping, "damping"}, {j.friction, "friction"}})
    if (!(std::isfinite(v) && v >= 0.0)) fail(path, j.line, what + ": " + field + " must be finite and >= 0");
}

}  // namespace

const char* to_string(JointType type) {
  switch (type) {
    case JointType::kRevolute:
      return "revolute";
    case JointType::kContinuous:
      return "continuous";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFixed:
      return "fixed";
  }
  return "?";
}

int ModelSpec::find_link(const std::string& n) const {
  for (size_t i = 0; i < links.size(); ++i)
    if (links[i].name == n) return static_cast<int>(i);
  return -1;
}

int ModelSpec::find_joint(const std::string& n) const {
  for (size_t i = 0; i < joints.size(); ++i)
    if (joints[i].name == n) return static_cast<int>(i);
  return -1;
}

double ModelSpec::total_mass_kg() const {
  double m = 0.0;
  for (const auto& l : links) m += l.mass_kg;
  return m;
}

double ModelSpec::subtree_mass_kg(int link) const {
  double m = links[link].mass_kg;
  for (int j : links[link].child_joints) m += subtree_mass_kg(joints[j].child_link);
  return m;
}

Eigen::Isometry3d ModelSpec::link_pose_in_root(int link, const std::vector<double>* q) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int at = link; links[at].parent_joint >= 0;) {
    const JointSpec& j = joints[links[at].parent_joint];
    const double qj = q ? (*q)[links[at].parent_joint] : 0.0;
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (j.type == JointType::kRevolute || j.type == JointType::kContinuous)
      motion.linear() = Eigen::AngleAxisd(qj, j.axis).toRotationMatrix();
    else if (j.type == JointType::kPrismatic)
      motion.translation() = qj * j.axis;
    t = j.origin * motion * t;
    at = j.parent_link;
  }
  return t;
}

ModelSpec load_urdf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, 0, "cannot open the model file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_urdf(text.str(), path);
}

ModelSpec parse_urdf(const std::string& xml, const std::string& path) {
  // XML well-formedness and tree structure, with lines.
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
    fail(path, doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr());
  const ElementLines lines = check_structure(doc, path);

  // The standard elements through urdfdom.
  CapturingHandler handler;
  urdf::ModelInterfaceSharedPtr urdf;
  {
    ScopedHandler scoped(&handler);
    try {
      urdf = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      fail(path, 0, std::string("invalid URDF: ") + e.what());
    }
  }
  if (!urdf)
    fail(path, 0,
         "invalid URDF: " + (handler.errors().empty() ? std::string("rejected by urdfdom") : handler.errors()));

  ModelSpec m;
  m.name = urdf->getName();
  m.path = path;
  m.directory = fs::path(path).parent_path().string();
  if (m.directory.empty()) m.directory = ".";

  // Joints in document order.
  for (const std::string& jn : lines.joint_order) {
    const urdf::JointConstSharedPtr uj = urdf->getJoint(jn);
    JointSpec j;
    j.name = jn;
    j.line = lines.joint_line.at(jn);
    switch (uj->type) {
      case urdf::Joint::REVOLUTE:
        j.type = JointType::kRevolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::kContinuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::kPrismatic;
        break;
      case urdf::Joint::FIXED:
        j.type = JointType::kFixed;
        break;
      default:
        fail(path, j.line,
             "joint " + in_quotes(jn) + ": type not supported (use revolute, continuous, prismatic or fixed)");
    }
    j.origin = to_isometry(uj->parent_to_joint_origin_transform);
    j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
    if (j.axis.allFinite() && j.axis.norm() > 1e-9) j.axis.normalize();
    if (uj->limits) {
      j.effort = uj->limits->effort;
      j.velocity = uj->limits->velocity;
      if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
        j.has_position_limits = true;
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
      }
    } else if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
      fail(path, j.line, "joint " + in_quotes(jn) + ": " + to_string(j.type) + " joint needs a <limit>");
    }
    if (uj->dynamics) {
      j.damping = uj->dynamics->damping;
      j.friction = uj->dynamics->friction;
    }
    check_joint(j, path);
    m.joints.push_back(j);
  }

  // Links depth-first from the root, children in document order.
  std::map<std::string, std::vector<int>> children_of;  // parent link -> joint indices
  std::map<std::string, int> parent_joint_of;
  for (size_t i = 0; i < m.joints.size(); ++i) {
    const urdf::JointConstSharedPtr uj = urdf->getJoint(m.joints[i].name);
    children_of[uj->parent_link_name].push_back(static_cast<int>(i));
    parent_joint_of[uj->child_link_name] = static_cast<int>(i);
  }
  std::vector<std::pair<std::string, int>> stack{{urdf->getRoot()->name, -1}};
  while (!stack.empty()) {
    const auto [name, parent_joint] = stack.back();
    stack.pop_back();
    const urdf::LinkConstSharedPtr ul = urdf->getLink(name);
    LinkSpec l;
    l.name = name;
    l.line = lines.link_line.at(name);
    l.parent_joint = parent_joint;
    if (ul->inertial) {
      const urdf::Inertial& in = *ul->inertial;
      l.has_inertial = true;
      l.mass_kg = in.mass;
      l.inertial_origin = to_isometry(in.origin);
      l.inertia_kgm2 << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      check_inertial(l, path);
    }
    const std::string what = "link " + in_quotes(name);
    // Each shape's line as the document has it (the link's when urdfdom holds more than it saw).
    const auto shape_line_of = [&, link_name = name](const std::map<std::string, std::vector<int>>& lines_of,
                                                     size_t k) {
      const auto it = lines_of.find(link_name);
      return it != lines_of.end() && k < it->second.size() ? it->second[k] : l.line;
    };
    for (size_t k = 0; k < ul->collision_array.size(); ++k) {
      const auto& c = ul->collision_array[k];
      l.collisions.push_back(convert_geometry(c->geometry, c->origin, m.directory, path,
                                              shape_line_of(lines.collision_lines, k), what + " collision"));
    }
    for (size_t k = 0; k < ul->visual_array.size(); ++k) {
      const auto& v = ul->visual_array[k];
      VisualSpec vs;
      vs.shape = convert_geometry(v->geometry, v->origin, m.directory, path, shape_line_of(lines.visual_lines, k),
                                  what + " visual");
      vs.material = v->material_name;
      if (v->material)
        vs.rgba =
            Eigen::Vector4d(v->material->color.r, v->material->color.g, v->material->color.b, v->material->color.a);
      l.visuals.push_back(vs);
    }
    const int index = static_cast<int>(m.links.size());
    if (parent_joint >= 0) m.joints[parent_joint].child_link = index;
    m.links.push_back(l);
    const auto& kids = children_of[name];
    m.links[index].child_joints = kids;
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
      m.joints[*it].parent_link = index;
      stack.push_back({urdf->getJoint(m.joints[*it].name)->child_link_name, *it});
    }
  }

  // Every moving body (a link with its fixed-joint descendants merged in) needs mass. Links are
  // in depth-first order, so children come after their parent: one pass from the back.
  std::vector<double> body_mass(m.links.size());
  for (size_t i = m.links.size(); i-- > 0;) {
    body_mass[i] = m.links[i].mass_kg;
    for (int j : m.links[i].child_joints)
      if (m.joints[j].type == JointType::kFixed) body_mass[i] += body_mass[m.joints[j].child_link];
  }
  for (size_t i = 0; i < m.links.size(); ++i) {
    const LinkSpec& l = m.links[i];
    const bool moving = l.parent_joint < 0 || m.joints[l.parent_joint].type != JointType::kFixed;
    if (moving && !(body_mass[i] > 0.0))
      fail(path, l.line, "link " + in_quotes(l.name) + " moves but has no mass (add an <inertial>)");
  }
  return m;
}

}  // namespace hyperdog::sim
