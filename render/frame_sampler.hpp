#pragma once
// Which physics steps get a video frame: frame k belongs to simulated time k / fps and is
// rendered at the step nearest to it (render/README.md: frame sampling).

#include <cstdint>

namespace hyperdog::render {

class FrameSampler {
 public:
  /// Physics step dt_s > 0, frame rate 0 < fps <= 1 / dt_s. Throws RenderError otherwise.
  FrameSampler(double dt_s, double fps);

  /// Number of frames of a run lasting duration_s: every k with k / fps < duration_s, i.e.
  /// ceil(duration_s * fps) (exactly duration x fps when that is whole: 10 s at 30 fps = 300).
  int64_t frame_count(double duration_s) const;
  /// Steps completed (0 = the initial state) when frame k is due: round(k / (fps * dt)),
  /// e.g. 0, 33, 67, 100, ... at 1 kHz and 30 fps; k / fps itself when that is whole steps.
  int64_t step_of_frame(int64_t k) const;
  /// The frame due after `steps_done` steps, or -1 when none is.
  int64_t frame_at_step(int64_t steps_done) const;
  /// Nominal time of frame k [s] (k / fps); the frame shows the state at step_of_frame(k) * dt.
  double frame_time_s(int64_t k) const;

  double steps_per_frame() const { return steps_per_frame_; }

 private:
  double dt_s_;
  double fps_;
  double steps_per_frame_;  // 1 / (fps * dt), >= 1
};

}  // namespace hyperdog::render
