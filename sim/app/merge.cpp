// hyperdog merge: the shards of one sharded suite into one report, JUnit and table.

#include <algorithm>
#include <filesystem>
#include <map>

#include "sim/app/commands.hpp"
#include "sim/app/junit.hpp"
#include "sim/app/suite_report.hpp"

namespace hyperdog::sim {
namespace {

namespace fs = std::filesystem;

// A shard folder's suite.json (or the file itself).
std::string suite_json_of(const std::string& arg) {
  std::error_code ec;
  if (fs::is_directory(arg, ec)) return (fs::path(arg) / "suite.json").string();
  if (fs::exists(arg, ec)) return arg;
  throw SuiteError(arg + ": no such shard folder");
}

// "seeds 1..5" or "no seed sweep".
std::string sweep_text(const SuiteReport& r) {
  if (r.seeds == 0) return "no seed sweep";
  return "seeds " + std::to_string(r.seed_base) + ".." +
         std::to_string(r.seed_base + static_cast<uint64_t>(r.seeds - 1));
}

// "firmware <sha256>" or "in-process controller".
std::string drive_text(const SuiteProvenance& p) {
  return p.firmware ? "firmware " + p.firmware_sha256 : "in-process controller";
}

// The shards come from one build and drive: the same commit and tree state, the same firmware.
void check_provenance(const std::string& path, const SuiteReport& s, const std::string& first_path,
                      const SuiteReport& first) {
  const SuiteProvenance &a = s.provenance, &b = first.provenance;
  if (a.git_commit != b.git_commit || a.git_tree != b.git_tree)
    throw SuiteError(path + " (commit " + a.git_commit + ", tree " + a.git_tree + ") and " + first_path + " (commit " +
                     b.git_commit + ", tree " + b.git_tree + ") were not run by the same build");
  if (a.firmware != b.firmware || a.firmware_sha256 != b.firmware_sha256)
    throw SuiteError(path + " (drive: " + drive_text(a) + ") and " + first_path + " (drive: " + drive_text(b) +
                     ") were not run with the same drive");
}

// Every shard 1..N exactly once, of the same selection; every scenario once.
SuiteReport merge(const std::vector<std::string>& args) {
  std::vector<std::pair<std::string, SuiteReport>> shards;
  for (const std::string& a : args) {
    const std::string path = suite_json_of(a);
    shards.emplace_back(path, read_suite_json(path));
  }
  const auto& [first_path, first] = shards.front();
  std::map<int, std::string> seen;  // shard index -> its file
  for (const auto& [path, s] : shards) {
    if (s.shard_count != first.shard_count || s.selection_size != first.selection_size)
      throw SuiteError(path + " (shard " + std::to_string(s.shard_index) + "/" + std::to_string(s.shard_count) +
                       " of " + std::to_string(s.selection_size) + " scenarios) and " + first_path + " (shard " +
                       std::to_string(first.shard_index) + "/" + std::to_string(first.shard_count) + " of " +
                       std::to_string(first.selection_size) + ") are not shards of the same suite");
    if (s.seeds != first.seeds || s.seed_base != first.seed_base)
      throw SuiteError(path + " (" + sweep_text(s) + ") and " + first_path + " (" + sweep_text(first) +
                       ") are not shards of the same suite");
    check_provenance(path, s, first_path, first);
    const auto [it, fresh] = seen.emplace(s.shard_index, path);
    if (!fresh)
      throw SuiteError(path + " and " + it->second + " are both shard " + std::to_string(s.shard_index) + "/" +
                       std::to_string(s.shard_count));
  }
  std::string missing;
  for (int k = 1; k <= first.shard_count; ++k)
    if (!seen.count(k))
      missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(first.shard_count);
  if (!missing.empty())
    throw SuiteError("shard" + std::string(missing.find(',') == std::string::npos ? " " : "s ") + missing + " missing");

  // Rows by their index in the whole selection: the order of an unsharded run.
  SuiteReport m;
  m.selection_size = first.selection_size;
  m.shards_merged = static_cast<int>(shards.size());
  m.seeds = first.seeds;
  m.seed_base = first.seed_base;
  m.provenance = first.provenance;
  // Each model file has one hash over all shards: model file -> (hash, the shard it came from).
  std::map<std::string, std::pair<std::string, std::string>> models;
  std::map<std::string, std::string> names;  // run (scenario, in a sweep with its seed) -> the file it came from
  for (const auto& [path, s] : shards) {
    m.jobs = std::max(m.jobs, s.jobs);
    m.wall_time_s += s.wall_time_s;
    m.longest_shard_wall_s = std::max(m.longest_shard_wall_s, s.wall_time_s);
    for (const SuiteRow& row : s.rows) {
      const std::string run = run_name(m, row);
      const auto [it, fresh] = names.emplace(run, path);
      if (!fresh) throw SuiteError("scenario '" + run + "' appears in both " + it->second + " and " + path);
      if (!row.model.empty() && !row.model_sha256.empty()) {
        const auto [mt, first_use] = models.emplace(row.model, std::pair{row.model_sha256, path});
        if (!first_use && mt->second.first != row.model_sha256)
          throw SuiteError("model " + row.model + " differs between the shards: sha256 " + row.model_sha256 + " in " +
                           path + ", " + mt->second.first + " in " + mt->second.second);
      }
      m.rows.push_back(row);
    }
  }
  std::sort(m.rows.begin(), m.rows.end(), [](const SuiteRow& a, const SuiteRow& b) { return a.index < b.index; });
  for (size_t i = 1; i < m.rows.size(); ++i)
    if (m.rows[i].index == m.rows[i - 1].index)
      throw SuiteError("scenarios '" + m.rows[i - 1].name + "' and '" + m.rows[i].name + "' have the same index " +
                       std::to_string(m.rows[i].index));
  if (static_cast<int64_t>(m.rows.size()) != m.selection_size)
    throw SuiteError("the shards hold " + std::to_string(m.rows.size()) + " scenarios, the suite selected " +
                     std::to_string(m.selection_size));
  return m;
}

}  // namespace

int merge_command(const MergeArgs& args) {
  try {
    const SuiteReport m = merge(args.shard_dirs);
    if (!args.out_dir.empty()) {
      std::error_code ec;
      fs::create_directories(args.out_dir, ec);
      write_suite_json(m, (fs::path(args.out_dir) / "suite.json").string());
    }
    if (!args.junit_path.empty()) write_junit(m, args.junit_path);
    print_table(m, stdout);
    return exit_code_of(m);
  } catch (const SuiteError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
  }
  return kExitBadInput;
}

}  // namespace hyperdog::sim
