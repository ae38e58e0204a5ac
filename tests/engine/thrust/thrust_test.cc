// The time-optimal thrust problem of [C]: its equations against the HCW equations they come from,
// the closed forms against integration, the pure lateral case's closed-form time, the optimality
// conditions of every solution, and joint against sequential.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/hcw.h"
#include "engine/core/units.h"
#include "engine/thrust/min_time.h"
#include "engine/thrust/model.h"

namespace aeroform {
namespace {

// RK4 of the dimensionless equations with a constant thrust direction.
ThrustState Rk4(ThrustState x, const Eigen::Vector3d& u, double t, int steps) {
  const auto a = ThrustSystemMatrix();
  const auto b = ThrustInputMatrix();
  const double h = t / steps;
  auto f = [&](const ThrustState& y) { return ThrustState(a * y + b * u); };
  for (int k = 0; k < steps; ++k) {
    const ThrustState k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
    x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return x;
}

const ThrustScales kScales{std::sqrt(3.986004418e14 / std::pow(6711e3, 3)), 1e-4};

TEST(ThrustModel, DimensionlessEquationsAreTheHcwEquations) {
  // a state and a constant thrust, mapped forward both ways over 2000 s
  const ThrustState x0 = ThrustStateOf(2, 140, 10, 0.3, 2, -0.7);
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const double t_s = 2000.0;
  const Vector6d o0 = HcwStateOfThrustState(x0, kScales);
  const Vector6d o1 = HcwTransition(kScales.lambda_rad_s, t_s) * o0 +
                      HcwForceInput(kScales.lambda_rad_s, t_s) * (kScales.accel_mps2 * ThrustDirection_O(u));
  const ThrustState x1 = Rk4(x0, u, kScales.lambda_rad_s * t_s, 4000);
  EXPECT_LT((ThrustStateOfHcwState(o1, kScales) - x1).norm(), 1e-9 * x1.norm());
  EXPECT_LT((HcwStateOfThrustState(x1, kScales) - o1).head<3>().norm(), 1e-9 * o1.head<3>().norm());
  // and the mapping round-trips
  EXPECT_LT((ThrustStateOfHcwState(o0, kScales) - x0).norm(), 1e-12 * x0.norm());
}

TEST(ThrustModel, MeanOffsetsAreTheHcwDriftConstants) {
  // Δr_cp = 2 c1 and ΔL_cp = c4, in units of K
  const ThrustState x = ThrustStateOf(2, 140, 10, 1.1, 2, 0.4);
  const Vector6d c = HcwConstantsFromState(HcwStateOfThrustState(x, kScales), kScales.lambda_rad_s);
  EXPECT_NEAR(2.0 * c(0) / kScales.LengthM(), x(kDrCp), 1e-10);
  EXPECT_NEAR(c(3) / kScales.LengthM(), x(kDlCp), 1e-10);
}

TEST(ThrustModel, ClosedFormsAgreeWithIntegrationAndTheAdjointPairing) {
  const ThrustState x0 = ThrustStateOf(2, 140, 10, 0.3, 2, -0.7);
  ThrustState psi0;
  psi0 << 0.3, -0.02, 0.5, -0.1, 0.2, 0.7;
  for (double t : {0.7, 3.0, -2.0}) {
    EXPECT_LT((ThrustFreeMotion(x0, t) - Rk4(x0, Eigen::Vector3d::Zero(), t, 2000)).norm(), 1e-10 * x0.norm());
    // ψ(t)ᵀ X(t) is constant along free motion
    EXPECT_NEAR(ThrustCostate(psi0, t).dot(ThrustFreeMotion(x0, t)), psi0.dot(x0), 1e-12 * 140);
  }
}

TEST(MinTime, PureLateralTimeShrinksTheAmplitudeByOneEachHalfRevolution) {
  // bang-bang arcs about (x_z, y_z) = (0, ±1/2), switching every π: an amplitude of n takes n
  // half revolutions, whatever the phase (π/2, where the first switch falls on t = 0, excepted)
  for (int n : {1, 2, 3}) {
    for (double phase : {0.0, 1.0, 2.5, 4.0}) {
      const ThrustState x0 = ThrustStateOf(0, 0, 0, 0, n, phase);
      const MinTimeSolution s = SolveMinTime(ThrustStage::kLateral, x0);
      ASSERT_TRUE(s.ok) << s.message;
      EXPECT_NEAR(s.t_f, n * kPi, 1e-8) << n << " at " << phase;
      // the joint scheme has nothing else to do and finds the same
      const MinTimeSolution j = SolveMinTime(ThrustStage::kJoint, x0);
      ASSERT_TRUE(j.ok) << j.message;
      EXPECT_NEAR(j.t_f, n * kPi, 1e-7) << n << " at " << phase;
    }
  }
}

struct Variant {
  const char* name;
  double dr, dl, l, lz;
};
const Variant kVariants[] = {{"1", 2, 140, 10, 2}, {"2", 2, 140, 2, 10}, {"3", 20, 2800, 2, 10}};

TEST(MinTime, EverySolutionMeetsTheOptimalityConditions) {
  for (const Variant& v : kVariants) {
    const ThrustSolutions s = SolveBothSchemes(ThrustStateOf(v.dr, v.dl, v.l, 0, v.lz, 0));
    for (const MinTimeSolution* m : {&s.joint, &s.longitudinal, &s.lateral}) {
      ASSERT_TRUE(m->ok) << "variant " << v.name << ": " << m->message;
      EXPECT_LT(m->final_residual, 1e-8) << v.name;
      EXPECT_LT(m->max_abs_hamiltonian, 1e-8) << v.name;
      EXPECT_LT(m->max_thrust_law_error, 1e-6) << v.name;
      EXPECT_LT(m->t_f_last_step, 1e-6) << v.name;
    }
    // joint is never slower than sequential, and no faster than either part alone
    EXPECT_LE(s.joint.t_f, s.t_sequential() + 1e-9) << v.name;
    EXPECT_GE(s.joint.t_f, s.longitudinal.t_f - 1e-9) << v.name;
    const MinTimeSolution lateral_alone =
        SolveMinTime(ThrustStage::kLateral, ThrustStateOf(v.dr, v.dl, v.l, 0, v.lz, 0));
    EXPECT_GE(s.joint.t_f, lateral_alone.t_f - 1e-9) << v.name;
  }
}

}  // namespace
}  // namespace aeroform
