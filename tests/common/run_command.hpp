#pragma once
// Runs a command line as a user would, for the tests of the hyperdog command: its exit code and
// everything it printed.

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hyperdog::test {

struct CommandResult {
  int code = -1;       // the exit code; -1 if it could not start or did not exit (a signal)
  std::string output;  // stdout and stderr
};

/// Runs COMMAND through the shell with its stderr joined to its stdout.
inline CommandResult run_command(const std::string& command) {
  CommandResult r;
  FILE* p = popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n = 0;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace hyperdog::test
