#include "render/frame_sampler.hpp"

#include <cmath>
#include <string>

#include "render/options.hpp"

namespace hyperdog::render {

namespace {

// Relative tolerance that absorbs binary rounding of dt and fps (0.001 s is not exact),
// so 10 s at 30 fps is 300 frames, not 301, and 1/(fps*dt) = 33.333... rounds one way only.
constexpr double kRelTol = 1e-9;

}  // namespace

FrameSampler::FrameSampler(double dt_s, double fps) : dt_s_(dt_s), fps_(fps) {
  if (!std::isfinite(dt_s) || dt_s <= 0)
    throw RenderError("frame sampler: physics step " + std::to_string(dt_s) + " s must be > 0");
  if (!std::isfinite(fps) || fps <= 0)
    throw RenderError("render option fps = " + std::to_string(fps) + ": must be > 0");
  steps_per_frame_ = 1.0 / (fps * dt_s);
  if (steps_per_frame_ < 1.0 - kRelTol) {
    throw RenderError("render option fps = " + std::to_string(fps) + ": above the physics rate of " +
                      std::to_string(1.0 / dt_s) + " steps per second");
  }
}

int64_t FrameSampler::frame_count(double duration_s) const {
  if (!(duration_s > 0)) return 0;
  const double n = duration_s * fps_;
  return static_cast<int64_t>(std::ceil(n - kRelTol * std::max(1.0, n)));
}

int64_t FrameSampler::step_of_frame(int64_t k) const {
  // Nearest step; halves round up. The tolerance keeps whole-step rates exact.
  const double s = static_cast<double>(k) * steps_per_frame_;
  return static_cast<int64_t>(std::floor(s + 0.5 + kRelTol * std::max(1.0, s)));
}

int64_t FrameSampler::frame_at_step(int64_t steps_done) const {
  // Frames are at least one step apart, so only the frame nearest in time can match.
  if (steps_done < 0) return -1;
  const int64_t k = static_cast<int64_t>(std::llround(static_cast<double>(steps_done) / steps_per_frame_));
  for (int64_t c = std::max<int64_t>(0, k - 1); c <= k + 1; ++c) {
    if (step_of_frame(c) == steps_done) return c;
  }
  return -1;
}

double FrameSampler::frame_time_s(int64_t k) const {
  return static_cast<double>(k) / fps_;
}

}  // namespace hyperdog::render
