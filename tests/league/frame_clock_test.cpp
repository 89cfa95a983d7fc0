// The vision frame clock (league/frame_clock.hpp).

#include <fourlegs/league/frame_clock.hpp>

#include <gtest/gtest.h>

namespace fourlegs::league {
namespace {

TEST(FrameClock, ThirtyFramesASecondExactAtWholeSeconds) {
  EXPECT_EQ(kFramesPerSecond, 30);
  EXPECT_DOUBLE_EQ(kFrameSeconds * kFramesPerSecond, 1.0);
  EXPECT_DOUBLE_EQ(kFrameMs, 1000.0 / 30.0);
  // Timers compare against whole seconds: whole seconds of frames must be exactly that.
  for (int seconds = 0; seconds <= 600; ++seconds) {
    EXPECT_EQ(frames_to_ms(seconds * kFramesPerSecond), seconds * 1000.0) << seconds;
  }
  EXPECT_NE(30.0 * kFrameMs, 1000.0) << "why frames_to_ms multiplies first";
}

}  // namespace
}  // namespace fourlegs::league
