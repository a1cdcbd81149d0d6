#pragma once
// The controller's model-derived parameters (geometry, limits, neutral points, servo
// calibration) from the one model file: used at run time by the twin and, through a
// generated header, at build time by the firmware and the controller tests.

#include <string>

#include "hyperdog/controller/params.hpp"
#include "sim/model/twin_spec.hpp"
#include "sim/model/urdf_model.hpp"

namespace hyperdog::sim {

/// Masses of the links the controller's tests use as a centre-of-mass oracle [kg].
struct LegMassModel {
  double body_kg = 0;
  double hip_link_kg = 0;
  double upper_kg = 0;
  double lower_kg = 0;
  double paw_kg = 0;
};

/// Fills the model-derived fields of ControllerParams (the rest keep their named defaults).
/// Throws ModelError naming the joint when the URDF does not have the shape the controller
/// assumes (joint types, axes, a knee servo on the upper joint's axis).
controller::ControllerParams controller_params_from(const ModelSpec& model, const TwinSpec& twin);

/// Link masses of leg 0 and of the root link (the legs are checked to be alike).
LegMassModel leg_masses_from(const ModelSpec& model, const TwinSpec& twin);

/// What a generated header is made from: the model-derived parameters, the set after a
/// parameter file (equal to `model` without one) and that set's hash.
struct ParamsHeaderInput {
  controller::ControllerParams model;   // controller_params_from the model file
  controller::ControllerParams params;  // model + the parameter file's values
  std::string model_source;             // the model file, for the header's first line
  std::string params_source;            // the parameter file; empty: none
  std::string sha256;                   // hash of `params` (params_sha256, 64 hex digits)
};

/// C++ header text that rebuilds the same parameters (`hyperdog::model::controller_params()`:
/// the model's values, then every tunable the parameter file changed, by the member paths of
/// controller::kParamTable) and masses (`hyperdog::model::kLegMasses`), every float printed to
/// round-trip exactly; `hyperdog::model::kParamsSha256` and the macro HYPERDOG_PARAMS_SHA256
/// hold the set's hash.
std::string controller_params_header(const ParamsHeaderInput& in, const LegMassModel& masses);

}  // namespace hyperdog::sim
