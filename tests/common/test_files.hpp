// Temporary folders and whole-file reads, for the tests that run the hyperdog command or write
// files of their own.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hyperdog::test {

/// An empty folder NAME under the system's temporary directory (removed first if it exists).
inline std::filesystem::path fresh_temp_dir(const std::string& name) {
  const std::filesystem::path d = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

/// The whole file at PATH, byte for byte; empty if it cannot be read.
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace hyperdog::test
