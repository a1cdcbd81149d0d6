#pragma once
// Firmware-in-the-loop: the firmware's own sources (main loop, drivers, link decoder, the
// controller linked unchanged), built for the host, driven by the twin. One host board
// (emulated PCA9685, GY-91 chips, ADC, link UART, clock) and one Firmware on it.
//
// Per controller tick (tick()):
//   clock <- t + boot lead; gamepad frame (link protocol) -> link UART when a message is due;
//   true servo currents -> ADC codes; the twin's potentiometer readings -> ADS7828 codes; the
//   twin's IMU readings -> MPU-9250 registers; true base pose -> AK8963 / BMP280 registers;
//   Firmware::tick(); the servos' pulses are decoded from the PCA9685 registers (pulses()).

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>

#include "host/host_hal.hpp"
#include "hyperdog/controller/controller.hpp"
#include "hyperdog/firmware/firmware.hpp"
#include "sim/physics/world.hpp"
#include "sim/run/external_controller.hpp"
#include "sim/run/scenario_sim.hpp"
#include "sim/twin/hyperdog_twin.hpp"

namespace hyperdog::sim {

/// The firmware boots this long before the scenario's t = 0 (PCA9685 set-up: its oscillator
/// needs 500 us after wake), so its first tick at t = 0 can already energise the outputs [us].
inline constexpr uint64_t kFirmwareBootLead_us = 1000;
/// Earth's field at the robot, world frame (x north, z up): ~48 uT, 65 deg dip [uT].
inline const Eigen::Vector3d kEarthField_world_uT{20.0, 0.0, -44.0};
/// Barometer environment: ISA sea level at z = 0 and a constant air temperature.
inline constexpr double kSeaLevelPressure_Pa = 101325.0;
inline constexpr double kAirTemperature_C = 20.0;

/// What the emulated board carries (tests and studies switch parts off).
struct FirmwareLoopOptions {
  bool angle_feedback = true;           // potentiometer ADCs on the board (false: the last command is the feedback)
  firmware::AttitudeParams attitude{};  // the firmware's attitude estimator (default: FirmwareConfig's)
  bool pwm_frame_snapshot = true;       // one PWM frame from one controller output (FirmwareConfig's)
};

class FirmwareInLoop final : public ExternalController {
 public:
  /// `params`: the controller parameters the in-process controller would use (model file +
  /// scenario); PWM oscillator and current-sensor scale come from the twin's parameters.
  /// Boots the firmware (Firmware::init at -kFirmwareBootLead_us relative to t = 0).
  FirmwareInLoop(const controller::ControllerParams& params, const TwinParams& twin,
                 const FirmwareLoopOptions& options = {});
  FirmwareInLoop(const FirmwareInLoop&) = delete;
  FirmwareInLoop& operator=(const FirmwareInLoop&) = delete;

  /// One firmware tick at scenario time `time_us` (every controller period). With
  /// `gamepad_message`, `pad` goes over the link as one encoded frame (sequence + 1).
  /// Sensors come from the true state after the last physics step.
  void tick(uint64_t time_us, bool gamepad_message, const controller::Gamepad& pad, const HyperdogTwin& twin,
            const Robot& robot) override;

  /// Pulse width of each servo channel decoded from the emulated PCA9685's registers [us]
  /// (0 = full-off, servo limp).
  std::array<float, kNumServos> pulses() const override;

  /// The firmware refreshes one leg per tick in ticks 0..3 of its 20 ms frame: the twin's
  /// PWM frame samples the registers after the last leg's write.
  int pwm_phase_ticks() const override { return kNumLegs - 1; }

  /// The firmware's cut-off channels, their largest heat state and rejected commands (its
  /// status), the ticks that found its watchdog expired, and the cut-off rule in force.
  ProtectionStatus protection() const override;

  /// Replaces the firmware's servo protection (a per-robot setting of FirmwareConfig; tests
  /// and studies). Takes effect at the next tick.
  void set_protection(const firmware::ServoProtectionParams& p);

  /// The firmware's controller output (telemetry), status counters, and the board.
  const controller::ControllerOutput& output() const override { return fw_.output(); }
  const firmware::FirmwareStatus& status() const { return fw_.status(); }
  const firmware::Firmware& firmware() const { return fw_; }
  const firmware::host::HostBoard& board() const { return board_; }

 private:
  firmware::FirmwareConfig config_;  // before fw_: Firmware keeps a reference
  firmware::host::HostBoard board_;
  firmware::Firmware fw_;
  uint16_t sequence_ = 0;         // next link frame's number
  uint32_t watchdog_resets_ = 0;  // ticks that found the watchdog expired
  std::string cutoff_rule_;       // the protection's rule, for its events
};

/// The factory ScenarioSim and RunOptions take to run the firmware in the loop.
ExternalControllerFactory firmware_in_loop(const FirmwareLoopOptions& options = {});

/// The firmware in the loop of a simulation; null when it runs without one.
FirmwareInLoop* firmware_of(ScenarioSim& sim);
const FirmwareInLoop* firmware_of(const ScenarioSim& sim);

}  // namespace hyperdog::sim
