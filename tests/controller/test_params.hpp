// The one source of controller parameters and model masses for every controller test: the
// header generated at build time from models/hyperdog.urdf (sim/app/gen_params.cpp).
#pragma once

#include "hyperdog/controller/params.hpp"
#include "hyperdog/model/model_params.hpp"

namespace hyperdog::controller::test {

/// Controller parameters of the model.
inline ControllerParams model_params() {
  return model::controller_params();
}

/// Link masses of one leg and of the body, with their centres of mass (in the link frames).
struct ModelMasses {
  double body_kg = 0;      // at the body origin
  double hip_link_kg = 0;  // at the hip-link midpoint: (0, hip_link/2, 0) in the hip link
  double upper_kg = 0;     // at (0, 0, -upper/2) in the upper link
  double lower_kg = 0;     // at (0, 0, -lower/2) in the lower link
  double paw_kg = 0;       // at the paw centre
};

/// Masses of the model (the URDF puts each link's centre of mass where the comments say).
inline ModelMasses model_masses() {
  const model::LegMasses& m = model::kLegMasses;
  return ModelMasses{m.body_kg, m.hip_link_kg, m.upper_kg, m.lower_kg, m.paw_kg};
}

}  // namespace hyperdog::controller::test
