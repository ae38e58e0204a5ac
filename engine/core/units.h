#pragma once
// Unit conversions used across aeroform; every literal carries its unit in its name.
#include <limits>
#include <numbers>

namespace aeroform {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kMPerKm = 1000.0;
/// "None": a quantity a model or a step does not produce.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Degrees to radians.
constexpr double DegToRad(double deg) { return deg * kRadPerDeg; }
/// Radians to degrees.
constexpr double RadToDeg(double rad) { return rad * kDegPerRad; }

}  // namespace aeroform
