// hyperdog_bench_vs_mujoco: MuJoCo and the twin, alternately, on the same workloads: steps
// per second of each and the median over pairs of their ratio (sim/mujoco/README.md).
// The only program that links MuJoCo; `hyperdog bench --vs-mujoco` runs it.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "sim/app/bench_workloads.hpp"
#include "sim/app/commands.hpp"
#include "sim/app/mujoco_drive.hpp"
#include "sim/model/model_error.hpp"
#include "sim/mujoco/mjcf.hpp"
#include "sim/mujoco/mujoco_robot.hpp"
#include "sim/run/scenario_sim.hpp"

namespace hyperdog::sim {
namespace {

// A standing robot's base may sink to this fraction of its height at the start.
constexpr double kMinHeightFraction = 0.7;

struct Options {
  std::string model = HYPERDOG_DEFAULT_MODEL;
  double seconds = 5.0;  // simulated seconds timed per run
  int repeat = 5;        // pairs (one MuJoCo run and one twin run each)
  std::string params_file;
  std::string write_mjcf;             // not empty: write the MJCF there and stop
  std::string friction = "explicit";  // explicit: the twin's friction laws as forces; constraint: frictionloss
  std::string contact_model;          // the twin's paw contact (empty: the world's default)
  MjcfOptions mjcf;
};

// One timed run of either engine.
struct RunResult {
  double steps_per_s = 0;
  double initial_z_m = 0;             // base height at the start, before settling [m]
  double start_z_m = 0, end_z_m = 0;  // base height after settling and at the end [m]
  double forward_m = 0;               // base x travelled while timed [m]
  double solver_iterations = 0;       // MuJoCo: mean per step
  double contacts = 0;                // MuJoCo: mean per step
};

std::string first_line_with(const char* path, const std::string& key) {
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(key, 0) == 0) {
      const size_t colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return in ? a + " " + b + " " + c : "unknown";
}

using Clock = std::chrono::steady_clock;

RunResult run_mujoco(const BenchWorkload& wl, const ScenarioSim& start, MujocoRobot& robot, int64_t steps,
                     bool robot_friction_loss) {
  MujocoDrive drive(start, robot, !robot_friction_loss);
  RunResult r;
  r.initial_z_m = robot.base_pose().translation().z();
  for (int k = 0; k < kBenchSettleSteps; ++k) drive.step();
  r.start_z_m = robot.base_pose().translation().z();
  const double x0 = robot.base_pose().translation().x();
  int64_t iterations = 0, contacts = 0;
  const auto t0 = Clock::now();
  for (int64_t k = 0; k < steps; ++k) {
    if (wl.targets) wl.targets(robot.time_s(), drive.hold_target());
    drive.step();
    iterations += robot.data()->solver_iter;
    contacts += robot.data()->ncon;
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.steps_per_s = static_cast<double>(steps) / wall_s;
  r.end_z_m = robot.base_pose().translation().z();
  r.forward_m = robot.base_pose().translation().x() - x0;
  r.solver_iterations = static_cast<double>(iterations) / static_cast<double>(steps);
  r.contacts = static_cast<double>(contacts) / static_cast<double>(steps);
  return r;
}

// Exactly what `hyperdog bench` times for a twin workload.
RunResult run_twin(const BenchWorkload& wl, const LoadedModel& file, int64_t steps) {
  ScenarioSim sim(wl.scenario, file);
  RunResult r;
  r.initial_z_m = sim.robot().base_pose().translation().z();
  for (int k = 0; k < kBenchSettleSteps; ++k) sim.step();
  r.start_z_m = sim.robot().base_pose().translation().z();
  const double x0 = sim.robot().base_pose().translation().x();
  const auto t0 = Clock::now();
  for (int64_t k = 0; k < steps; ++k) {
    if (wl.targets) wl.targets(sim.world().time_s(), sim.hold().target);
    sim.step();
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  r.steps_per_s = static_cast<double>(steps) / wall_s;
  r.end_z_m = sim.robot().base_pose().translation().z();
  r.forward_m = sim.robot().base_pose().translation().x() - x0;
  return r;
}

// The MuJoCo settings for a workload's scenario: its friction coefficients.
MjcfOptions options_for(const MjcfOptions& base, const ScenarioSim& start) {
  MjcfOptions o = base;
  o.timestep_s = start.scenario().timestep_s;
  o.ground_friction = start.scenario().terrain.ground_friction;
  o.robot_friction = start.scenario().robot_friction;
  return o;
}

bool standing(const RunResult& r) {
  return r.start_z_m >= kMinHeightFraction * r.initial_z_m && r.end_z_m >= kMinHeightFraction * r.initial_z_m;
}

int write_mjcf_file(const Options& opt, const LoadedModel& file, const std::vector<BenchWorkload>& workloads) {
  // The robot placed as the stand workload starts (MuJoCo's own tools then show it standing).
  const ScenarioSim start(workloads.front().scenario, file);
  MjcfOptions o = options_for(opt.mjcf, start);
  o.base_pose = start.robot().base_pose();
  for (size_t j = 0; j < file.spec.joints.size(); ++j)
    o.start_joints.push_back(start.robot().joint_position(static_cast<int>(j)));
  const Mjcf mjcf = write_mjcf(file, o);
  std::ofstream out(opt.write_mjcf);
  out << mjcf.xml;
  out.close();
  if (!out) {
    std::fprintf(stderr, "error: %s: cannot write the MJCF\n", opt.write_mjcf.c_str());
    return kExitBadInput;
  }
  std::printf("%s: MJCF of %s, %d moving joints, %d servo actuators\n", opt.write_mjcf.c_str(), file.spec.name.c_str(),
              mjcf.moving_joints, mjcf.servo_actuators);
  for (const std::string& n : mjcf.notes) std::printf("  note: %s\n", n.c_str());
  return kExitOk;
}

int bench(const Options& opt) {
  LoadedModel file;
  ParamSettings params;
  try {
    file = load_model(opt.model);
    if (!opt.params_file.empty()) params = load_params_file(opt.params_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  if (!file.twin) {
    std::fprintf(stderr, "error: %s: the side-by-side benchmark needs a model with a <twin> element (servos, paws)\n",
                 opt.model.c_str());
    return kExitBadInput;
  }
  std::vector<BenchWorkload> workloads;
  for (BenchWorkload& wl : bench_workloads(file, opt.model, params))
    if (wl.twin) workloads.push_back(std::move(wl));
  if (!opt.contact_model.empty()) {
    PawContact contact{};
    parse_paw_contact(opt.contact_model, contact);  // checked by the option's IsMember
    for (BenchWorkload& wl : workloads) wl.scenario.contact_model = contact;
  }
  if (!opt.write_mjcf.empty()) return write_mjcf_file(opt, file, workloads);

  std::printf("hyperdog_bench_vs_mujoco: %s, MuJoCo %s against the twin, %.0f Hz physics\n", file.spec.name.c_str(),
              mj_versionString(), 1.0 / workloads.front().scenario.timestep_s);
  std::printf("  %.2f s simulated per run (after %d s settling), %d alternating pairs, one thread, not pinned\n",
              opt.seconds, kBenchSettleSteps / 1000, opt.repeat);
  std::printf("  CPU: %s; load average %s\n", first_line_with("/proc/cpuinfo", "model name").c_str(),
              load_average().c_str());
  std::printf(
      "  MuJoCo: Euler, %s, %s cone, at most %d iterations, tolerance %g, contact solref %g, limits %g, friction: "
      "%s\n",
      opt.mjcf.solver.c_str(), opt.mjcf.cone.c_str(), opt.mjcf.iterations, opt.mjcf.tolerance,
      opt.mjcf.contact_timeconst_s, opt.mjcf.limit_timeconst_s,
      opt.mjcf.friction_loss ? "frictionloss constraints" : "the twin's law, explicit");
  std::printf("  twin: paw contact %s\n",
              opt.contact_model.empty() ? "solver (the default)" : opt.contact_model.c_str());
  bool all_up = true;
  try {
    for (const BenchWorkload& wl : workloads) {
      const ScenarioSim start(wl.scenario, file);
      const Mjcf mjcf = write_mjcf(file, options_for(opt.mjcf, start));
      MujocoRobot robot(mjcf.xml, file);
      const auto steps = static_cast<int64_t>(std::llround(opt.seconds / wl.scenario.timestep_s));
      std::vector<double> ratios;
      std::vector<RunResult> mj, tw;
      for (int pair = 0; pair < opt.repeat; ++pair) {
        // Alternate which engine goes first, so neither always runs on a warmer cache.
        if (pair % 2 == 0) mj.push_back(run_mujoco(wl, start, robot, steps, opt.mjcf.friction_loss));
        tw.push_back(run_twin(wl, file, steps));
        if (pair % 2 == 1) mj.push_back(run_mujoco(wl, start, robot, steps, opt.mjcf.friction_loss));
        ratios.push_back(tw.back().steps_per_s / mj.back().steps_per_s);
      }
      std::vector<double> mj_rates, tw_rates;
      for (const RunResult& r : mj) mj_rates.push_back(r.steps_per_s);
      for (const RunResult& r : tw) tw_rates.push_back(r.steps_per_s);
      const RunResult& m = mj.back();
      const RunResult& t = tw.back();
      const bool up = standing(m) && standing(t);
      all_up = all_up && up;
      std::printf("  %-14s MuJoCo %8.0f steps/s  twin %8.0f steps/s  twin/MuJoCo %.3f (min %.3f, max %.3f)\n",
                  wl.key.c_str(), bench_median(mj_rates), bench_median(tw_rates), bench_median(ratios),
                  *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()));
      std::printf("  %-14s base z MuJoCo %.3f m, twin %.3f m (after settling %.3f, %.3f)", "", m.end_z_m, t.end_z_m,
                  m.start_z_m, t.start_z_m);
      if (wl.scenario.drive == Drive::kController)
        std::printf("; forward MuJoCo %.3f m, twin %.3f m", m.forward_m, t.forward_m);
      // MuJoCo's own warnings (e.g. too many contacts for its buffers) make the run no benchmark either.
      int warnings = 0;
      for (const mjWarningStat& w : robot.data()->warning) warnings += w.number;
      if (warnings > 0) {
        std::printf("; MuJoCo warned %d times (mjData::warning)", warnings);
        all_up = false;
      }
      std::printf("; MuJoCo %.2f solver iterations, %.1f contacts per step%s\n", m.solver_iterations, m.contacts,
                  up ? "" : "; DOWN: a robot fell, this workload's figures are not a benchmark");
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return kExitBadInput;
  }
  return all_up ? kExitOk : kExitFailed;
}

}  // namespace
}  // namespace hyperdog::sim

int main(int argc, char** argv) {
  using hyperdog::sim::kExitBadInput;
  hyperdog::sim::Options opt;
  CLI::App app{
      "MuJoCo and the twin, alternately, on the same workloads (stand, step in place, trot): steps per "
      "second and the median ratio twin/MuJoCo over the pairs"};
  app.add_option("--model", opt.model, "Model file")->capture_default_str();
  app.add_option("--seconds", opt.seconds, "Simulated seconds timed per run")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--repeat", opt.repeat, "Alternating pairs (a MuJoCo run and a twin run each)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--params", opt.params_file, "Controller parameter file (the trot's controller, on both engines)");
  app.add_option("--write-mjcf", opt.write_mjcf, "Write the MJCF of the model to this file and stop");
  app.add_option("--contact-model", opt.contact_model, "The twin's paw contact: solver or compliant (default: solver)")
      ->check(CLI::IsMember({"solver", "compliant"}));
  app.add_option("--solver", opt.mjcf.solver, "MuJoCo's solver")
      ->capture_default_str()
      ->check(CLI::IsMember({"PGS", "CG", "Newton"}));
  app.add_option("--iterations", opt.mjcf.iterations, "MuJoCo's solver iterations per step, at most")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--friction", opt.friction,
                 "MuJoCo's joint and servo friction: the twin's law as explicit forces, or MuJoCo's frictionloss "
                 "constraints")
      ->capture_default_str()
      ->check(CLI::IsMember({"explicit", "constraint"}));
  app.add_option("--servo-gain-scale", opt.mjcf.servo_gain_scale,
                 "MuJoCo's servo kp and kv times this (0: off; the robot then falls and the run says DOWN)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.footer(
      "Exit codes: 0 done, 1 a robot fell on either engine or MuJoCo warned (the figures are no benchmark), 2 bad "
      "input.");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  opt.mjcf.friction_loss = opt.friction == "constraint";
  return hyperdog::sim::bench(opt);
}
