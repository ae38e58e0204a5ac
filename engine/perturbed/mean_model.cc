#include "engine/perturbed/mean_model.h"

#include <Eigen/QR>
#include <cmath>
#include <vector>

#include "engine/perturbed/cvode.h"

namespace aeroform {

Result<RelativeModel> FitMeanRelativeModel(const GravityParams& gravity, const Vector6d& x1_I, const Vector6d& rel_O,
                                           double omega_rad_s, double period_s, double step_s) {
  RelativeModel model = RelativeModel::Hcw(omega_rad_s);
  Eigen::VectorXd y0(12);
  y0 << x1_I, InertialOfRelative(x1_I, rel_O);
  const CvodeRhs rhs = [&](double, const double* y, double* ydot) {
    for (int s = 0; s < 2; ++s) {
      const Eigen::Map<const Eigen::Vector3d> r(y + 6 * s), v(y + 6 * s + 3);
      Eigen::Map<Eigen::Vector3d>(ydot + 6 * s) = v;
      Eigen::Map<Eigen::Vector3d>(ydot + 6 * s + 3) = GravityAccel_I(gravity, r);
    }
    return Status{};
  };
  CvodeSettings settings;
  settings.rtol = 1e-13;
  settings.atol = Eigen::VectorXd(12);
  settings.atol << Eigen::VectorXd::Constant(3, 1e-7), Eigen::VectorXd::Constant(3, 1e-10),
      Eigen::VectorXd::Constant(3, 1e-7), Eigen::VectorXd::Constant(3, 1e-10);
  RungeKutta ode(rhs, 0.0, y0, settings);
  const int n = static_cast<int>(std::ceil(period_s / step_s));
  std::vector<Vector6d> rel(static_cast<size_t>(n) + 1);
  rel[0] = rel_O;
  for (int i = 1; i <= n; ++i) {
    if (Status advanced = ode.Advance(i * step_s); !advanced.ok()) return {std::nullopt, advanced.diagnostics};
    const Eigen::VectorXd y = ode.y();
    rel[static_cast<size_t>(i)] = RelativeOfInertial(y.head<6>(), y.tail<6>());
  }
  // rows: x'' = −2a z' and z'' = 2a x' + b z at each inner sample, unknowns (a, b)
  Eigen::MatrixXd lhs(2 * (n - 1), 2);
  Eigen::VectorXd accel(2 * (n - 1));
  for (int i = 1; i < n; ++i) {
    const Vector6d& e = rel[static_cast<size_t>(i)];
    const Vector6d d = (rel[static_cast<size_t>(i) + 1] - rel[static_cast<size_t>(i) - 1]) / (2.0 * step_s);
    const int r = 2 * (i - 1);
    lhs.row(r) << -2.0 * e(5), 0.0;
    accel(r) = d(3);
    lhs.row(r + 1) << 2.0 * e(3), e(2);
    accel(r + 1) = d(5);
  }
  const Eigen::Vector2d ab = lhs.colPivHouseholderQr().solve(accel);
  model.a_rad_s = ab(0);
  model.b_1_s2 = ab(1);
  if (!(std::isfinite(ab(0)) && std::isfinite(ab(1)) && model.InPlaneRate_rad_s() > 0.0)) {
    return Result<RelativeModel>::Fail("the fitted in-plane motion is not an ellipse (4a² ≤ b)");
  }
  return Result<RelativeModel>::Of(model);
}

}  // namespace aeroform
