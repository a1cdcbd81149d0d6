// Frame sampling: frames at k / fps on the nearest physics step, duration x fps of them.
#include <gtest/gtest.h>

#include <cmath>

#include "render/frame_sampler.hpp"
#include "render/options.hpp"

namespace hyperdog::render {
namespace {

TEST(FrameSampler, ThirtyFpsAtOneKilohertzLandsOnNearestSteps) {
  const FrameSampler s(0.001, 30);
  const int64_t expected[] = {0, 33, 67, 100, 133, 167, 200};
  for (int k = 0; k < 7; ++k) EXPECT_EQ(s.step_of_frame(k), expected[k]) << k;
  EXPECT_EQ(s.step_of_frame(300), 10000);
}

TEST(FrameSampler, FrameCountIsDurationTimesFps) {
  const FrameSampler s(0.001, 30);
  EXPECT_EQ(s.frame_count(10.0), 300);
  EXPECT_EQ(s.frame_count(1.0), 30);
  EXPECT_EQ(s.frame_count(1.05), 32);  // k / fps < 1.05 s for k = 0..31
  EXPECT_EQ(s.frame_count(0.0), 0);
  EXPECT_EQ(FrameSampler(0.002, 25).frame_count(4.0), 100);
}

TEST(FrameSampler, EveryStepOfARunAnswersConsistently) {
  // Oracle: walking the steps of a 10 s run finds each frame once, in order, at its step,
  // never more than half a step from k / fps.
  for (double fps : {30.0, 24.0, 50.0, 29.97, 1000.0}) {
    const FrameSampler s(0.001, fps);
    const int64_t n = s.frame_count(10.0);
    int64_t next = 0;
    for (int64_t step = 0; step <= 10000; ++step) {
      const int64_t k = s.frame_at_step(step);
      if (k < 0 || k >= n) continue;
      ASSERT_EQ(k, next) << "fps " << fps << " step " << step;
      EXPECT_EQ(s.step_of_frame(k), step);
      EXPECT_LE(std::abs(step * 0.001 - s.frame_time_s(k)), 0.0005 + 1e-12) << "fps " << fps;
      ++next;
    }
    EXPECT_EQ(next, n) << "fps " << fps;
    EXPECT_EQ(n, static_cast<int64_t>(std::ceil(10.0 * fps - 1e-9))) << "fps " << fps;
  }
}

TEST(FrameSampler, WholeStepRatesAreExact) {
  const FrameSampler s(0.001, 50);
  for (int k = 0; k < 500; ++k) EXPECT_EQ(s.step_of_frame(k), 20 * k);
  EXPECT_EQ(s.frame_at_step(19), -1);
  EXPECT_EQ(s.frame_at_step(20), 1);
}

TEST(FrameSampler, RejectsRatesAbovePhysics) {
  EXPECT_THROW(FrameSampler(0.001, 1001), RenderError);
  EXPECT_THROW(FrameSampler(0.001, 0), RenderError);
  EXPECT_THROW(FrameSampler(0.0, 30), RenderError);
  EXPECT_NO_THROW(FrameSampler(0.001, 1000));
}

}  // namespace
}  // namespace hyperdog::render
