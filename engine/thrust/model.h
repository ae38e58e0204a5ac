#pragma once
// The time-optimal finite-thrust problem of article [C] (models.md §8), dimensionless.
//
// State X = (Δr_cp, ΔL_cp, l_x, l_y, x_z, y_z) in units of K = 2a/λ², time t̄ = λt, control the
// unit thrust direction u = (cos α cos β, sin α cos β, sin β) (transverse, radial, lateral):
//   Δr_cp' = u_T, ΔL_cp' = −1.5 Δr_cp − u_S, l_x' = u_T − l_y, l_y' = u_S/2 + l_x,
//   x_z' = u_W/2 − y_z, y_z' = x_z.
// The mean offsets (Δr_cp, ΔL_cp) drift, (l_x, l_y) and (x_z, y_z) turn at the orbital rate.
#include <Eigen/Core>

#include "engine/core/hcw.h"

namespace aeroform {

using ThrustState = Eigen::Matrix<double, 6, 1>;
enum ThrustIndex { kDrCp = 0, kDlCp, kLx, kLy, kXz, kYz };

/// A and B of X' = A X + B u.
Eigen::Matrix<double, 6, 6> ThrustSystemMatrix();
Eigen::Matrix<double, 6, 3> ThrustInputMatrix();

/// e^{A t} applied to X, in closed form (t may be negative).
ThrustState ThrustFreeMotion(const ThrustState& x, double t);
/// The costate ψ(t) = e^{−Aᵀ t} ψ0 of ψ' = −Aᵀψ, in closed form.
ThrustState ThrustCostate(const ThrustState& psi0, double t);
/// Bᵀψ: the direction the thrust takes (models.md §8: (ψ_Δr + ψ_lx, ψ_ly/2 − ψ_ΔL, ψ_xz/2)).
Eigen::Vector3d ThrustSwitching(const ThrustState& psi);

/// Boundary conditions of [C]: the mean offsets and the amplitudes and phases of the two
/// oscillations (l_x = l cos φ, l_y = l sin φ, x_z = l_z cos φ_z, y_z = l_z sin φ_z).
ThrustState ThrustStateOf(double dr_cp, double dl_cp, double l, double phi_rad, double l_z, double phi_z_rad);

/// The dimensional scales: λ the orbital rate, a the thrust acceleration, K = 2a/λ².
struct ThrustScales {
  double lambda_rad_s = 0.0;
  double accel_mps2 = 0.0;
  double LengthM() const { return 2.0 * accel_mps2 / (lambda_rad_s * lambda_rad_s); }
};

/// HCW state of spacecraft 2 about spacecraft 1 ([x, y, z, x', y', z'], m and m/s) of a
/// dimensionless state: x = ΔL, y = Δz, z = Δr, x' = ΔV_u − λΔr, y' = ΔV_z, z' = ΔV_r.
Vector6d HcwStateOfThrustState(const ThrustState& x, const ThrustScales& s);
/// The inverse.
ThrustState ThrustStateOfHcwState(const Vector6d& x_O, const ThrustScales& s);
/// A unit thrust direction (u_T, u_S, u_W) in frame O: x transverse, y lateral, z radial.
inline Eigen::Vector3d ThrustDirection_O(const Eigen::Vector3d& u) { return {u(0), u(2), u(1)}; }

}  // namespace aeroform
