// The relative model with HCW's shape and free rates (engine/core/relative_model.h) against K-2
// and against its own equations through the matrix exponential.
#include "engine/core/relative_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

namespace aeroform {
namespace {

constexpr double kOmega = 1.1465919506685473e-3;  // 6718 km

// a J2-like model: the rates a few parts in a thousand off HCW's
RelativeModel Perturbed() { return {kOmega * (1 + 1.27e-3), 3 * kOmega * kOmega * (1 + 2.4e-3), kOmega * kOmega * (1 + 2.5e-3)}; }

Vector6d Constants() {
  Vector6d c;
  c << 0.7, -20.0, 100.0, 15.0, 10.0, -4.0;
  return c;
}

TEST(RelativeModel, TheHcwModelIsTheHcwSolution) {
  const RelativeModel hcw = RelativeModel::Hcw(kOmega);
  EXPECT_EQ(hcw.SystemMatrix(), HcwSystemMatrix(kOmega));
  EXPECT_DOUBLE_EQ(hcw.InPlaneRate_rad_s(), kOmega);
  for (double t : {0.0, 1.0, 1234.5, 5480.0, 43840.0}) {
    const Vector6d mine = hcw.FreeMotion(Constants(), t), k2 = HcwFreeMotion(Constants(), kOmega, t);
    EXPECT_LT((mine - k2).head<3>().cwiseAbs().maxCoeff(), 1e-9) << t;
    EXPECT_LT((mine - k2).tail<3>().cwiseAbs().maxCoeff(), 1e-12) << t;
  }
}

TEST(RelativeModel, ItsFreeMotionSolvesItsEquations) {
  // x(t) = e^{At} x(0): the closed form against the matrix exponential, drift included
  const RelativeModel m = Perturbed();
  const Vector6d x0 = m.FreeMotion(Constants(), 0.0);
  for (double t : {10.0, 2000.0, 5480.0, 20000.0}) {
    const Vector6d expected = (m.SystemMatrix() * t).exp() * x0;
    const Vector6d got = m.FreeMotion(Constants(), t);
    EXPECT_LT((got - expected).head<3>().cwiseAbs().maxCoeff(), 1e-8 * x0.head<3>().norm()) << t;
    EXPECT_LT((got - expected).tail<3>().cwiseAbs().maxCoeff(), 1e-8 * x0.tail<3>().norm()) << t;
  }
}

TEST(RelativeModel, WithoutDriftTheInPlaneEllipseClosesAfterItsOwnPeriod) {
  const RelativeModel m = Perturbed();
  Vector6d c = Constants();
  c(0) = 0.0;
  const double period_s = 2.0 * M_PI / m.InPlaneRate_rad_s();
  const Vector6d start = m.FreeMotion(c, 300.0), after = m.FreeMotion(c, 300.0 + period_s);
  for (int i : {0, 2, 3, 5}) EXPECT_NEAR(after(i), start(i), 1e-9 * 200.0) << i;
  // after HCW's period instead, it has not: its rate is not ω
  EXPECT_GT(std::abs(m.FreeMotion(c, 300.0 + 2.0 * M_PI / kOmega)(0) - start(0)), 0.1);
}

}  // namespace
}  // namespace aeroform
