#include "engine/lqr/lqr_controller.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "engine/core/model.h"
#include "engine/core/units.h"
#include "engine/core/sim.h"

namespace aeroform {

Matrix6d SelectionCovariance(double w, const SelectionSettings& s) {
  // x' = −2ω z fully correlated (no drift, c1 = 0)
  Matrix6d p = Matrix6d::Zero();
  p(0, 0) = s.sigma_x_m * s.sigma_x_m;
  p(1, 1) = s.sigma_y_m * s.sigma_y_m;
  p(2, 2) = s.sigma_z_m * s.sigma_z_m;
  p(3, 3) = 4.0 * w * w * s.sigma_z_m * s.sigma_z_m;
  p(2, 3) = p(3, 2) = -2.0 * w * s.sigma_z_m * s.sigma_z_m;
  p(4, 4) = s.sigma_vy_mps * s.sigma_vy_mps;
  p(5, 5) = s.sigma_vz_mps * s.sigma_vz_mps;
  return p;
}

namespace {

double MaxRealPart(const Eigen::MatrixXd& m) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(m).eigenvalues().real().maxCoeff();
}

SaturationCheck CheckSaturation(const Matrix6d& plant, double w, const LqrSolution& lqr, double k_mps2, double limit_u1,
                                double limit_lateral, const SelectionSettings& sel) {
  SaturationCheck c;
  const Matrix6d f = plant - LqrInputMatrix() * lqr.k;
  // the closed loop decouples: x, z, x', z' and y, y'
  const int in[4] = {0, 2, 3, 5}, out[2] = {1, 4};
  Eigen::MatrixXd f_in(4, 4), f_out(2, 2);
  for (int i = 0; i < 4; ++i) for (int j = 0; j < 4; ++j) f_in(i, j) = f(in[i], in[j]);
  for (int i = 0; i < 2; ++i) for (int j = 0; j < 2; ++j) f_out(i, j) = f(out[i], out[j]);
  c.stability_degree_inplane = -MaxRealPart(f_in);
  c.stability_degree_outofplane = -MaxRealPart(f_out);
  // P(t) = e^{Ft} P0 e^{Fᵀt} sampled every step over one orbit; P_ũ = K P Kᵀ / k²
  const Matrix6d step = (f * sel.step_s).exp();
  Matrix6d p = SelectionCovariance(w, sel);
  const int n = static_cast<int>(std::ceil(2.0 * kPi / w / sel.step_s));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Matrix3d pu = lqr.k * p * lqr.k.transpose() / (k_mps2 * k_mps2);
    c.ratio_u1 = std::max(c.ratio_u1, sel.sigma_scale * std::sqrt(std::max(0.0, pu(0, 0))) / limit_u1);
    const double lam = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(pu.bottomRightCorner<2, 2>()).eigenvalues()(1);
    c.ratio_lateral = std::max(c.ratio_lateral, sel.sigma_scale * std::sqrt(std::max(0.0, lam)) / limit_lateral);
    p = step * p * step.transpose();
  }
  c.saturates = c.ratio_u1 > 1.0 || c.ratio_lateral > 1.0;
  return c;
}

}  // namespace

LqrReport DesignLqr(const RelativeModel& plant, double omega, const Eigen::Vector3d& r_diag, double q, const PlateSurface& surface,
                    AllocationMode mode, double k_mps2, const SelectionSettings& selection) {
  LqrReport r;
  r.r_x = r_diag(0);
  r.r_yz = r_diag(1);
  r.r_z = r_diag(2);
  r.q = q;
  r.plant = plant;
  r.solution = SolveLqr(plant.SystemMatrix(), Vector6d::Constant(q), r_diag);
  const AllocationLimits limits = LimitsOf(surface);
  r.limit_u1 = limits.u1;
  r.limit_lateral = limits.lateral;
  r.mode = mode;
  if (r.solution.ok) {
    r.saturation = CheckSaturation(plant.SystemMatrix(), omega, r.solution, k_mps2, r.limit_u1, r.limit_lateral, selection);
  }
  return r;
}

ControlCommand LqrController::Command(const Model& model, const State& state) const {
  const double t_s = model.TimeOf(state.tick);
  const Vector6d rel = state.sat[1].x_O - state.sat[0].x_O;
  const Vector6d error = rel - model.ReferenceAt(t_s);
  const Eigen::Vector3d u_mps2 = -report_->solution.k * error;
  const Eigen::Vector3d u_tilde = u_mps2 / model.sat[0].k_mps2;
  const Allocation a = allocator_.Allocate(u_tilde, report_->mode, state.u_cmd(1));
  ControlCommand c;
  c.n_cmd_O = {PlateNormal(a.sat1), PlateNormal(a.sat2)};
  c.u_dem = u_tilde;
  c.du_dem_mps2 = u_mps2;
  c.saturated = a.saturated;
  c.unrealisable = a.unrealisable;
  return c;
}

}  // namespace aeroform
