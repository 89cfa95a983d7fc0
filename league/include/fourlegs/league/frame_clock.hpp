#pragma once
// The vision frame every per-frame clock counts: the ERS-7 camera's 30 frames per second
// (reference-facts, "Camera"). Robots, simulator and controller step by it.

namespace fourlegs::league {

inline constexpr int kFramesPerSecond = 30;
inline constexpr double kFrameSeconds = 1.0 / kFramesPerSecond;
inline constexpr double kFrameMs = 1000.0 / kFramesPerSecond;

// Frames as milliseconds, exact at whole seconds (30 frames are 1000 ms; 30 * kFrameMs is not).
constexpr double frames_to_ms(double frames) { return frames * 1000.0 / kFramesPerSecond; }

}  // namespace fourlegs::league
