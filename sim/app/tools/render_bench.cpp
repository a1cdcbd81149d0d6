// render_bench: rendering speed (frames per second, median of repeats) and the wall time
// of a 10 s, 30 fps video (300 frames of a trotting robot rendered and encoded to MP4).
// Not a test; run it on the target machine:
//   render_bench [--width W] [--height H] [--samples N] [--no-shadows] [--shadow-map PX]
//                [--antialias fxaa|msaa] [--preset P] [--threads N] [--repeats N] [--out MP4]
// llvmpipe's thread count comes from LP_NUM_THREADS (default: one per core).

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "render/renderer.hpp"
#include "render/video_writer.hpp"
#include "sim/app/robot_scene.hpp"
#include "sim/app/tools/stand_pose.hpp"
#include "sim/model/urdf_model.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// CPU time of the whole process (every thread: llvmpipe's, x264's) [s].
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

// CPU time every process on the machine has used since boot [s] (/proc/stat, all cores).
double machine_busy_s() {
  unsigned long long user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  if (std::FILE* f = std::fopen("/proc/stat", "r")) {
    if (std::fscanf(f, "cpu %llu %llu %llu %llu %llu %llu %llu %llu", &user, &nice, &system, &idle, &iowait, &irq,
                    &softirq, &steal) != 8) {
      user = nice = system = irq = softirq = steal = 0;
    }
    std::fclose(f);
  }
  return static_cast<double>(user + nice + system + irq + softirq + steal) / 100.0;  // USER_HZ
}

// The 1-minute load average: other work on the machine skews every wall-clock figure.
double load_average() {
  double load = -1;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  return load;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace hyperdog;
  // Arguments.
  render::RenderOptions options;
  render::VideoSettings video;
  int repeats = 5;
  constexpr int kFramesPerRepeat = 100, kWarmupFrames = 10;
  constexpr double kVideoDuration_s = 10.0;
  std::string out = "/tmp/render_bench.mp4";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : "";
    if (a == "--width")
      options.width = std::atoi(v), ++i;
    else if (a == "--height")
      options.height = std::atoi(v), ++i;
    else if (a == "--samples")
      options.samples = std::atoi(v), ++i;
    else if (a == "--shadow-map")
      options.shadow_map_px = std::atoi(v), ++i;
    else if (a == "--antialias")
      options.antialias = v, ++i;
    else if (a == "--no-shadows")
      options.shadows = false;
    else if (a == "--preset")
      video.preset = v, ++i;
    else if (a == "--threads")
      video.threads = std::atoi(v), ++i;
    else if (a == "--repeats")
      repeats = std::max(1, std::atoi(v)), ++i;
    else if (a == "--out")
      out = v, ++i;
    else {
      std::fprintf(stderr,
                   "usage: %s [--width W] [--height H] [--samples N] [--no-shadows] [--shadow-map PX] "
                   "[--antialias fxaa|msaa] [--preset P] [--threads N] [--repeats N] [--out MP4]\n",
                   argv[0]);
      return 2;
    }
  }
  try {
    const sim::ModelSpec model = sim::load_urdf(HYPERDOG_DEFAULT_MODEL);
    render::validate(options);  // bad options before the mesh files are read
    const render::SceneStatic scene{sim::robot_scene(model), {render::make_ground()}};
    const char* lp = std::getenv("LP_NUM_THREADS");
    std::printf(
        "render_bench: %dx%d, shadows %s (%d px), samples %d (%s), LP_NUM_THREADS=%s, x264 preset %s "
        "threads %d, load average %.2f\n",
        options.width, options.height, options.shadows ? "on" : "off", options.shadow_map_px, options.samples,
        options.antialias.c_str(), lp ? lp : "(default)", video.preset.c_str(), video.threads, load_average());

    // Rendering alone: frames per second over repeats of a trotting robot, after a warm-up.
    {
      render::Renderer renderer(scene, options);
      for (int k = 0; k < kWarmupFrames; ++k) renderer.render(sim::tools::trot_frame(model, k / 30.0));
      std::vector<double> fps, cpu_ms, others;  // others: cores busy with other processes
      for (int r = 0; r < repeats; ++r) {
        std::vector<render::FrameState> frames;
        for (int k = 0; k < kFramesPerRepeat; ++k) {
          frames.push_back(sim::tools::trot_frame(model, (r * kFramesPerRepeat + k) / 30.0));
        }
        const auto t0 = Clock::now();
        const double c0 = process_cpu_s(), m0 = machine_busy_s();
        for (const render::FrameState& f : frames) renderer.render(f);
        const double wall_s = seconds_since(t0), own_s = process_cpu_s() - c0;
        fps.push_back(kFramesPerRepeat / wall_s);
        cpu_ms.push_back(1e3 * own_s / kFramesPerRepeat);
        others.push_back(std::max(0.0, (machine_busy_s() - m0 - own_s) / wall_s));
      }
      std::printf(
          "render: %.1f fps median of %d x %d frames (min %.1f, max %.1f); CPU %.2f ms per frame (all threads); "
          "other processes %.2f cores\n",
          median(fps), repeats, kFramesPerRepeat, *std::min_element(fps.begin(), fps.end()),
          *std::max_element(fps.begin(), fps.end()), median(cpu_ms), median(others));
    }

    // The 10 s video: renderer and encoder set up, 300 frames rendered and encoded, file closed.
    const auto t0 = Clock::now();
    const double c0 = process_cpu_s(), m0 = machine_busy_s();
    render::Renderer renderer(scene, options);
    render::VideoWriter writer(out, options.width, options.height, options.fps, video);
    const int n = static_cast<int>(kVideoDuration_s * options.fps);
    double render_s = 0, encode_s = 0;
    for (int k = 0; k < n; ++k) {
      const render::FrameState f = sim::tools::trot_frame(model, k / options.fps);
      const auto t1 = Clock::now();
      const render::Image& image = renderer.render(f);
      const auto t2 = Clock::now();
      writer.write(image);
      render_s += std::chrono::duration<double>(t2 - t1).count();
      encode_s += seconds_since(t2);
    }
    const auto t3 = Clock::now();
    writer.close();
    encode_s += seconds_since(t3);
    const double wall_s = seconds_since(t0), own_s = process_cpu_s() - c0;
    std::printf(
        "video: %d frames (%.0f s at %.0f fps) in %.2f s wall (render %.2f s, encode %.2f s; CPU %.2f s; "
        "other processes %.2f cores) -> %s\n",
        n, kVideoDuration_s, options.fps, wall_s, render_s, encode_s, own_s,
        std::max(0.0, (machine_busy_s() - m0 - own_s) / wall_s), out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  return 0;
}
