#pragma once
// A linear model of the relative motion about O with the HCW equations' shape and its rates free
// (docs/models.md §6.1): x'' = −2a z' + u_x, y'' = −k y + u_y, z'' = 2a x' + b z + u_z, in frame
// O (x along-track, y orbit normal, z radial out). HCW at ω is a = ω, b = 3ω², k = ω².
#include "engine/core/hcw.h"

namespace aeroform {

struct RelativeModel {
  double a_rad_s = 0.0;  // the Coriolis rate
  double b_1_s2 = 0.0;   // the radial stiffness
  double k_1_s2 = 0.0;   // the cross-track stiffness

  static RelativeModel Hcw(double omega_rad_s);

  /// A of e' = A e + B u, B = [0; I].
  Matrix6d SystemMatrix() const;
  /// The in-plane ellipse's rate sqrt(4a² − b), rad/s (ω for HCW).
  double InPlaneRate_rad_s() const;
  /// The free motion at t_s of the relative orbit that HCW constants c_m describe, in this model:
  /// the same drift constant c1, in-plane ellipse (c2, c3), along-track offset c4 and cross-track
  /// oscillation (c5, c6), each at this model's rates. For the HCW model it is K-2.
  Vector6d FreeMotion(const Vector6d& c_m, double t_s) const;
};

}  // namespace aeroform
