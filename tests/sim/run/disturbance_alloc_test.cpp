// The disturbance player allocates nothing per step, whatever is due in it: pushes starting,
// acting and ending, a friction change, servo and IMU faults (under the allocation guard).

#include <gtest/gtest.h>

#include "sim/run/disturbance_player.hpp"
#include "sim/scenario/scenario.hpp"
#include "sim/twin/hyperdog_twin.hpp"
#include "tests/common/alloc_guard.hpp"

#ifndef HYPERDOG_MODEL
#error "HYPERDOG_MODEL must name models/hyperdog.urdf"
#endif

namespace hyperdog::sim {
namespace {

TEST(DisturbanceAlloc, BeforeStepAllocatesNothing) {
  const Scenario s = parse_scenario(std::string("duration_s: 1.0\nmodel: ") + HYPERDOG_MODEL + R"(
disturbances:
  - push: {t: 0.1, force_N: [0, 20, 0], duration_s: 0.2, point_m: [0, 0, 0.05]}
  - push: {t: 0.15, impulse_Ns: [0, 3, 0]}
  - push: {t: 0.15, force_N: [5, 0, 0], duration_s: 0.001}
  - friction: {t: 0.2, surface: "*", value: 0.3}
  - servo_fault: {t: 0.3, servo: FR_lower_joint, mode: weak, torque_scale: 0.4}
  - servo_fault: {t: 0.3, servo: 4, mode: stuck}
  - servo_fault: {t: 0.4, servo: 7, mode: dead}
  - imu_fault: {t: 0.5, mode: noisy, gyro_noise_dps: 5}
  - imu_fault: {t: 0.6, mode: stuck}
)",
                                    "/tmp/alloc.yaml");
  const ModelSpec m = load_urdf(HYPERDOG_MODEL);
  World world;
  RobotOptions o;
  o.base_pose.translation() = Eigen::Vector3d(0, 0, 0.3);
  Robot& robot = world.add_robot(m, o);
  HyperdogTwin twin(make_twin_params(m, parse_twin_spec_file(HYPERDOG_MODEL), world.params()), robot, 1);
  DisturbancePlayer player(s, world, robot, &twin);
  DisturbancePlayer nothing(
      parse_scenario(std::string("duration_s: 1.0\nmodel: ") + HYPERDOG_MODEL + "\n", "/tmp/none.yaml"), world, robot,
      &twin);

  for (int64_t step = 0; step < 1000; ++step) {
    {
      hyperdog::test::LimitMalloc guard;
      player.before_step(step);
      nothing.before_step(step);
    }
    twin.apply_actuators();
    world.step();
    twin.update_sensors();
  }
}

}  // namespace
}  // namespace hyperdog::sim
