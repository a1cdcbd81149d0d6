// Bare-metal link check (cross build only): one controller instance, one step. Linked with
// malloc wrapped to an undefined symbol, so any heap use in the controller breaks the link.
#include "hyperdog/controller/controller.hpp"

namespace {
hyperdog::controller::ControllerParams g_params;
hyperdog::controller::ControllerState g_state;
hyperdog::controller::ControllerInput g_input;
hyperdog::controller::ControllerOutput g_output;
}  // namespace

int main() {
  hyperdog::controller::init(g_params, g_state);
  for (uint64_t t_us = 0; t_us < 1000000; t_us += 1000) {
    g_input.time_us = t_us;
    hyperdog::controller::step(g_params, g_state, g_input, g_output);
  }
  return g_output.servos_enabled ? 0 : 1;
}
