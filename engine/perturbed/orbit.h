#pragma once
// Inertial orbital mechanics of the perturbed model (models.md §6): gravity with J2, the orbital
// frame of satellite 1, relative state ↔ inertial states, circular initial orbits.
//
// Frames: I (Earth-centred inertial), O (orbital frame of satellite 1: x along-track, y along
// the orbit normal, z radial out). A 6-D state is [position, velocity].
#include <Eigen/Core>

#include "engine/core/hcw.h"

namespace aeroform {

/// Central gravity and the J2 term.
struct GravityParams {
  double mu_m3_s2 = 3.986004418e14;
  double j2 = 1082.6e-6;            // 0: central gravity only
  double radius_j2_m = 6378.0e3;    // R_E,J2
};

/// Gravitational acceleration at r_I, m/s^2: −μR/|R|³ + D^J2.
Eigen::Vector3d GravityAccel_I(const GravityParams& g, const Eigen::Vector3d& r_I_m);

/// Specific orbital energy v²/2 − μ/r plus the J2 potential, m²/s² (conserved without drag).
double OrbitEnergy(const GravityParams& g, const Vector6d& x_I);

/// The orbital frame of a satellite: G (rows: the O axes in I, so v_O = G v_I) and ω = R×V/|R|².
struct OrbitalFrame {
  Eigen::Matrix3d g_OI;
  Eigen::Vector3d omega_I_rad_s;
};
OrbitalFrame OrbitalFrameOf(const Vector6d& x1_I);

/// r = G(R2 − R1), v = G[(V2 − V1) − ω × (R2 − R1)] in satellite 1's orbital frame.
Vector6d RelativeOfInertial(const Vector6d& x1_I, const Vector6d& x2_I);

/// The inverse: satellite 2's inertial state from satellite 1's and the relative state.
Vector6d InertialOfRelative(const Vector6d& x1_I, const Vector6d& rel_O);

/// A circular orbit's state at its argument of latitude, speed sqrt(μ/r) ⊥ R.
Vector6d CircularOrbitState_I(double radius_m, double mu_m3_s2, double inclination_rad, double raan_rad,
                              double argument_of_latitude_rad);

/// Right ascension of the ascending node of the osculating orbit, rad in (−π, π].
double RaanOf(const Vector6d& x_I);

}  // namespace aeroform
