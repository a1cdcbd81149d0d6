#pragma once
// A controller that runs outside this process's controller::step and drives the twin through
// its servo pulses: the firmware on an emulated board (sim/app/firmware_loop.hpp) is one.
// ScenarioSim knows only this interface, so the run library never includes firmware code;
// the command-line program, which knows both, plugs the firmware in.

#include <array>
#include <cstdint>
#include <functional>
#include <memory>

#include "hyperdog/controller/controller.hpp"
#include "sim/twin/hyperdog_twin.hpp"

namespace hyperdog::sim {

/// The protections of an external controller that have acted since it started (what the
/// firmware reports in its status; counters never decrease).
struct ProtectionStatus {
  uint16_t latched_channels = 0;   // servo protection: bit = servo channel cut off (de-energised)
  uint32_t rejected_commands = 0;  // servo commands rejected (non-finite angle; previous pulse held)
  uint32_t watchdog_resets = 0;    // ticks that found the watchdog expired (a real MCU would reset there)
  float thermal_load_max = 0.0f;   // largest servo heat state in units of its cut-off level (1 = cut off)
  const char* cutoff_rule = "";    // what cuts a channel off, one phrase (owned by the controller)
};

class ExternalController {
 public:
  virtual ~ExternalController() = default;

  /// One controller tick at scenario time `time_us` (every controller period). With
  /// `gamepad_message`, `pad` is the gamepad message due now. Sensors come from the true
  /// state after the last physics step.
  virtual void tick(uint64_t time_us, bool gamepad_message, const controller::Gamepad& pad, const HyperdogTwin& twin,
                    const Robot& robot) = 0;
  /// The servo pulse of each channel now [us] (0 = off, servo limp); read at each PWM frame.
  virtual std::array<float, kNumServos> pulses() const = 0;
  /// The controller's last output (telemetry, expectations).
  virtual const controller::ControllerOutput& output() const = 0;
  /// Controller ticks from the start of a PWM frame until its pulses are all written: the
  /// twin's PWM frame samples pulses() that many ticks after each 20 ms boundary.
  virtual int pwm_phase_ticks() const = 0;
  /// The protections that have acted so far (read after every step for the run's events).
  virtual ProtectionStatus protection() const = 0;
};

/// Makes the external controller of a run from the controller parameters the in-process
/// controller would use (model file + scenario) and the twin's parameters.
using ExternalControllerFactory =
    std::function<std::unique_ptr<ExternalController>(const controller::ControllerParams&, const TwinParams&)>;

}  // namespace hyperdog::sim
