// The feet of a model: named, or by the first default rule that finds any.

#include "sim/model/feet.hpp"

#include <algorithm>
#include <cctype>

#include "sim/model/model_error.hpp"

namespace hyperdog::sim {
namespace {

bool name_says_foot(const std::string& name) {
  std::string lower = name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower.find("foot") != std::string::npos || lower.find("paw") != std::string::npos;
}

bool all_spheres(const LinkSpec& l) {
  return std::all_of(l.collisions.begin(), l.collisions.end(),
                     [](const ShapeSpec& c) { return c.type == ShapeType::kSphere; });
}

}  // namespace

std::vector<int> collision_end_links(const ModelSpec& model) {
  // Children come after their parents: one pass from the back marks every link with collision
  // geometry somewhere below it.
  const size_t n = model.links.size();
  std::vector<bool> below(n, false);
  for (size_t l = n; l-- > 1;) {
    const int parent = model.joints[static_cast<size_t>(model.links[l].parent_joint)].parent_link;
    if (below[l] || !model.links[l].collisions.empty()) below[static_cast<size_t>(parent)] = true;
  }
  std::vector<int> out;
  for (size_t l = 0; l < n; ++l)
    if (!model.links[l].collisions.empty() && !below[l]) out.push_back(static_cast<int>(l));
  return out;
}

Feet default_feet(const ModelSpec& model, const TwinSpec* twin) {
  Feet f;
  if (twin && !twin->paws.empty()) {
    f.rule = FeetRule::kTwinPaws;
    for (const PawSpec& paw : twin->paws) {
      const int j = model.find_joint(paw.joint);
      if (j < 0) throw ModelError(paw.source.prefix() + ": joint '" + paw.joint + "' is not in the URDF");
      f.links.push_back(model.joints[static_cast<size_t>(j)].child_link);
    }
    std::sort(f.links.begin(), f.links.end());
    return f;
  }
  const std::vector<int> ends = collision_end_links(model);
  for (const FeetRule rule : {FeetRule::kFootNames, FeetRule::kSphereEnds}) {
    f.rule = rule;
    f.links.clear();
    for (int l : ends) {
      const LinkSpec& link = model.links[static_cast<size_t>(l)];
      if (rule == FeetRule::kFootNames ? name_says_foot(link.name) : all_spheres(link)) f.links.push_back(l);
    }
    if (!f.links.empty()) return f;
  }
  f.rule = FeetRule::kCollisionEnds;
  f.links = ends;
  return f;
}

std::string foot_problem(const ModelSpec& model, const std::string& name) {
  const int l = model.find_link(name);
  if (l < 0) return "is not a link of model '" + model.name + "'";
  if (model.links[static_cast<size_t>(l)].collisions.empty())
    return "has no collision geometry: a foot is what touches the ground";
  return "";
}

const char* to_string(FeetRule rule) {
  switch (rule) {
    case FeetRule::kNamed:
      return "named";
    case FeetRule::kTwinPaws:
      return "twin paws";
    case FeetRule::kFootNames:
      return "foot names";
    case FeetRule::kSphereEnds:
      return "sphere ends";
    case FeetRule::kCollisionEnds:
      return "collision ends";
  }
  return "?";
}

const char* describe(FeetRule rule) {
  switch (rule) {
    case FeetRule::kNamed:
      return "named by the scenario (model: feet:)";
    case FeetRule::kTwinPaws:
      return "the <twin> element's paws (the child links of its <paw> joints)";
    case FeetRule::kFootNames:
      return "end links whose name contains foot or paw";
    case FeetRule::kSphereEnds:
      return "end links whose collision geometry is all spheres";
    case FeetRule::kCollisionEnds:
      return "every end link with collision geometry (no link is named *foot*/*paw* or has sphere collision "
             "only: name the feet with a scenario's model: feet:)";
  }
  return "?";
}

}  // namespace hyperdog::sim
