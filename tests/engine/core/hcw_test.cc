// HCW propagation against the closed form (K-2) and against a matrix exponential.
#include "engine/core/hcw.h"

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace aeroform {
namespace {

constexpr double kOmega = 0.0011483863709268406;  // rad/s, r0 = 6711 km

Vector6d SampleState() {
  Vector6d x;
  x << -45.0, 12.0, -48.0, 0.1, -0.02, 0.03;  // [m, m/s]
  return x;
}

TEST(Hcw, ConstantsRoundTrip) {
  const Vector6d x = SampleState();
  const Vector6d back = StateFromHcwConstants(HcwConstantsFromState(x, kOmega), kOmega);
  EXPECT_LT((back - x).norm(), 1e-12 * x.norm());
}

TEST(Hcw, FreeMotionSatisfiesTheEquations) {
  // central differences of the closed form against (K-1) with f = 0
  const Vector6d c = HcwConstantsFromState(SampleState(), kOmega);
  const double h = 0.5;  // s
  for (double t : {0.0, 100.0, 2500.0, 7000.0}) {
    const Vector6d xm = HcwFreeMotion(c, kOmega, t - h), x = HcwFreeMotion(c, kOmega, t),
                   xp = HcwFreeMotion(c, kOmega, t + h);
    const Vector6d derivative = (xp - xm) / (2 * h);
    const Vector6d expected = HcwSystemMatrix(kOmega) * x;
    EXPECT_LT((derivative - expected).norm(), 1e-8) << "t = " << t;
  }
}

TEST(Hcw, TransitionMatchesMatrixExponential) {
  for (double t : {1.0, 10.0, 1234.5}) {
    const Matrix6d expm = (HcwSystemMatrix(kOmega) * t).exp();
    EXPECT_LT((HcwTransition(kOmega, t) - expm).norm(), 1e-12 * expm.norm()) << "t = " << t;
  }
}

TEST(Hcw, ForceInputMatchesAugmentedExponential) {
  // exp([[A, B], [0, 0]] t) = [[Phi, Gamma], [0, I]]
  for (double t : {1.0, 0.1, 60.0}) {
    Eigen::Matrix<double, 9, 9> aug = Eigen::Matrix<double, 9, 9>::Zero();
    aug.topLeftCorner<6, 6>() = HcwSystemMatrix(kOmega);
    aug.block<3, 3>(3, 6).setIdentity();
    const Eigen::Matrix<double, 9, 9> e = (aug * t).exp();
    const Matrix63d gamma = e.topRightCorner<6, 3>();
    EXPECT_LT((HcwForceInput(kOmega, t) - gamma).norm(), 1e-12 * gamma.norm()) << "t = " << t;
  }
}

TEST(Hcw, SteppedPropagationMatchesClosedFormOverTenOrbits) {
  const double period_s = 2 * M_PI / kOmega;
  const int steps = static_cast<int>(std::ceil(10 * period_s));
  const Matrix6d phi = HcwTransition(kOmega, 1.0);
  const Vector6d x0 = SampleState();
  const Vector6d c = HcwConstantsFromState(x0, kOmega);
  Vector6d x = x0;
  double worst = 0.0;
  for (int k = 1; k <= steps; ++k) {
    x = phi * x;
    if (k % 500 == 0 || k == steps) {
      const Vector6d exact = HcwFreeMotion(c, kOmega, k * 1.0);
      worst = std::max(worst, (x - exact).norm() / exact.norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Hcw, ConstantForceMatchesIntegratedClosedForm) {
  // a constant along-track force f: x(t) = Phi x0 + Gamma f must satisfy the forced (K-1)
  Eigen::Vector3d f(-2e-6, 1e-7, 3e-7);
  const double t = 300.0, h = 0.25;
  auto x_at = [&](double s) { return Vector6d(HcwTransition(kOmega, s) * SampleState() +
                                              HcwForceInput(kOmega, s) * f); };
  const Vector6d derivative = (x_at(t + h) - x_at(t - h)) / (2 * h);
  Vector6d expected = HcwSystemMatrix(kOmega) * x_at(t);
  expected.tail<3>() += f;
  EXPECT_LT((derivative - expected).norm(), 1e-9);
}

}  // namespace
}  // namespace aeroform
