#pragma once
// The model file read once: the URDF's standard elements (ModelSpec) and, when the file has
// one, its <twin> extension element (TwinSpec), parsed from the same text. Every part of a
// run (the world builder, the twin, the controller's parameters, the video) takes this value.

#include <optional>
#include <string>

#include "sim/model/twin_spec.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim {

struct LoadedModel {
  ModelSpec spec;                // links, joints, shapes (generic URDF)
  std::optional<TwinSpec> twin;  // the <twin> element; empty when the file has none
};

/// Reads the model file once and parses both parts. Throws ModelError naming the file (and
/// the line and element for a malformed one), also when it cannot be read.
LoadedModel load_model(const std::string& path);

/// Same from text; `path` names it in messages and anchors relative mesh paths.
LoadedModel parse_model(const std::string& xml, const std::string& path);

}  // namespace hyperdog::sim
