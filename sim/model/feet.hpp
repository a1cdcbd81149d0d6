#pragma once
// The feet of a model: the links it stands on. One selection per run feeds everything that
// asks about feet: the telemetry's foot columns, stance slip, the expectations' foot forces
// (`standing`, `max_stance_slip`), the divergence checker's link speeds and the placement of
// the robot on the terrain.
//
// Named feet (a scenario's `model: feet:`) win. Without names, the first of these rules that
// finds at least one link gives them:
//   1. twin paws:      the model's <twin> element names them: the child links of its <paw> joints;
//   2. foot names:     end links whose name contains "foot" or "paw" (ASCII, any case);
//   3. sphere ends:    end links whose collision geometry is all spheres;
//   4. collision ends: every end link (the last resort; model-info warns about it).
// An end link has collision geometry and no link below it has any: a collision-free frame
// below a foot (a sensor or tip frame) does not stop it being one. Default feet are in link
// order (ModelSpec::links, depth first); named feet in the order named. sim/README.md, "Feet".

#include <string>
#include <vector>

#include "sim/model/twin_spec.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim {

/// Why the links are the feet.
enum class FeetRule {
  kNamed,          // named in the scenario (`model: feet:`)
  kTwinPaws,       // the <twin> element's paws
  kFootNames,      // end links named *foot* or *paw*
  kSphereEnds,     // end links with sphere collision geometry only
  kCollisionEnds,  // every end link with collision geometry
};

struct Feet {
  std::vector<int> links;  // ModelSpec link indices
  FeetRule rule = FeetRule::kCollisionEnds;
};

/// The feet by the default rules (1-4 above); `twin` may be null. Throws ModelError naming the
/// <paw> element when one of the twin's paw joints is not a joint of `model`. Empty links only
/// for a model without collision geometry.
Feet default_feet(const ModelSpec& model, const TwinSpec* twin);

/// The end links: links with collision geometry and none below them, in link order.
std::vector<int> collision_end_links(const ModelSpec& model);

/// Why the link called `name` cannot be a foot of `model` ("is not a link of model 'm'", "has
/// no collision geometry"), or empty when it can.
std::string foot_problem(const ModelSpec& model, const std::string& name);

/// "named", "twin paws", "foot names", "sphere ends", "collision ends".
const char* to_string(FeetRule rule);
/// The rule in a sentence, for model-info and messages: "end links whose name contains foot or paw".
const char* describe(FeetRule rule);

}  // namespace hyperdog::sim
