#include "engine/core/hcw.h"

#include <cmath>

namespace aeroform {
namespace {

// c = C x0 (K-4), as a matrix.
Matrix6d ConstantsFromStateMatrix(double w) {
  Matrix6d c = Matrix6d::Zero();
  c(0, 2) = 2.0;      c(0, 3) = 1.0 / w;   // c1 = 2 z0 + x0'/w
  c(1, 5) = 1.0 / w;                       // c2 = z0'/w
  c(2, 2) = -3.0;     c(2, 3) = -2.0 / w;  // c3 = -3 z0 - 2 x0'/w
  c(3, 0) = 1.0;      c(3, 5) = -2.0 / w;  // c4 = x0 - 2 z0'/w
  c(4, 4) = 1.0 / w;                       // c5 = y0'/w
  c(5, 1) = 1.0;                           // c6 = y0
  return c;
}

// x(t) = M(t) c (K-2 and its derivative).
Matrix6d StateFromConstantsMatrix(double w, double t) {
  const double s = std::sin(w * t), co = std::cos(w * t);
  Matrix6d m = Matrix6d::Zero();
  m.row(0) << -3.0 * w * t, 2.0 * co, -2.0 * s, 1.0, 0.0, 0.0;      // x
  m.row(1) << 0.0, 0.0, 0.0, 0.0, s, co;                            // y
  m.row(2) << 2.0, s, co, 0.0, 0.0, 0.0;                            // z
  m.row(3) << -3.0 * w, -2.0 * w * s, -2.0 * w * co, 0.0, 0.0, 0.0;  // x'
  m.row(4) << 0.0, 0.0, 0.0, 0.0, w * co, -w * s;                   // y'
  m.row(5) << 0.0, w * co, -w * s, 0.0, 0.0, 0.0;                   // z'
  return m;
}

// ∫0^t M(s) ds, with 1 - cos written as 2 sin^2(wt/2) to keep precision for small steps.
Matrix6d IntegratedStateFromConstantsMatrix(double w, double t) {
  const double s = std::sin(w * t);
  const double half = std::sin(0.5 * w * t);
  const double one_minus_cos = 2.0 * half * half;
  Matrix6d m = Matrix6d::Zero();
  m.row(0) << -1.5 * w * t * t, 2.0 * s / w, -2.0 * one_minus_cos / w, t, 0.0, 0.0;
  m.row(1) << 0.0, 0.0, 0.0, 0.0, one_minus_cos / w, s / w;
  m.row(2) << 2.0 * t, one_minus_cos / w, s / w, 0.0, 0.0, 0.0;
  m.row(3) << -3.0 * w * t, -2.0 * one_minus_cos, -2.0 * s, 0.0, 0.0, 0.0;
  m.row(4) << 0.0, 0.0, 0.0, 0.0, s, -one_minus_cos;
  m.row(5) << 0.0, s, -one_minus_cos, 0.0, 0.0, 0.0;
  return m;
}

}  // namespace

Vector6d HcwConstantsFromState(const Vector6d& x_O, double omega_rad_s) {
  return ConstantsFromStateMatrix(omega_rad_s) * x_O;
}

Vector6d StateFromHcwConstants(const Vector6d& c_m, double omega_rad_s) {
  const double w = omega_rad_s;
  Vector6d x;
  x << 2.0 * c_m(1) + c_m(3), c_m(5), 2.0 * c_m(0) + c_m(2),
      -3.0 * c_m(0) * w - 2.0 * c_m(2) * w, c_m(4) * w, c_m(1) * w;
  return x;
}

Vector6d HcwFreeMotion(const Vector6d& c_m, double omega_rad_s, double t_s) {
  return StateFromConstantsMatrix(omega_rad_s, t_s) * c_m;
}

Matrix6d HcwTransition(double omega_rad_s, double t_s) {
  return StateFromConstantsMatrix(omega_rad_s, t_s) * ConstantsFromStateMatrix(omega_rad_s);
}

Matrix63d HcwForceInput(double omega_rad_s, double t_s) {
  const Matrix6d integral = IntegratedStateFromConstantsMatrix(omega_rad_s, t_s) *
                            ConstantsFromStateMatrix(omega_rad_s);
  return integral.rightCols<3>();  // B = [0; I] picks the velocity columns
}

Matrix6d HcwSystemMatrix(double omega_rad_s) {
  const double w = omega_rad_s;
  Matrix6d a = Matrix6d::Zero();
  a.topRightCorner<3, 3>().setIdentity();
  a(3, 5) = -2.0 * w;      // x'' = -2w z'
  a(4, 1) = -w * w;        // y'' = -w^2 y
  a(5, 3) = 2.0 * w;       // z'' = 2w x' + 3w^2 z
  a(5, 2) = 3.0 * w * w;
  return a;
}

Vector6d SecularVariables(const Vector6d& o, double w) {
  const double dr = o(2), dl = o(0), dv_u = o(3) + w * dr, dv_r = o(5), dv_z = o(4);
  Vector6d v;
  v << 2.0 * (dr + dv_u / w), dl - 2.0 * dv_r / w, dr + 2.0 * dv_u / w, dv_r / w, dv_z / w, o(1);
  return v;
}

}  // namespace aeroform
