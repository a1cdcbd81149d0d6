// hyperdog run: one scenario, headless.

#include <cstdio>

#include "sim/app/commands.hpp"
#include "sim/model/model_error.hpp"
#include "sim/run/runner.hpp"

namespace hyperdog::sim {

int run_command(const RunArgs& args) {
  try {
    const Scenario s = load_scenario(args.scenario);
    RunOptions o;
    o.out_dir = args.out_dir;
    o.telemetry_rate_Hz = args.telemetry_rate_Hz;
    o.firmware_in_loop = args.firmware;
    const RunResult r = run_scenario(s, o);
    const Eigen::Vector3d p = r.final_base_pose.translation();
    std::printf("%s: %.3f s simulated in %.3f s wall (%.0f steps/s, %.0fx real time)\n", r.scenario.c_str(), r.sim_time_s,
                r.wall_time_s, r.steps_per_s, r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0.0);
    std::printf("  final base position [m]: %.4f %.4f %.4f\n", p.x(), p.y(), p.z());
    if (r.stance_phases > 0)
      std::printf("  moved %.3f m; %zu stance phases, slip per stance mean %.1f mm, max %.1f mm\n", r.distance_m,
                  r.stance_phases, r.mean_slip_m * 1000, r.max_slip_m * 1000);
    if (r.has_battery)
      std::printf("  energy: %.1f J, mean %.2f W at %.3f A; a full battery lasts %.0f min at this rate\n", r.energy_J,
                  r.mean_power_W, r.mean_current_A, r.projected_runtime_min);
    std::printf("  summary:   %s\n  telemetry: %s (%zu rows)\n", r.summary_path.c_str(), r.telemetry_path.c_str(), r.telemetry_rows);
    return kExitOk;
  } catch (const ModelError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const ScenarioError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  } catch (const RunError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
