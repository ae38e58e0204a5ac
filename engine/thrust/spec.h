#pragma once
// The thrust manoeuvre's scene section, [controller.thrust] (its declaration: family.h).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/field_meta.h"

namespace aeroform {

/// The controller.type values the family flies.
inline constexpr std::string_view kThrustTypes[] = {"thrust_joint", "thrust_sequential"};

/// Its plots (render/thrust/view.cc draws them).
inline constexpr std::string_view kThrustPlots[] = {"secular", "amplitudes", "thrust_angles"};

/// [controller.thrust]: the time-optimal manoeuvre of [C] with a finite-thrust engine (models.md §8).
struct ThrustControllerSpec {
  double accel_mps2 = 1e-4;
  std::vector<double> boundary;
  double phase_deg = 0.0;
  double phase_z_deg = 0.0;

  template <class V>
  void Visit(V& v) {
    v.Field("accel_mps2", accel_mps2, {.unit = "m/s^2", .doc = "thrust acceleration a (K = 2a/λ² is the unit of length)",
                                       .min = 0, .min_open = true});
    v.Field("boundary", boundary,
            {.doc = "[Δr_cp0, ΔL_cp0, l0, l_z0] in units of K (dimensionless scene); empty: the [initial] state in metres"});
    v.Field("phase_deg", phase_deg, {.unit = "deg", .doc = "initial phase φ0 of l (with boundary)", .min = -360, .max = 360});
    v.Field("phase_z_deg", phase_z_deg, {.unit = "deg", .doc = "initial phase φ_z0 of l_z (with boundary)", .min = -360, .max = 360});
  }
};

}  // namespace aeroform
