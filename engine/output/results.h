#pragma once
// What a feature needs to write its results into summary.json (engine/core/feature.h).
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/core/hcw.h"
#include "engine/output/summary.h"

namespace aeroform {

/// A 6-vector as a JSON array.
inline nlohmann::ordered_json JsonArray(const Vector6d& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < 6; ++i) a.push_back(v(i));
  return a;
}

/// `v` where `ok`, else nothing.
inline std::optional<double> When(bool ok, double v) { return ok ? std::optional<double>(v) : std::nullopt; }

/// The number, or null.
inline nlohmann::ordered_json OrNull(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

}  // namespace aeroform
