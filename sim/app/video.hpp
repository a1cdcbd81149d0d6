#pragma once
// Video and PNG frames of a run: a render::Renderer fed the world's state at frame times
// (exactly on simulated time, render::FrameSampler), written to an MP4 and/or PNG files.

#include <memory>
#include <string>

#include "render/options.hpp"
#include "sim/run/runner.hpp"

namespace hyperdog::sim {

struct VideoArgs {
  std::string video_path;        // H.264 MP4; empty: none
  std::string frames_dir;        // PNG frames; empty: none
  render::RenderOptions render;  // size, camera, fps, shadows, anti-aliasing
  bool wanted() const { return !video_path.empty() || !frames_dir.empty(); }
};

/// Builds the renderer and writers before the run (bad options or unwritable paths throw
/// render::RenderError here, before any simulation) and returns the run's observer.
class RunRecorder {
 public:
  /// `model`: the run's model (its visuals are drawn; the renderer keeps what it needs).
  RunRecorder(const VideoArgs& args, const Scenario& scenario, const ModelSpec& model);
  ~RunRecorder();
  /// Observer for RunOptions::observer.
  void operator()(const ScenarioSim& sim, int64_t steps_done, const ExpectationTracker& expectations);
  /// Closes the video (flushes the encoder); throws RenderError on failure.
  void finish();
  int64_t frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hyperdog::sim
