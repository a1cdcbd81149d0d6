// mcap_dump(): node run with posix_spawn, stdout and stderr into files beside the MCAP file.

#include "tests/common/mcap_reader.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace hyperdog::test {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

McapDump mcap_dump(const std::string& path, McapDumpOptions options) {
  McapDump d;
  const std::string node = HYPERDOG_NODE;
  const std::string script = HYPERDOG_MCAP_DUMP;
  if (node.empty() || node.ends_with("NOTFOUND") || !std::filesystem::exists(node)) {
    ADD_FAILURE() << "the independent MCAP reader needs nodejs, not found when CMake configured (" << node
                  << "): run tools/install-deps.sh, then configure again";
    return d;
  }
  const std::string out = path + ".dump.json", err = path + ".dump.err";
  std::vector<std::string> args = {node, script};
  if (options.stream) args.push_back("--stream");
  if (options.summary_only) args.push_back("--summary-only");
  for (const std::string& topic : options.topics) {
    args.push_back("--topic");
    args.push_back(topic);
  }
  args.push_back(path);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, node.c_str(), &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  if (spawned != 0) {
    ADD_FAILURE() << node << ": cannot start: " << std::strerror(spawned);
    return d;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  d.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  d.err = read_text(err);
  if (d.err.find("run tools/install-deps.sh") != std::string::npos) ADD_FAILURE() << d.err;
  if (d.exit_code == 0) {
    try {
      d.json = nlohmann::json::parse(read_text(out));
    } catch (const nlohmann::json::exception& e) {
      ADD_FAILURE() << out << ": not JSON: " << e.what();
      d.exit_code = -1;
    }
  }
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return d;
}

std::vector<nlohmann::json> mcap_messages_on(const McapDump& dump, const std::string& topic) {
  std::vector<nlohmann::json> on;
  if (!dump.json.contains("messages") || !dump.json["messages"].is_array()) return on;
  for (const nlohmann::json& m : dump.json["messages"])
    if (m["topic"] == topic) on.push_back(m);
  return on;
}

}  // namespace hyperdog::test
