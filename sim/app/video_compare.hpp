#pragma once
// Two videos side by side in one H.264 MP4 (e.g. a baseline run and a candidate run of the
// same scenario): decoded and re-encoded in-process with the FFmpeg libraries
// (render::VideoReader, render::VideoWriter).

#include <cstdint>
#include <string>

namespace hyperdog::sim {

/// What write_side_by_side wrote.
struct SideBySideInfo {
  int64_t frames = 0;    // output frames
  int width = 0;         // px: the inputs' widths added (rounded up to even)
  int height = 0;        // px: the taller input (rounded up to even), plus the label bar if any
  double fps = 0.0;      // the higher of the inputs' frame rates [frames/s]
  int label_bar_px = 0;  // height of the label bar above the videos (0: no labels)
};

/// Writes `out_mp4` with `left_mp4`'s frames on the left and `right_mp4`'s on the right.
/// Output frame k (at k / fps, fps the higher input rate) shows each input's frame nearest
/// before k / fps (within half an output frame); the shorter input holds its last frame until
/// the longer ends, so the output lasts as long as the longer input. A shorter input is
/// centred vertically on black. Non-empty labels are drawn centred over their half in a bar
/// above the videos (render/'s 5 x 7 font); with both labels empty there is no bar.
/// Throws render::RenderError naming the file: an input that is missing, not a video or
/// without frames, an output equal to an input, an unwritable output (a failed output file
/// is removed).
SideBySideInfo write_side_by_side(const std::string& left_mp4, const std::string& right_mp4, const std::string& out_mp4,
                                  const std::string& left_label, const std::string& right_label);

/// `hyperdog video-compare LEFT RIGHT --out FILE [--labels A,B]`.
struct VideoCompareArgs {
  std::string left;    // left video file
  std::string right;   // right video file
  std::string out;     // output MP4
  std::string labels;  // "A,B"; empty: the inputs' file names
  bool quiet = false;  // print nothing but errors
};
/// Returns kExitOk, or kExitBadInput with the error on stderr (bad labels, bad input, unwritable output).
int video_compare_command(const VideoCompareArgs& args);

}  // namespace hyperdog::sim
