#pragma once

namespace fourlegs::localisation::detail {

// The square of a value: a standard deviation to the variance of the filters' noise matrices.
constexpr double sq(double value) { return value * value; }

}  // namespace fourlegs::localisation::detail
