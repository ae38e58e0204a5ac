#pragma once
// Hill–Clohessy–Wiltshire relative motion about the reference point O (models.md §2).
//
// Frame O (orbital/Hill): x along-track, y orbit normal, z radial outward.
// A 6-D state is ordered [x, y, z, x', y', z'] in m and m/s.
#include <Eigen/Core>

namespace aeroform {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix63d = Eigen::Matrix<double, 6, 3>;

/// HCW constants c1..c6 (K-4) of the state x_O at t = 0, all in m.
Vector6d HcwConstantsFromState(const Vector6d& x_O, double omega_rad_s);

/// State at t = 0 from the HCW constants (the inverse of K-4).
Vector6d StateFromHcwConstants(const Vector6d& c_m, double omega_rad_s);

/// Free motion (K-2) at time t_s from the constants c_m.
Vector6d HcwFreeMotion(const Vector6d& c_m, double omega_rad_s, double t_s);

/// State-transition matrix Phi(t): x(t) = Phi(t) x(0) for free motion.
Matrix6d HcwTransition(double omega_rad_s, double t_s);

/// Force-input matrix Gamma(t) = ∫0^t Phi(s) ds B: x(t) = Phi x(0) + Gamma f for a specific
/// force f (m/s^2, frame O) held constant over [0, t].
Matrix63d HcwForceInput(double omega_rad_s, double t_s);

/// The continuous-time system matrix A of (K-1) (for tests and covariance propagation).
Matrix6d HcwSystemMatrix(double omega_rad_s);

/// The variables of [C] (models.md §8) of a relative state, in m: (Δr_cp, ΔL_cp, l_x, l_y, x_z,
/// y_z) with Δr_cp = 2(Δr + ΔV_u/λ), ΔL_cp = ΔL − 2ΔV_r/λ, l_x = Δr + 2ΔV_u/λ, l_y = ΔV_r/λ,
/// x_z = ΔV_z/λ, y_z = Δz, where x = ΔL, y = Δz, z = Δr, x' = ΔV_u − λΔr, y' = ΔV_z, z' = ΔV_r.
Vector6d SecularVariables(const Vector6d& x_O, double omega_rad_s);

}  // namespace aeroform
