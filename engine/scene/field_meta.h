#pragma once
// What a scene field is: its unit, its doc line and its valid values. Every [section] struct's
// `Visit` describes its fields with it (engine/scene/spec.h), also the controller families' own.
#include <array>
#include <limits>
#include <span>
#include <string_view>

namespace aeroform {

/// What a field means and which values are valid.
struct FieldMeta {
  std::string_view unit;  // e.g. "kg", "deg"; empty for dimensionless
  std::string_view doc;   // one line for the schema
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // min itself is excluded
  bool max_open = false;
  std::span<const std::string_view> choices = {};  // for string fields: the allowed values
};

using Vec6 = std::array<double, 6>;
/// One row of a scripted attitude list: [t_s, theta_deg, phi_deg].
using KeyframeRow = std::array<double, 3>;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace aeroform
