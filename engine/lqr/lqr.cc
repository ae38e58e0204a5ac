#include "engine/lqr/lqr.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace aeroform {
namespace {

using Matrix12d = Eigen::Matrix<double, 12, 12>;

// The CARE's residual and its relative size.
double RelativeResidual(const Matrix6d& a, const Matrix6d& g, const Matrix6d& q, const Matrix6d& p) {
  const Matrix6d lin = a.transpose() * p + p * a;
  const Matrix6d quad = p * g * p;
  const double scale = q.norm() + lin.norm() + quad.norm();
  return (lin - quad + q).norm() / scale;
}

void Finish(const Matrix6d& a, const Matrix63d& b, const Matrix6d& g, const Matrix6d& q,
            const Eigen::Vector3d& r, LqrSolution& s) {
  s.p = 0.5 * (s.p + s.p.transpose());
  s.k = r.cwiseInverse().asDiagonal() * b.transpose() * s.p;
  s.residual = RelativeResidual(a, g, q, s.p);
  const Eigen::EigenSolver<Matrix6d> eig(a - b * s.k);
  s.closed_loop_eigenvalues.clear();
  for (int i = 0; i < 6; ++i) s.closed_loop_eigenvalues.push_back(eig.eigenvalues()(i));
  std::sort(s.closed_loop_eigenvalues.begin(), s.closed_loop_eigenvalues.end(), [](auto x, auto y) {
    return x.real() != y.real() ? x.real() < y.real() : x.imag() < y.imag();
  });
  s.stability_degree = -s.closed_loop_eigenvalues.back().real();
  s.ok = s.stability_degree > 0.0 && s.residual < 1e-8;
}

// One Newton–Kleinman step: P solves (A − GP)ᵀP' + P'(A − GP) + Q + P G P = 0.
Matrix6d KleinmanStep(const Matrix6d& a, const Matrix6d& g, const Matrix6d& q, const Matrix6d& p) {
  const Matrix6d f = a - g * p;
  return SolveLyapunov(f, q + p * g * p);
}

}  // namespace

Matrix63d LqrInputMatrix() {
  Matrix63d b = Matrix63d::Zero();
  b.bottomRows<3>().setIdentity();
  return b;
}

Matrix6d SolveLyapunov(const Matrix6d& f, const Matrix6d& m) {
  // vec(FᵀX + XF) = (I ⊗ Fᵀ + Fᵀ ⊗ I) vec(X)
  Eigen::Matrix<double, 36, 36> l = Eigen::Matrix<double, 36, 36>::Zero();
  const Matrix6d ft = f.transpose();
  for (int col = 0; col < 6; ++col) {
    l.block<6, 6>(6 * col, 6 * col) += ft;                       // (I ⊗ Fᵀ)
    for (int k = 0; k < 6; ++k) l.block<6, 6>(6 * col, 6 * k) += ft(col, k) * Matrix6d::Identity();  // (Fᵀ ⊗ I)
  }
  const Eigen::Matrix<double, 36, 1> x =
      l.fullPivLu().solve(-Eigen::Map<const Eigen::Matrix<double, 36, 1>>(m.data()));
  Matrix6d out = Eigen::Map<const Matrix6d>(x.data());
  return 0.5 * (out + out.transpose());
}

LqrSolution SolveLqr(double omega, const Vector6d& q_diag, const Eigen::Vector3d& r_diag) {
  return SolveLqr(HcwSystemMatrix(omega), q_diag, r_diag);
}

LqrSolution SolveLqr(const Matrix6d& a, const Vector6d& q_diag, const Eigen::Vector3d& r_diag) {
  const Matrix63d b = LqrInputMatrix();
  const Matrix6d q = q_diag.asDiagonal();
  const Matrix6d g = b * r_diag.cwiseInverse().asDiagonal() * b.transpose();

  // Scaled variables, well conditioned although r ~ 1e14 (u in m/s²): with x = Sx x̃,
  // Sx = diag(1, 1, 1, 1/τ, 1/τ, 1/τ), P̃ = Sx P Sx solves the CARE of Sx⁻¹ A Sx, Sx⁻¹ G Sx⁻¹ and
  // Sx Q Sx; multiplying by τ (time in units of τ) and scaling P̂ = c P̃ (G/c, cQ) keep the
  // solution. τ = (r/q)^(1/4) is the closed loop's time scale and c = τ³/r makes G̃ and Q̃ ~ 1.
  const double r_mean = std::cbrt(r_diag.prod());
  const double q_mean = std::cbrt(q_diag.head<3>().prod());
  const double tau = std::pow(r_mean / q_mean, 0.25);
  const double c = tau * tau * tau / r_mean;
  Vector6d sx;
  sx << 1, 1, 1, 1 / tau, 1 / tau, 1 / tau;
  const Matrix6d a_s = tau * sx.cwiseInverse().asDiagonal() * a * sx.asDiagonal();
  const Matrix6d g_s = tau / c * sx.cwiseInverse().asDiagonal() * g * sx.cwiseInverse().asDiagonal();
  const Matrix6d q_s = tau * c * sx.asDiagonal() * q * sx.asDiagonal();
  Matrix12d h;
  h << a_s, -g_s, -q_s, -a_s.transpose();

  // matrix sign function by Newton's iteration with determinant scaling
  Matrix12d z = h;
  for (int it = 0; it < 100; ++it) {
    const Eigen::PartialPivLU<Matrix12d> lu(z);
    const Matrix12d inv = lu.inverse();
    const double det = std::abs(lu.determinant());
    const double mu = det > 0.0 && std::isfinite(det) ? std::pow(det, -1.0 / 12.0) : 1.0;
    const Matrix12d next = 0.5 * (mu * z + inv / mu);
    const double change = (next - z).norm() / next.norm();
    z = next;
    if (change < 1e-13) break;
  }
  // P̃ from [Z12; Z22 + I] P̃ = −[Z11 + I; Z21]
  Eigen::Matrix<double, 12, 6> lhs, rhs;
  lhs << z.topRightCorner<6, 6>(), z.bottomRightCorner<6, 6>() + Matrix6d::Identity();
  rhs << z.topLeftCorner<6, 6>() + Matrix6d::Identity(), z.bottomLeftCorner<6, 6>();
  const Matrix6d p_s = lhs.colPivHouseholderQr().solve(-rhs);

  LqrSolution s;
  // back: P = Sx⁻¹ (P̂/c) Sx⁻¹
  s.p = sx.cwiseInverse().asDiagonal() * p_s * sx.cwiseInverse().asDiagonal() / c;
  s.p = 0.5 * (s.p + s.p.transpose());
  // polish: Newton–Kleinman converges quadratically from a stabilising P
  for (int i = 0; i < 3; ++i) {
    const Matrix6d next = KleinmanStep(a, g, q, s.p);
    if (!next.allFinite() || RelativeResidual(a, g, q, next) > RelativeResidual(a, g, q, s.p)) break;
    s.p = next;
  }
  Finish(a, b, g, q, r_diag, s);
  return s;
}

LqrSolution SolveLqrKleinman(double omega, const Vector6d& q_diag, const Eigen::Vector3d& r_diag,
                             const Matrix36d& k0, int iterations) {
  const Matrix6d a = HcwSystemMatrix(omega);
  const Matrix63d b = LqrInputMatrix();
  const Matrix6d q = q_diag.asDiagonal();
  const Matrix6d g = b * r_diag.cwiseInverse().asDiagonal() * b.transpose();
  const Eigen::Matrix3d r = r_diag.asDiagonal();
  Matrix36d k = k0;
  LqrSolution s;
  for (int i = 0; i < iterations; ++i) {
    // (A − BK)ᵀP + P(A − BK) + Q + KᵀRK = 0, then K = R⁻¹BᵀP
    const Matrix6d f = a - b * k;
    const Matrix6d p = SolveLyapunov(f, q + k.transpose() * r * k);
    const Matrix36d next = r_diag.cwiseInverse().asDiagonal() * b.transpose() * p;
    const double change = (next - k).norm() / next.norm();
    k = next;
    s.p = p;
    if (change < 1e-14) break;
  }
  Finish(a, b, g, q, r_diag, s);
  return s;
}

}  // namespace aeroform
