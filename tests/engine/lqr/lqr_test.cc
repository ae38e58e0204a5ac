// LQR (models.md §5): the Riccati solution against its residual and a second method.
#include "engine/lqr/lqr.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

namespace aeroform {
namespace {

constexpr double kOmega = 0.0011483863709268406;  // rad/s, r0 = 6711 km

// A stabilising start for Kleinman: cancel C and D, then a damped spring of rate w0.
Matrix36d StabilisingGain(double w0) {
  const Matrix6d a = HcwSystemMatrix(kOmega);
  Matrix36d k = a.bottomRows<3>();  // [C, D]
  k.leftCols<3>() += w0 * w0 * Eigen::Matrix3d::Identity();
  k.rightCols<3>() += 2.0 * 0.7 * w0 * Eigen::Matrix3d::Identity();
  return k;
}

TEST(Lqr, SolvesTheRiccatiEquationForTheThesisWeights) {
  for (const auto& [rx, ryz] : {std::pair{4.5e13, 4e14}, std::pair{1e12, 1e16}, std::pair{1e16, 1e12},
                                std::pair{1e14, 1e14}}) {
    const LqrSolution s = SolveLqr(kOmega, Vector6d::Ones(), {rx, ryz, ryz});
    EXPECT_TRUE(s.ok) << rx << " " << ryz;
    EXPECT_LT(s.residual, 1e-10) << rx << " " << ryz;
    EXPECT_GT(s.stability_degree, 0.0);
    // P symmetric positive definite
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix6d>(s.p).eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Lqr, AgreesWithNewtonKleinman) {
  for (const auto& [rx, ryz] : {std::pair{4.5e13, 4e14}, std::pair{1e13, 1e15}}) {
    const Eigen::Vector3d r(rx, ryz, ryz);
    const LqrSolution sign = SolveLqr(kOmega, Vector6d::Ones(), r);
    const LqrSolution kleinman = SolveLqrKleinman(kOmega, Vector6d::Ones(), r, StabilisingGain(2e-3));
    ASSERT_TRUE(kleinman.ok);
    EXPECT_LT((sign.k - kleinman.k).norm(), 1e-8 * kleinman.k.norm());
    EXPECT_NEAR(sign.stability_degree, kleinman.stability_degree, 1e-9 * kleinman.stability_degree);
  }
}

TEST(Lqr, DoubleIntegratorLimitHasItsClosedForm) {
  // with ω → 0 each axis is x'' = u: K = [1/sqrt(r), sqrt(2) r^(-1/4)]
  const double r = 1e14;
  const LqrSolution s = SolveLqr(1e-12, Vector6d::Ones(), {r, r, r});
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(s.k(i, i), 1.0 / std::sqrt(r), 1e-6 / std::sqrt(r));
    EXPECT_NEAR(s.k(i, i + 3), std::sqrt(2.0) * std::pow(r, -0.25), 1e-6 * std::pow(r, -0.25));
  }
}

TEST(Lqr, LyapunovSolutionSatisfiesItsEquation) {
  const Matrix6d f = HcwSystemMatrix(kOmega) - LqrInputMatrix() * StabilisingGain(1e-3);
  const Matrix6d m = Matrix6d::Identity();
  const Matrix6d x = SolveLyapunov(f, m);
  EXPECT_LT((f.transpose() * x + x * f + m).norm(), 1e-9 * x.norm() * f.norm());
}

}  // namespace
}  // namespace aeroform
