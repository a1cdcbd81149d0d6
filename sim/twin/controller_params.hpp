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

/// C++ header text that rebuilds the same parameters (`hyperdog::model::controller_params()`)
/// and masses (`hyperdog::model::leg_masses()`), every float printed to round-trip exactly.
std::string controller_params_header(const controller::ControllerParams& p, const LegMassModel& masses,
                                     const std::string& source);

}  // namespace hyperdog::sim
