#pragma once
// LQR formation control's scene section, [controller.lqr] (its declaration: family.h).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/field_meta.h"

namespace aeroform {

/// The controller.type values the family flies.
inline constexpr std::string_view kLqrTypes[] = {"lqr"};

inline constexpr std::string_view kAllocationModes[] = {"auto", "thesis", "nearest", "cross_track"};

inline constexpr std::string_view kDesignModels[] = {"auto", "hcw", "j2_mean"};

/// [controller.lqr]: LQR formation control with drag and lift (models.md §5).
struct LqrControllerSpec {
  // the defaults fly without chatter (docs/methods.md, "Plate motion"); the thesis' example is
  // r_yz = 4e14 with allocation = "thesis" (scenes/k2_lqr_reconfiguration.toml)
  double r_x = 4.5e13;
  double r_yz = 1e13;
  std::optional<double> r_z;  // unset: r_yz, or 100 r_yz under cross_track (RadialWeight, compile.cc)
  double q = 1.0;
  std::string allocation = "auto";
  std::string design_model = "auto";
  double sigma_x_m = 100.0;
  double sigma_y_m = 10.0;
  double sigma_z_m = 100.0;
  double sigma_vy_mps = 0.01;
  double sigma_vz_mps = 0.01;
  double sigma_scale = 1.0;

  template <class V>
  void Visit(V& v) {
    v.Field("r_x", r_x, {.unit = "s^4/m^2", .doc = "R weight of the along-track control u1 (m/s²)", .min = 0,
                         .min_open = true});
    v.Field("r_yz", r_yz, {.unit = "s^4/m^2", .doc = "R weight of the lateral controls u2, u3", .min = 0,
                           .min_open = true});
    v.Field("r_z", r_z, {.unit = "s^4/m^2", .doc = "R weight of the radial control u3 alone (none: r_yz, or 100 r_yz "
                                                   "where the allocation resolves to cross_track)", .min = 0,
                                           .min_open = true});
    v.Field("q", q, {.doc = "Q = q·I on the error state", .min = 0, .min_open = true});
    v.Field("allocation", allocation,
            {.doc = "inside the gap of the admissible region: nearest (the achievable force nearest the "
                    "demand) or thesis (largest lateral force, K-47); cross_track: nearest with the radial "
                    "demand u3 dropped, so that the lift stays along ±y and flips through edge-on (inside the gap "
                    "it keeps its last side); auto: cross_track, or nearest where the truth has J2",
             .choices = kAllocationModes});
    v.Field("design_model", design_model,
            {.doc = "the plant of the design and the reference's dynamics: hcw (the thesis), j2_mean (HCW's shape "
                    "with in-plane rates fitted to the truth's J2 gravity), auto (j2_mean under the perturbed "
                    "model with J2, hcw otherwise)",
             .choices = kDesignModels});
    constexpr FieldMeta sigma_m{.unit = "m", .doc = "selection (§5.3): initial error σ", .min = 0};
    constexpr FieldMeta sigma_mps{.unit = "m/s", .doc = "selection (§5.3): initial error σ", .min = 0};
    v.Field("sigma_x_m", sigma_x_m, sigma_m);
    v.Field("sigma_y_m", sigma_y_m, sigma_m);
    v.Field("sigma_z_m", sigma_z_m, {.unit = "m", .doc = "selection (§5.3): initial error σ; σ_x'0 = −2ω σ_z0, correlated", .min = 0});
    v.Field("sigma_vy_mps", sigma_vy_mps, sigma_mps);
    v.Field("sigma_vz_mps", sigma_vz_mps, sigma_mps);
    v.Field("sigma_scale", sigma_scale,
            {.doc = "selection (§5.3): σ multiple of the control ellipsoid checked against the limits", .min = 0,
             .min_open = true});
  }
};

}  // namespace aeroform
