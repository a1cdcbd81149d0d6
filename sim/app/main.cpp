// hyperdog: the HyperDog Twin command line.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

#include "sim/app/commands.hpp"
#include "sim/app/equivalence.hpp"
#include "sim/app/video_compare.hpp"
#include "sim/scenario/scenario.hpp"

#ifndef HYPERDOG_DEFAULT_MODEL
#define HYPERDOG_DEFAULT_MODEL "models/hyperdog.urdf"
#endif

namespace {

// --hud off|small|normal|large and --hud-scale F (a video's HUD size), for run and suite.
void add_hud_options(CLI::App* cmd, hyperdog::render::RenderOptions& render) {
  cmd->add_option_function<std::string>(
         "--hud",
         [&render](const std::string& size) {
           try {
             const double scale = hyperdog::render::parse_hud_size(size);
             render.hud = scale > 0.0;
             if (render.hud) render.hud_scale = scale;
           } catch (const hyperdog::render::RenderError& e) {
             throw CLI::ValidationError("--hud", e.what());
           }
         },
         "Video HUD: off, small, normal (default) or large")
      ->type_name("SIZE");
  cmd->add_option("--hud-scale", render.hud_scale, "Video HUD size as a factor of the normal size (0.25..8)")
      ->check(CLI::Range(0.25, 8.0));
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hyperdog::sim;
  CLI::App app{"HyperDog Twin: a physics-based digital twin of the HyperDog quadruped"};
  app.require_subcommand(1);

  // model-info
  std::string urdf;
  CLI::App* info = app.add_subcommand("model-info", "Print a model's links, joints, limits and masses");
  info->add_option("URDF", urdf, "Model file")->required();

  // render-check
  RenderCheckArgs rcheck;
  CLI::App* rcheck_cmd = app.add_subcommand(
      "render-check", "Render a model's visuals against its collision geometry: each link's silhouettes, the shadow");
  rcheck_cmd->add_option("URDF", rcheck.urdf, "Model file")->required();
  rcheck_cmd->add_option("--min-iou", rcheck.min_iou, "Least overlap (intersection over union) of a link's silhouettes")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  rcheck_cmd
      ->add_option("--min-shadow-iou", rcheck.min_shadow_iou, "Least overlap of the visuals' and collisions' shadows")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  rcheck_cmd->add_flag("--raw-mesh-vertices", rcheck.raw_mesh_vertices,
                       "Meshes as stored, without node transforms, unit or up axis (what the check catches)");
  rcheck_cmd->add_option("--out", rcheck.out_dir, "Each view as PNG: visual red, collision blue, both white");
  rcheck_cmd->footer("Exit codes: 0 visuals and collisions agree, 1 a mismatch, 2 bad input (model, mesh, options).");

  // run
  RunArgs run;
  CLI::App* run_cmd = app.add_subcommand("run", "Run one scenario headless and write summary.json and telemetry.csv");
  run_cmd->add_option("SCENARIO", run.scenario, "Scenario file (YAML)")->required();
  run_cmd->add_option("--out", run.out_dir, "Output folder (created if missing)")->required();
  run_cmd->add_option("--telemetry-rate", run.telemetry_rate_Hz, "Telemetry rate [Hz] (default: the scenario's)")
      ->check(CLI::PositiveNumber);
  run_cmd->add_option("--video", run.video.video_path, "Write an H.264 MP4 of the run (off-screen, no display)");
  run_cmd->add_option("--frames", run.video.frames_dir, "Write PNG frames into this folder");
  run_cmd->add_option("--fps", run.video.render.fps, "Video frame rate, frames on simulated time")
      ->capture_default_str();
  run_cmd->add_option("--camera", run.video.render.camera, "Camera: follow, fixed, side, top")->capture_default_str();
  run_cmd->add_option("--width", run.video.render.width, "Image width [px]")->capture_default_str();
  run_cmd->add_option("--height", run.video.render.height, "Image height [px]")->capture_default_str();
  add_hud_options(run_cmd, run.video.render);
  run_cmd->add_option(
      "--mcap", run.mcap_path,
      "Record the run as an MCAP file of ROS 2 messages (Foxglove, ros2 bag): PATH.partial until the end");
  run_cmd->add_option("--mcap-compression", run.mcap_compression, "MCAP chunk compression: none or zstd")
      ->check(CLI::IsMember({"none", "zstd"}))
      ->capture_default_str();
  run_cmd
      ->add_option_function<std::string>(
          "--seed",
          [&run](const std::string& text) {
            uint64_t seed = 0;
            if (!parse_seed(text, seed))
              throw CLI::ValidationError("--seed", "'" + text +
                                                       "' is not a seed: a non-negative integer below 2^64 "
                                                       "in decimal digits (as a scenario's `seed`)");
            run.seed = seed;
          },
          "Seed of the run's noise and of rough terrain without its own seed (default: the scenario's `seed`)")
      ->type_name("S");
  run_cmd->add_flag("--firmware", run.firmware,
                    "Firmware-in-the-loop: the firmware (host build) drives the twin through emulated chips");
  run_cmd->add_flag("--draw-pwm-phase", run.draw_pwm_phase,
                    "Draw the 50 Hz PWM frame's phase from the seed, uniform over the frame (a controller-drive "
                    "scenario without its own randomize.pwm_phase_ms; not with --firmware)");
  run_cmd->add_option("--params", run.params_file,
                      "Controller parameter file (YAML, `hyperdog params --dump`) over the scenario's parameters");
  run_cmd
      ->add_option("--contact-model", run.contact_model,
                   "Paw-ground contact: solver (Bullet's contact rows) or compliant (contact forces), over the "
                   "scenario's `contact_model`")
      ->check(CLI::IsMember({"solver", "compliant"}));
  run_cmd->add_flag("--quiet,-q", run.quiet, "Print nothing but errors (and no progress)");
  run_cmd->add_flag("--progress", run.progress,
                    "Print progress on stderr (simulated time, x real time, ETA) even when it is not a terminal");
  run_cmd->footer(
      "Exit codes: 0 every expectation passed, 1 an expectation failed, 2 bad input (model, scenario, command "
      "line, output path), 3 the simulation diverged (a non-finite or impossible state; summary.json says where), "
      "128 + the signal when stopped by SIGINT, SIGTERM or SIGHUP (after the current step; summary.json says "
      "\"status\": \"interrupted\").");

  // suite
  SuiteArgs suite;
  CLI::App* suite_cmd = app.add_subcommand(
      "suite", "Run many scenarios, each in its own process, in parallel: a table, OUT/suite.json, JUnit XML");
  suite_cmd->add_option("SCENARIOS", suite.inputs, "Scenario folders (their *.yaml and *.yml files) and files")
      ->required();
  suite_cmd->add_option("--out", suite.out_dir, "Output folder: OUT/<scenario>/ per run, OUT/suite.json")->required();
  suite_cmd->add_option("--junit", suite.junit_path, "Write a JUnit XML file, one testcase per scenario");
  suite_cmd->add_option("--jobs,-j", suite.jobs, "Runs at once (default: the number of cores)")
      ->check(CLI::Range(1, 4096));
  suite_cmd
      ->add_option("--shard", suite.shard,
                   "K/N: run only items i (0-based, of the selection sorted by scenario name) with i % N == K-1")
      ->capture_default_str();
  CLI::Option* seeds =
      suite_cmd
          ->add_option("--seeds", suite.seeds,
                       "Run every scenario N times, with the seeds B .. B+N-1 (B: --seed-base), each into "
                       "OUT/<scenario>/seed-<s>/; the table and suite.json add pass rate and each expectation "
                       "metric's mean, standard deviation and 95 % confidence interval per scenario")
          ->check(CLI::Range(1, 1000000));
  suite_cmd->add_option("--seed-base", suite.seed_base, "With --seeds: the first seed B")
      ->capture_default_str()
      ->needs(seeds);
  suite_cmd->add_flag("--video", suite.video, "Record OUT/<scenario>/video.mp4 for every run");
  suite_cmd->add_flag("--firmware", suite.firmware,
                      "Every run with the firmware in the loop (`run --firmware`); servo-hold and PD-hold "
                      "scenarios are reported skipped");
  suite_cmd->add_flag("--draw-pwm-phase", suite.draw_pwm_phase,
                      "Every run draws its PWM frame's phase from its seed (`run --draw-pwm-phase`; not with "
                      "--firmware)");
  suite_cmd->add_flag("--force", suite.force,
                      "Write into an --out folder that already holds another run's results (a suite.json or "
                      "<scenario>/summary.json), replacing them");
  suite_cmd->add_option("--fps", suite.render.fps, "Video frame rate, frames on simulated time")->capture_default_str();
  suite_cmd->add_option("--camera", suite.render.camera, "Camera: follow, fixed, side, top")->capture_default_str();
  suite_cmd->add_option("--width", suite.render.width, "Image width [px]")->capture_default_str();
  suite_cmd->add_option("--height", suite.render.height, "Image height [px]")->capture_default_str();
  add_hud_options(suite_cmd, suite.render);
  suite_cmd->add_flag("--mcap", suite.mcap, "Record OUT/<scenario>/run.mcap (ROS 2 messages) for every run");
  suite_cmd->add_option("--mcap-compression", suite.mcap_compression, "With --mcap: none or zstd")
      ->check(CLI::IsMember({"none", "zstd"}))
      ->capture_default_str();

  // video-compare
  VideoCompareArgs vcmp;
  CLI::App* vcmp_cmd =
      app.add_subcommand("video-compare", "Two videos side by side in one H.264 MP4 (labels in a bar above)");
  vcmp_cmd->add_option("LEFT", vcmp.left, "Left video (e.g. the baseline's)")->required();
  vcmp_cmd->add_option("RIGHT", vcmp.right, "Right video (e.g. the candidate's)")->required();
  vcmp_cmd->add_option("--out", vcmp.out, "Output MP4")->required();
  vcmp_cmd->add_option("--labels", vcmp.labels, "A,B: the left and right labels (default: the file names)");
  vcmp_cmd->add_flag("--quiet,-q", vcmp.quiet, "Print nothing but errors");
  suite_cmd->add_option("--params", suite.params_file, "Controller parameter file passed on to every run");
  suite_cmd->add_option("--contact-model", suite.contact_model, "Paw-ground contact of every run: solver or compliant")
      ->check(CLI::IsMember({"solver", "compliant"}));

  // merge
  MergeArgs merge;
  CLI::App* merge_cmd =
      app.add_subcommand("merge", "Merge the shards of a sharded suite: one table, JUnit XML, suite.json");
  merge_cmd->add_option("SHARDS", merge.shard_dirs, "Each shard's --out folder (or its suite.json)")->required();
  merge_cmd->add_option("--junit", merge.junit_path, "Write the combined JUnit XML file");
  merge_cmd->add_option("--out", merge.out_dir, "Write the merged suite.json into this folder");

  // compare
  CompareArgs compare;
  CLI::App* compare_cmd = app.add_subcommand(
      "compare", "Compare two suite output folders: per scenario and metric, bootstrap intervals, verdicts, report");
  compare_cmd->add_option("BASELINE", compare.baseline, "The baseline suite's --out folder")->required();
  compare_cmd->add_option("CANDIDATE", compare.candidate, "The candidate suite's --out folder")->required();
  compare_cmd->add_option("--out", compare.out_dir,
                          "Output folder for report.html, compare.json, summary.md (default: CANDIDATE/compare)");
  compare_cmd->add_option("--tolerances", compare.tolerances,
                          "YAML file of tolerances and directions per unit, metric, "
                          "scenario");
  compare_cmd->add_option("--bootstrap", compare.bootstrap, "Bootstrap resamples")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  compare_cmd->add_flag("--quiet,-q", compare.quiet, "Print nothing but errors");
  compare_cmd->add_flag("--video", compare.video, "Side-by-side video of each scenario's plotted runs");
  compare_cmd->footer(
      "Exit codes: 0 nothing regressed, 1 a scenario newly fails or a metric is worse beyond its tolerance, 2 bad "
      "input (a missing folder, no suite.json, a malformed tolerance file).");

  // equivalence
  EquivalenceArgs equiv;
  CLI::App* equiv_cmd = app.add_subcommand(
      "equivalence",
      "Two suites of the same scenarios and seeds, same physics? Per scenario forward speed, base height, RMS roll "
      "and pitch, stance slip within their bounds");
  equiv_cmd->add_option("BASELINE", equiv.baseline, "The baseline suite's --out folder")->required();
  equiv_cmd->add_option("CANDIDATE", equiv.candidate, "The candidate suite's --out folder")->required();
  equiv_cmd->add_option("--labels", equiv.labels, "A,B: the two columns' names (default: baseline,candidate)");
  equiv_cmd->footer(
      "Exit codes: 0 every row within its bound, 1 a row outside it or a scenario not comparable (in one suite "
      "only, other seeds), 2 bad input (a missing folder, no suite.json).");

  // bench
  BenchArgs bench;
  bench.model = HYPERDOG_DEFAULT_MODEL;
  CLI::App* bench_cmd = app.add_subcommand("bench", "Print physics steps per second (one core) for standard workloads");
  bench_cmd->add_option("--model", bench.model, "Model file")->capture_default_str();
  bench_cmd->add_option("--seconds", bench.seconds, "Simulated seconds timed per repeat")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench_cmd->add_option("--repeat", bench.repeat, "Repeats (the median is reported)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  bench_cmd
      ->add_option("--soak", bench.soak_scenario,
                   "Soak instead: run this scenario (as `hyperdog run`) and print this process's VmRSS and VmHWM "
                   "every --sample-s of simulated time, and their growth after the first sample")
      ->check(CLI::ExistingFile);
  bench_cmd->add_option("--out", bench.soak_out, "--soak: output folder of the run")->capture_default_str();
  bench_cmd->add_option("--sample-s", bench.soak_sample_s, "--soak: simulated seconds between memory samples")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  bench_cmd
      ->add_option("--max-rss-growth-kib", bench.max_rss_growth_KiB,
                   "--soak: exit code 1 if VmRSS or VmHWM grows by more than this after the first sample [KiB]")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI::Option* memory =
      bench_cmd
          ->add_flag(
              "--memory", bench.memory,
              "Memory instead: peak RSS and mapped shared objects of `run` (headless, --video) and `suite --jobs 2`")
          ->excludes("--soak");
  bench_cmd
      ->add_option("--memory-scenario", bench.memory_scenario,
                   "--memory: the run's scenario (default: the bundled trot_forward.yaml)")
      ->needs(memory);
  bench_cmd->add_option("--memory-suite", bench.memory_suite, "--memory: the suite's folder (default: scenarios/)")
      ->needs(memory);
  bench_cmd->add_option("--params", bench.params_file,
                        "Controller parameter file for the controller workloads and --soak");
  bench_cmd
      ->add_option("--contact-model", bench.contact_model,
                   "Paw contact of the step workloads (and the twin's in --vs-mujoco): solver or compliant "
                   "(sim/README.md, \"Paw contact\"; default: the world's, solver)")
      ->check(CLI::IsMember({"solver", "compliant"}));
  bench_cmd->add_flag("--vs-mujoco", bench.vs_mujoco,
                      "Side by side with MuJoCo instead: runs hyperdog_bench_vs_mujoco, beside this program, with "
                      "--model, --seconds, --repeat, --params (sim/mujoco/README.md)");
  bench_cmd
      ->add_option("--pipeline", bench.pipeline_scenario,
                   "Scenario of the whole-pipeline figure, run as `hyperdog run` (default: the bundled trot_forward)")
      ->check(CLI::ExistingFile);
  bench_cmd->footer(
      "--soak exit codes: 0 memory within the bound and every expectation passed, 1 the memory grew past the bound "
      "or an expectation failed, 2 bad input, 3 the simulation diverged.");

  // deploy-check
  DeployCheckArgs deploy;
  CLI::App* deploy_cmd = app.add_subcommand(
      "deploy-check",
      "Gate a firmware build: image hashes, the suite with the firmware in the loop, OUT/manifest.json");
  deploy_cmd->add_option("SCENARIOS", deploy.scenarios, "Scenario folders and files (default: the bundled scenarios/)");
  deploy_cmd->add_option("--params", deploy.params, "Parameter file for every run (the suite's --params)");
  deploy_cmd->add_option(
      "--firmware-dir", deploy.firmware_dir,
      "Folder of hyperdog_firmware.elf/.bin/.hex and .sources (default: this build's firmware-arm/)");
  deploy_cmd->add_flag("--build", deploy.build, "Build this build's firmware images first (cmake --build)");
  deploy_cmd->add_option("--baseline", deploy.baseline,
                         "An earlier deploy-check's manifest.json: compare its suite with this one (hyperdog compare)");
  deploy_cmd->add_option("--out", deploy.out_dir, "Output folder: manifest.json, suite/, compare/")
      ->capture_default_str();
  deploy_cmd->add_option("--jobs,-j", deploy.jobs, "The suite's runs at once (default: the number of cores)")
      ->check(CLI::Range(1, 4096));
  deploy_cmd->add_flag("--force", deploy.force, "Replace the results of an earlier check in --out (kept otherwise)");
  deploy_cmd->footer(
      "Exit codes: 0 every scenario passed with the firmware in the loop (and no regression against --baseline), "
      "1 a scenario failed or the comparison found a regression, 2 bad input (a missing image, parameter file or "
      "manifest; a hyperdog without the command it needs), 3 a scenario diverged, 128 + the signal when stopped.");
  // params
  ParamsArgs params;
  params.model = HYPERDOG_DEFAULT_MODEL;
  CLI::App* params_cmd =
      app.add_subcommand("params", "Print the controller's parameter set as a parameter file, or check a file");
  params_cmd->add_flag("--dump", params.dump, "Print every parameter: value, unit, range and description");
  params_cmd->add_option("--check", params.check_file, "Check a parameter file (exit code 0 or 2)");
  params_cmd->add_option("--params", params.params_file, "--dump: the set with this file's values");
  params_cmd->add_option("--model", params.model, "Model file (the model-derived values)")->capture_default_str();
  params_cmd->footer("Exit codes: 0 done, 2 bad input (model, parameter file, command line).");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  // A file size limit (ulimit -f) fails the write with EFBIG, an error like a full disk,
  // instead of killing the process with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  int code = kExitBadInput;
  if (info->parsed()) code = model_info_command(urdf);
  if (rcheck_cmd->parsed()) code = render_check_command(rcheck);
  if (run_cmd->parsed()) code = run_command(run);
  if (suite_cmd->parsed()) code = suite_command(suite);
  if (merge_cmd->parsed()) code = merge_command(merge);
  if (bench_cmd->parsed()) code = bench_command(bench);
  if (vcmp_cmd->parsed()) code = video_compare_command(vcmp);
  if (deploy_cmd->parsed()) code = deploy_check_command(deploy);
  if (compare_cmd->parsed()) code = compare_command(compare);
  if (equiv_cmd->parsed()) code = equivalence_command(equiv);
  if (params_cmd->parsed()) code = params_command(params);
  // Output that never reached stdout (a redirection to a full disk) fails the command.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "error: writing the standard output failed: %s\n", std::strerror(errno));
    if (code == kExitOk || code == kExitFailed) code = kExitBadInput;
  }
  return code;
}
