#include "engine/core/relative_model.h"

#include <cmath>

namespace aeroform {

RelativeModel RelativeModel::Hcw(double omega_rad_s) {
  return {omega_rad_s, 3.0 * omega_rad_s * omega_rad_s, omega_rad_s * omega_rad_s};
}

Matrix6d RelativeModel::SystemMatrix() const {
  Matrix6d a = Matrix6d::Zero();
  a.topRightCorner<3, 3>().setIdentity();
  a(3, 5) = -2.0 * a_rad_s;
  a(4, 1) = -k_1_s2;
  a(5, 3) = 2.0 * a_rad_s;
  a(5, 2) = b_1_s2;
  return a;
}

double RelativeModel::InPlaneRate_rad_s() const { return std::sqrt(4.0 * a_rad_s * a_rad_s - b_1_s2); }

Vector6d RelativeModel::FreeMotion(const Vector6d& c, double t_s) const {
  // x' + 2a z = K is constant; z = 2c1 + c2 sin λt + c3 cos λt about its mean 2c1 = 2aK/λ²
  const double lam = InPlaneRate_rad_s(), nu = std::sqrt(k_1_s2), a = a_rad_s;
  const double s = std::sin(lam * t_s), co = std::cos(lam * t_s);
  const double sy = std::sin(nu * t_s), cy = std::cos(nu * t_s);
  const double drift_mps = c(0) * lam * lam / a - 4.0 * a * c(0);  // the mean x', −3ωc1 for HCW
  Vector6d x;
  x << c(3) + drift_mps * t_s + 2.0 * a / lam * (c(1) * co - c(2) * s),  //
      c(4) * sy + c(5) * cy,                                               //
      2.0 * c(0) + c(1) * s + c(2) * co,                                   //
      drift_mps - 2.0 * a * (c(1) * s + c(2) * co),                        //
      nu * (c(4) * cy - c(5) * sy),                                        //
      lam * (c(1) * co - c(2) * s);
  return x;
}

}  // namespace aeroform
