#pragma once
// Helpers of the fuzz targets: the input as a file, for readers that take a path.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace hyperdog::fuzz {

/// Writes the input to a file of this process (several fuzzers run at once under -jobs or
/// -fork) with the given extension, in /dev/shm when there is one, and returns its path.
inline std::string input_file(const uint8_t* data, size_t size, const char* extension) {
  static const std::string dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = dir + "/hyperdog_fuzz_" + std::to_string(getpid()) + extension;
  FILE* f = std::fopen(path.c_str(), "wb");
  if (!f || std::fwrite(data, 1, size, f) != size || std::fclose(f) != 0) {
    std::perror(path.c_str());
    std::abort();
  }
  return path;
}

/// A broken invariant: a crash libFuzzer reports, with the reason on stderr.
[[noreturn]] inline void broken(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  __builtin_trap();
}

}  // namespace hyperdog::fuzz
