// The header hyperdog_gen_params writes with a parameter file (built from
// data/tuned_params.yaml at build time and compiled here) holds the same set the run resolves
// from the model file and that parameter file at run time, and the same hash.

#include <gtest/gtest.h>

#include <cstring>

#include "hyperdog/tuned/model_params.hpp"
#include "sim/model/loaded_model.hpp"
#include "sim/scenario/params_yaml.hpp"
#include "sim/twin/controller_params.hpp"

namespace hyperdog::sim {
namespace {

TEST(GeneratedParams, HeaderWithAParameterFileEqualsTheRunTimeSetAndHash) {
  const LoadedModel m = load_model(HYPERDOG_MODEL);
  const controller::ControllerParams model = controller_params_from(m.spec, *m.twin);
  controller::ControllerParams run_time = model;
  apply_params(load_params_file(HYPERDOG_TUNED_PARAMS), run_time, HYPERDOG_TUNED_PARAMS);
  const controller::ControllerParams header = hyperdog::model::controller_params();
  // Every tunable, and the model-only geometry, limits and neutral points.
  for (const controller::ParamDesc& d : controller::kParamTable)
    EXPECT_EQ(controller::param_value(d, header), controller::param_value(d, run_time)) << d.name;
  EXPECT_EQ(std::memcmp(&header.leg, &run_time.leg, sizeof header.leg), 0);
  EXPECT_EQ(std::memcmp(&header.joint_limit, &run_time.joint_limit, sizeof header.joint_limit), 0);
  EXPECT_EQ(header.neutral_x_front_m, run_time.neutral_x_front_m);
  EXPECT_EQ(header.neutral_x_back_m, run_time.neutral_x_back_m);
  EXPECT_EQ(params_sha256(header), hyperdog::model::kParamsSha256);
  EXPECT_EQ(params_sha256(run_time), HYPERDOG_PARAMS_SHA256);
  // The file did change the set (the header is not the model's).
  EXPECT_EQ(header.gait.trot_cycle_us, 900000u);
  EXPECT_EQ(header.servo[11].direction, -1.0f);
  EXPECT_FALSE(header.feedback.attitude_enabled);
  EXPECT_EQ(param_differences(model, header).size(), 7u);
  EXPECT_NE(params_sha256(model), hyperdog::model::kParamsSha256);
}

}  // namespace
}  // namespace hyperdog::sim
