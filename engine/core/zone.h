#pragma once
// The forbidden zone of collision avoidance (models.md §4.1): the navigation error's covariance
// propagated freely, its Oxz projection, and the radius that holds the error with probability 1 − ε.
#include <Eigen/Core>
#include <vector>

#include "engine/core/hcw.h"

namespace aeroform {

/// CDF of the χ² distribution with 6 degrees of freedom: 1 − e^(−x/2)(1 + x/2 + x²/8).
double ChiSquare6Cdf(double x);

/// x with ChiSquare6Cdf(x) = 1 − epsilon, for 0 < epsilon < 1 (to a few ulp; never fails).
double ChiSquare6Quantile(double epsilon);

/// Knowledge-error covariance at t = 0: position σ on each axis, velocity σ on each axis.
Matrix6d InitialErrorCovariance(double sigma_position_m, double sigma_velocity_mps);

/// P(t) = Φ(t) P0 Φ(t)ᵀ for free HCW motion.
Matrix6d PropagateCovariance(const Matrix6d& p0, double omega_rad_s, double t_s);

/// R(t) = χ·sqrt(λ_max(P_xz)), the major semi-axis of the Oxz projection of the χ-ellipsoid.
double ZoneRadius(const Matrix6d& p, double chi);

/// R(t) every `step_s` over [0, horizon_s] (inclusive) and its maximum.
struct ZoneProfile {
  std::vector<double> t_s, radius_m;
  double max_radius_m = 0.0;
  double max_time_s = 0.0;
};
ZoneProfile ZoneRadiusProfile(const Matrix6d& p0, double omega_rad_s, double chi, double horizon_s,
                              double step_s);

}  // namespace aeroform
