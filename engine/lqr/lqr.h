#pragma once
// LQR formation control (models.md §5): the continuous algebraic Riccati equation of the HCW
// error dynamics e' = A e + B u, B = [0; I], u in m/s², cost ∫ eᵀQe + uᵀRu dt.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "engine/core/hcw.h"

namespace aeroform {

using Matrix36d = Eigen::Matrix<double, 3, 6>;

/// A solution of AᵀP + PA − PBR⁻¹BᵀP + Q = 0 and what it gives.
struct LqrSolution {
  Matrix6d p = Matrix6d::Zero();
  Matrix36d k = Matrix36d::Zero();          // u = −K e
  double residual = 0.0;                    // ‖CARE(P)‖ / (‖Q‖ + ‖AᵀP + PA‖ + ‖PGP‖)
  std::vector<std::complex<double>> closed_loop_eigenvalues;  // of A − BK, sorted by real part
  double stability_degree = 0.0;            // −max Re λ(A − BK), 1/s
  bool ok = false;                          // stabilising and the residual small
};

/// The input matrix B = [0; I] of (K-42).
Matrix63d LqrInputMatrix();

/// Solves the CARE for the HCW plant at ω with Q = diag(q) and R = diag(r): the matrix-sign
/// function of the Hamiltonian in time- and state-scaled variables (the weights are 1e13…1e15),
/// polished by Newton–Kleinman steps.
LqrSolution SolveLqr(double omega_rad_s, const Vector6d& q_diag, const Eigen::Vector3d& r_diag);

/// The same for the plant e' = A e + B u of any A (engine/core/relative_model.h).
LqrSolution SolveLqr(const Matrix6d& a, const Vector6d& q_diag, const Eigen::Vector3d& r_diag);

/// Newton–Kleinman iteration from a stabilising gain K0 (a second, independent method).
LqrSolution SolveLqrKleinman(double omega_rad_s, const Vector6d& q_diag, const Eigen::Vector3d& r_diag,
                             const Matrix36d& k0, int iterations = 60);

/// X with FᵀX + XF + M = 0 (F stable), by the Kronecker form.
Matrix6d SolveLyapunov(const Matrix6d& f, const Matrix6d& m);

}  // namespace aeroform
