#pragma once

// Tolerances and comparisons the league tests share: the frames are exact up to rounding.

#include "fourlegs/league/frames.hpp"

#include <gtest/gtest.h>

namespace fourlegs::league::testing {

inline constexpr double kTolCm = 1e-9;
inline constexpr double kTolDeg = 1e-9;

inline void expect_near(Point actual, Point expected) {
  EXPECT_NEAR(actual.x_cm, expected.x_cm, kTolCm);
  EXPECT_NEAR(actual.y_cm, expected.y_cm, kTolCm);
}

inline void expect_near(const Pose& actual, const Pose& expected) {
  EXPECT_NEAR(actual.x_cm, expected.x_cm, kTolCm);
  EXPECT_NEAR(actual.y_cm, expected.y_cm, kTolCm);
  EXPECT_NEAR(actual.heading_deg, expected.heading_deg, kTolDeg);
}

}  // namespace fourlegs::league::testing
