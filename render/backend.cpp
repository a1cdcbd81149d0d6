// Loading libhyperdog_render.so (render/backend.hpp).

#include "render/backend.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <vector>

#ifndef HYPERDOG_RENDER_MODULE_FILE
#define HYPERDOG_RENDER_MODULE_FILE "libhyperdog_render.so"
#endif
#ifndef HYPERDOG_RENDER_MODULE_PATH
#define HYPERDOG_RENDER_MODULE_PATH ""
#endif

namespace hyperdog::render {
namespace {

using EntryPoint = const Backend* (*)(int);

struct Loaded {
  const Backend* backend = nullptr;
  std::string error;  // every file tried and why it failed, when none loaded
};

// The files to try, in order, without repeats.
std::vector<std::string> candidates() {
  if (const char* env = std::getenv(kBackendPathVariable); env != nullptr && env[0] != '\0') return {env};
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back((exe.parent_path() / HYPERDOG_RENDER_MODULE_FILE).string());
  const std::string built = HYPERDOG_RENDER_MODULE_PATH;
  if (!built.empty() && (out.empty() || out.front() != built)) out.push_back(built);
  return out;
}

Loaded load() {
  Loaded l;
  std::string tried;
  for (const std::string& path : candidates()) {
    // RTLD_LOCAL: the module's libraries (Mesa, FFmpeg) stay out of the global symbol scope.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
      const char* e = dlerror();  // starts with the file's name
      tried += "\n  " + (e != nullptr ? std::string(e) : path + ": dlopen failed");
      continue;
    }
    const auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, kBackendEntryPoint));
    if (const Backend* b = entry != nullptr ? entry(kBackendAbiVersion) : nullptr) {
      l.backend = b;
      return l;  // kept loaded for the life of the process
    }
    tried += "\n  " + path + ": " +
             (entry == nullptr ? std::string("no entry point ") + kBackendEntryPoint
                               : std::string("built for another interface version"));
    dlclose(handle);
  }
  l.error = std::string("the renderer module ") + HYPERDOG_RENDER_MODULE_FILE +
            " (OSMesa, FFmpeg; needed for videos, frames, render checks and video comparisons) could not be loaded" +
            (tried.empty() ? std::string(": no place to look for it") : ", tried:" + tried) + "\n  (set " +
            kBackendPathVariable + " to its path, or rebuild the target hyperdog_render_module)";
  return l;
}

std::mutex g_mutex;
Loaded g_loaded;  // under g_mutex; a failed load is tried again on the next call

}  // namespace

const Backend& backend() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  if (g_loaded.backend == nullptr) g_loaded = load();
  if (g_loaded.backend == nullptr) throw RenderError(g_loaded.error);
  return *g_loaded.backend;
}

}  // namespace hyperdog::render
