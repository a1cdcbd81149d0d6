// hyperdog bench --vs-mujoco: runs hyperdog_bench_vs_mujoco, the program beside this one that
// links MuJoCo (the `hyperdog` program itself never loads it).

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim/app/commands.hpp"

namespace hyperdog::sim {

int bench_vs_mujoco_command(const BenchArgs& args) {
  if (!args.soak_scenario.empty()) {
    std::fprintf(stderr, "error: bench: --vs-mujoco and --soak exclude each other\n");
    return kExitBadInput;
  }
  // This binary's folder: /proc/self/exe is the running file, wherever it was started from.
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    std::fprintf(stderr, "error: bench --vs-mujoco: cannot read /proc/self/exe: %s\n", std::strerror(errno));
    return kExitBadInput;
  }
  const std::string exe(self, static_cast<size_t>(n));
  const std::string program = exe.substr(0, exe.rfind('/') + 1) + "hyperdog_bench_vs_mujoco";
  if (access(program.c_str(), X_OK) != 0) {
    std::fprintf(stderr,
                 "error: bench --vs-mujoco: %s: %s (the side-by-side benchmark is a separate program, built with "
                 "MuJoCo beside hyperdog)\n",
                 program.c_str(), std::strerror(errno));
    return kExitBadInput;
  }
  std::vector<std::string> argv_text = {program,
                                        "--model",
                                        args.model,
                                        "--seconds",
                                        std::to_string(args.seconds),
                                        "--repeat",
                                        std::to_string(args.repeat)};
  if (!args.params_file.empty()) argv_text.insert(argv_text.end(), {"--params", args.params_file});
  if (!args.contact_model.empty()) argv_text.insert(argv_text.end(), {"--contact-model", args.contact_model});
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  execv(program.c_str(), argv.data());
  std::fprintf(stderr, "error: bench --vs-mujoco: cannot run %s: %s\n", program.c_str(), std::strerror(errno));
  return kExitBadInput;
}

}  // namespace hyperdog::sim
