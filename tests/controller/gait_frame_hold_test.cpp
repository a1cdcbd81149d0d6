// Gait frame hold (GaitParams::frame_hold_us): a running cyclic gait moves on only at
// t0 + k x the hold, so a 20 ms PWM frame sampling the output at any phase to the gait gets
// the same sequence of paw targets (only delayed by the phase). Without the hold the sequence
// depends on the phase; with it off the gait is the old one step for step.
#include <gtest/gtest.h>

#include <vector>

#include "hyperdog/controller/gait.hpp"
#include "hyperdog/controller/params.hpp"

namespace hyperdog::controller {
namespace {

constexpr uint64_t kStep_us = 1000;     // controller period
constexpr uint64_t kFrame_us = 20000;   // the servos' PWM frame
constexpr uint64_t kStart_us = 500000;  // the gait starts here

const std::array<std::array<float, 2>, kNumLegs> kNeutral = {
    {{0.18f, -0.08f}, {0.18f, 0.08f}, {-0.18f, -0.08f}, {-0.18f, 0.08f}}};

GaitCommand trot(GaitType type) {
  GaitCommand c;
  c.walk = true;
  c.gait_type = type;
  c.step_x_m = 0.1f;
  c.swing_height_m = 0.05f;
  return c;
}

// The gait's output at every controller step from 0 to `end_us` (the gait on from kStart_us,
// off from `stop_us`).
std::vector<GaitOutput> run(const GaitParams& p, GaitType type, uint64_t end_us, uint64_t stop_us = ~0ull) {
  GaitState s;
  gait_init(s);
  std::vector<GaitOutput> out;
  for (uint64_t t = 0; t <= end_us; t += kStep_us) {
    GaitCommand c = trot(type);
    c.walk = t >= kStart_us && t < stop_us;
    GaitOutput o;
    gait_step(p, s, c, kNeutral, t, o);
    out.push_back(o);
  }
  return out;
}

bool same(const GaitOutput& a, const GaitOutput& b) {
  for (int i = 0; i < kNumLegs; ++i) {
    for (int k = 0; k < 3; ++k)
      if (a.paw_offset_m[i][k] != b.paw_offset_m[i][k]) return false;
    if (a.in_swing[i] != b.in_swing[i]) return false;
  }
  return a.shift_x_m == b.shift_x_m && a.shift_y_m == b.shift_y_m && a.walking == b.walking;
}

// The outputs a PWM frame of phase `phase_us` to the gait's start samples over `frames` frames.
std::vector<GaitOutput> sampled(const std::vector<GaitOutput>& out, uint64_t phase_us, int frames) {
  std::vector<GaitOutput> r;
  for (int k = 0; k < frames; ++k) r.push_back(out[(kStart_us + phase_us + k * kFrame_us) / kStep_us]);
  return r;
}

int differing(const std::vector<GaitOutput>& a, const std::vector<GaitOutput>& b) {
  int n = 0;
  for (size_t k = 0; k < a.size() && k < b.size(); ++k) n += same(a[k], b[k]) ? 0 : 1;
  return n;
}

TEST(GaitFrameHold, EveryFramePhaseSamplesTheSameSequence) {
  for (GaitType type : {GaitType::kShortTrot, GaitType::kTrot}) {
    GaitParams held;
    held.frame_hold_us = kFrame_us;
    const std::vector<GaitOutput> out = run(held, type, kStart_us + 4000000);
    const std::vector<GaitOutput> ref = sampled(out, 0, 150);
    for (uint64_t phase_us = kStep_us; phase_us < kFrame_us; phase_us += kStep_us)
      EXPECT_EQ(differing(ref, sampled(out, phase_us, 150)), 0) << "phase " << phase_us << " us";

    // Without the hold the frame samples other points of the swings at another phase.
    const std::vector<GaitOutput> free = run(GaitParams{}, type, kStart_us + 4000000);
    const std::vector<GaitOutput> free_ref = sampled(free, 0, 150);
    for (uint64_t phase_us : {5000ull, 10000ull, 15000ull})
      EXPECT_GT(differing(free_ref, sampled(free, phase_us, 150)), 100) << "phase " << phase_us << " us";

    // At the hold's own instants the held gait is the free one: the same schedule and paths.
    EXPECT_EQ(differing(ref, free_ref), 0);
  }
}

TEST(GaitFrameHold, TheOutputIsHeldBetweenFramesAndAStopWaitsForTheNextFrame) {
  GaitParams held;
  held.frame_hold_us = kFrame_us;
  const uint64_t stop_us = kStart_us + 1005000;  // 5 ms into a frame
  const std::vector<GaitOutput> out = run(held, GaitType::kShortTrot, kStart_us + 3000000, stop_us);
  for (uint64_t t = kStart_us; t < stop_us; t += kStep_us) {
    const uint64_t frame_start = kStart_us + (t - kStart_us) / kFrame_us * kFrame_us;
    EXPECT_TRUE(same(out[t / kStep_us], out[frame_start / kStep_us])) << t;
  }
  // The stop is seen at the next frame (1.02 s into the gait), not at once.
  EXPECT_TRUE(out[stop_us / kStep_us].walking);
  EXPECT_TRUE(out[(kStart_us + 1019000) / kStep_us].walking);
  EXPECT_FALSE(out[(kStart_us + 1020000) / kStep_us].walking);
  // Stopped, the gait runs every step again and ends with every paw down.
  const GaitOutput& last = out.back();
  EXPECT_FALSE(last.walking);
  for (int i = 0; i < kNumLegs; ++i) EXPECT_FALSE(last.in_swing[i]);
}

TEST(GaitFrameHold, OffIsTheOldGaitStepForStep) {
  GaitParams off;
  off.frame_hold_us = 0;
  const std::vector<GaitOutput> a = run(off, GaitType::kShortTrot, kStart_us + 2000000, kStart_us + 1500000);
  const std::vector<GaitOutput> b = run(GaitParams{}, GaitType::kShortTrot, kStart_us + 2000000, kStart_us + 1500000);
  EXPECT_EQ(differing(a, b), 0);
  // Between frames the free gait moves: the hold is what keeps it still.
  EXPECT_FALSE(same(a[(kStart_us + 50000) / kStep_us], a[(kStart_us + 55000) / kStep_us]));
}

}  // namespace
}  // namespace hyperdog::controller
