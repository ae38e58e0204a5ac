#pragma once
// A toy controller family that lives in the tests only: the proof that a family is one folder and
// its registration lines (docs/development.md, "Adding a controller"). From `start_s`, for
// `burn_s`, satellite 2 turns its plate face-on while satellite 1 stays edge-on: the difference
// of drag changes the pair's along-track drift, which the family writes as a telemetry column.
#include <string_view>

#include "engine/scene/family.h"
#include "engine/scene/field_meta.h"
#include "render/dashboard/family_view.h"

namespace aeroform::drift {

inline constexpr std::string_view kTypes[] = {"drift"};
inline constexpr std::string_view kPlots[] = {"drift"};

/// [controller.drift]
struct Spec {
  double start_s = 0.0;
  double burn_s = 600.0;

  template <class V>
  void Visit(V& v) {
    v.Field("start_s", start_s, {.unit = "s", .doc = "drift: when satellite 2 turns face-on", .min = 0});
    v.Field("burn_s", burn_s, {.unit = "s", .doc = "drift: how long it stays face-on", .min = 0, .min_open = true});
  }
};

/// What a frame shows of the family: the burn's window.
struct Shown final : FamilyShown {
  Shown(double start, double burn) : start_s(start), burn_s(burn) {}
  double start_s, burn_s;
};

/// The secular along-track drift rate of a relative state, −3ω c1 with c1 = 2z + x'/ω (K-2, K-4).
inline double DriftRate_mps(const Vector6d& rel_O, double omega_rad_s) {
  return -6.0 * omega_rad_s * rel_O(2) - 3.0 * rel_O(3);
}

extern const ControllerFamily kFamily;
extern const dashboard::FamilyView kView;

}  // namespace aeroform::drift
