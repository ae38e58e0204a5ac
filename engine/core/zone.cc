#include "engine/core/zone.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace aeroform {

double ChiSquare6Cdf(double x) {
  if (x <= 0.0) return 0.0;
  return -std::expm1(-0.5 * x + std::log1p(0.5 * x + 0.125 * x * x));
}

double ChiSquare6Quantile(double epsilon) {
  // solve g(x) = log(1 + x/2 + x²/8) − x/2 − log ε = 0; g falls monotonically for x > 0
  // (g' = −(x²/16)/(1 + x/2 + x²/8)), so a bracketed Newton iteration converges from anywhere
  const double log_eps = std::log(epsilon);
  auto g = [&](double x) { return std::log1p(0.5 * x + 0.125 * x * x) - 0.5 * x - log_eps; };
  double lo = 0.0, hi = 2.0;
  while (g(hi) > 0.0) hi *= 2.0;
  double x = 0.5 * (lo + hi);
  for (int i = 0; i < 200; ++i) {
    const double gx = g(x);
    if (gx > 0.0) lo = x; else hi = x;
    const double slope = -(x * x / 16.0) / (1.0 + 0.5 * x + 0.125 * x * x);
    double next = slope != 0.0 ? x - gx / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // keep to the bracket
    if (std::abs(next - x) <= 1e-15 * x) return next;
    x = next;
  }
  return x;
}

Matrix6d InitialErrorCovariance(double sp, double sv) {
  Matrix6d p = Matrix6d::Zero();
  p.diagonal() << sp * sp, sp * sp, sp * sp, sv * sv, sv * sv, sv * sv;
  return p;
}

Matrix6d PropagateCovariance(const Matrix6d& p0, double omega_rad_s, double t_s) {
  const Matrix6d phi = HcwTransition(omega_rad_s, t_s);
  return phi * p0 * phi.transpose();
}

double ZoneRadius(const Matrix6d& p, double chi) {
  Eigen::Matrix2d pxz;
  pxz << p(0, 0), p(0, 2), p(2, 0), p(2, 2);
  const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(pxz).eigenvalues()(1);
  return chi * std::sqrt(std::max(0.0, lambda_max));
}

ZoneProfile ZoneRadiusProfile(const Matrix6d& p0, double omega_rad_s, double chi, double horizon_s,
                              double step_s) {
  ZoneProfile z;
  const long n = static_cast<long>(std::ceil(horizon_s / step_s - 1e-9));
  for (long k = 0; k <= n; ++k) {
    const double t = std::min(horizon_s, static_cast<double>(k) * step_s);
    const double r = ZoneRadius(PropagateCovariance(p0, omega_rad_s, t), chi);
    z.t_s.push_back(t);
    z.radius_m.push_back(r);
    if (r > z.max_radius_m) z.max_radius_m = r, z.max_time_s = t;
  }
  return z;
}

}  // namespace aeroform
