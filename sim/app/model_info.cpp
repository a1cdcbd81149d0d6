// hyperdog model-info: what a model file contains.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sim/app/commands.hpp"
#include "sim/model/feet.hpp"
#include "sim/model/loaded_model.hpp"
#include "sim/model/model_error.hpp"

namespace hyperdog::sim {

namespace {

const char* shape_name(ShapeType t) {
  switch (t) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kSphere:
      return "sphere";
    case ShapeType::kMesh:
      return "mesh";
  }
  return "?";
}

// "sphere r 0.018 m", "box, cylinder".
std::string collision_text(const LinkSpec& l) {
  std::string out;
  for (const ShapeSpec& c : l.collisions) {
    out += out.empty() ? "" : ", ";
    out += shape_name(c.type);
    if (c.type == ShapeType::kSphere) {
      char r[32];
      std::snprintf(r, sizeof r, " r %.4g m", c.radius_m);
      out += r;
    }
  }
  return out;
}

// The feet the default rule picks (a scenario may name others) and the end links it left out.
void print_feet(const ModelSpec& m, const Feet& feet) {
  std::printf("\nfeet (%zu, rule \"%s\": %s; a scenario's model: feet: names others)\n", feet.links.size(),
              to_string(feet.rule), describe(feet.rule));
  for (int l : feet.links) std::printf("  %-22s %s\n", m.links[l].name.c_str(), collision_text(m.links[l]).c_str());
  std::string others;
  for (int l : collision_end_links(m))
    if (std::find(feet.links.begin(), feet.links.end(), l) == feet.links.end())
      others += (others.empty() ? "" : ", ") + m.links[l].name + " (" + collision_text(m.links[l]) + ")";
  if (!others.empty()) std::printf("  not feet: end links %s\n", others.c_str());
}

}  // namespace

int model_info_command(const std::string& path) {
  LoadedModel file;
  Feet feet;
  try {
    file = load_model(path);
    feet = default_feet(file.spec, file.twin ? &*file.twin : nullptr);
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  const ModelSpec& m = file.spec;
  constexpr double kRadToDeg = 180.0 / std::numbers::pi;
  std::printf("model %s (%s)\n\n", m.name.c_str(), m.path.c_str());

  // Links.
  std::printf("%zu links\n  %-22s %9s  %-22s %s\n", m.links.size(), "link", "mass_kg", "parent joint",
              "collision/visual");
  for (const LinkSpec& l : m.links)
    std::printf("  %-22s %9.4f  %-22s %zu/%zu\n", l.name.c_str(), l.mass_kg,
                l.parent_joint < 0 ? "(root)" : m.joints[l.parent_joint].name.c_str(), l.collisions.size(),
                l.visuals.size());

  // Joints, with limits in degrees (revolute) or millimetres (prismatic).
  std::printf("\n%zu joints\n  %-20s %-10s %-18s %-18s %21s %9s %9s\n", m.joints.size(), "joint", "type", "parent",
              "child", "limits", "effort", "velocity");
  for (const JointSpec& j : m.joints) {
    char limits[64] = "-";
    const bool linear = j.type == JointType::kPrismatic;
    if (j.has_position_limits) {
      const double s = linear ? 1000.0 : kRadToDeg;
      std::snprintf(limits, sizeof limits, "%.1f..%.1f %s", j.lower * s, j.upper * s, linear ? "mm" : "deg");
    }
    std::printf("  %-20s %-10s %-18s %-18s %21s %7.2f%s %7.2f%s\n", j.name.c_str(), to_string(j.type),
                m.links[j.parent_link].name.c_str(), m.links[j.child_link].name.c_str(), limits, j.effort,
                linear ? "N " : "Nm", j.velocity, linear ? "m/s" : "r/s");
  }

  // Masses: total, and each subtree hanging from the root (the legs of a legged robot).
  std::printf("\ntotal mass %.4f kg (root link %.4f kg)\n", m.total_mass_kg(), m.links[0].mass_kg);
  for (int j : m.links[0].child_joints)
    std::printf("  subtree %-20s %.4f kg\n", m.links[m.joints[j].child_link].name.c_str(),
                m.subtree_mass_kg(m.joints[j].child_link));
  print_feet(m, feet);
  return kExitOk;
}

}  // namespace hyperdog::sim
