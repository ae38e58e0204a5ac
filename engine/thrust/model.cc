#include "engine/thrust/model.h"

#include <cmath>

namespace aeroform {

Eigen::Matrix<double, 6, 6> ThrustSystemMatrix() {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
  a(kDlCp, kDrCp) = -1.5;
  a(kLx, kLy) = -1.0;
  a(kLy, kLx) = 1.0;
  a(kXz, kYz) = -1.0;
  a(kYz, kXz) = 1.0;
  return a;
}

Eigen::Matrix<double, 6, 3> ThrustInputMatrix() {
  Eigen::Matrix<double, 6, 3> b = Eigen::Matrix<double, 6, 3>::Zero();
  b(kDrCp, 0) = 1.0;
  b(kDlCp, 1) = -1.0;
  b(kLx, 0) = 1.0;
  b(kLy, 1) = 0.5;
  b(kXz, 2) = 0.5;
  return b;
}

ThrustState ThrustFreeMotion(const ThrustState& x, double t) {
  const double c = std::cos(t), s = std::sin(t);
  ThrustState y;
  y(kDrCp) = x(kDrCp);
  y(kDlCp) = x(kDlCp) - 1.5 * t * x(kDrCp);
  y(kLx) = c * x(kLx) - s * x(kLy);
  y(kLy) = s * x(kLx) + c * x(kLy);
  y(kXz) = c * x(kXz) - s * x(kYz);
  y(kYz) = s * x(kXz) + c * x(kYz);
  return y;
}

ThrustState ThrustCostate(const ThrustState& p, double t) {
  // ψ_Δr' = 1.5 ψ_ΔL, ψ_ΔL' = 0, and both pairs turn like the state's
  const double c = std::cos(t), s = std::sin(t);
  ThrustState q;
  q(kDrCp) = p(kDrCp) + 1.5 * t * p(kDlCp);
  q(kDlCp) = p(kDlCp);
  q(kLx) = c * p(kLx) - s * p(kLy);
  q(kLy) = s * p(kLx) + c * p(kLy);
  q(kXz) = c * p(kXz) - s * p(kYz);
  q(kYz) = s * p(kXz) + c * p(kYz);
  return q;
}

Eigen::Vector3d ThrustSwitching(const ThrustState& psi) {
  return {psi(kDrCp) + psi(kLx), 0.5 * psi(kLy) - psi(kDlCp), 0.5 * psi(kXz)};
}

ThrustState ThrustStateOf(double dr_cp, double dl_cp, double l, double phi, double l_z, double phi_z) {
  ThrustState x;
  x << dr_cp, dl_cp, l * std::cos(phi), l * std::sin(phi), l_z * std::cos(phi_z), l_z * std::sin(phi_z);
  return x;
}

Vector6d HcwStateOfThrustState(const ThrustState& xs, const ThrustScales& s) {
  const ThrustState x = xs * s.LengthM();
  const double w = s.lambda_rad_s;
  const double dr = x(kDrCp) - x(kLx), dl = x(kDlCp) + 2.0 * x(kLy);
  const double dv_u = w * (0.5 * x(kDrCp) - dr), dv_r = w * x(kLy), dv_z = w * x(kXz);
  Vector6d o;
  o << dl, x(kYz), dr, dv_u - w * dr, dv_z, dv_r;
  return o;
}

ThrustState ThrustStateOfHcwState(const Vector6d& o, const ThrustScales& s) {
  return SecularVariables(o, s.lambda_rad_s) / s.LengthM();
}

}  // namespace aeroform
