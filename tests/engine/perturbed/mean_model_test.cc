// The J2 design model (engine/perturbed/mean_model.h): HCW where there is no J2, and with J2 a
// better prediction than HCW of an independent propagation of the truth's gravity.
#include "engine/perturbed/mean_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "engine/core/units.h"
#include "engine/perturbed/cvode.h"

namespace aeroform {
namespace {

constexpr double kR1 = 6718e3;

struct Case {
  GravityParams gravity;
  double omega = std::sqrt(gravity.mu_m3_s2 / (kR1 * kR1 * kR1));
  double period = 2.0 * kPi / omega;
  Vector6d chief = CircularOrbitState_I(kR1, gravity.mu_m3_s2, DegToRad(51.7), 0.0, 0.0);
  Vector6d deputy_O = StateFromHcwConstants((Vector6d() << 0.0, 0.0, 100.0, 0.0, 10.0, 0.0).finished(), omega);
};

TEST(MeanModel, WithoutJ2TheFitIsHcw) {
  Case c;
  c.gravity.j2 = 0.0;
  const Result<RelativeModel> fitted = FitMeanRelativeModel(c.gravity, c.chief, c.deputy_O, c.omega, c.period, 1.0);
  ASSERT_TRUE(fitted.ok()) << fitted.Message();
  const RelativeModel& model = *fitted.value;
  // to the relative motion's nonlinearity, of the order of 100 m / 6718 km = 1.5e-5
  EXPECT_NEAR(model.a_rad_s / c.omega, 1.0, 1e-4);
  EXPECT_NEAR(model.b_1_s2 / (3.0 * c.omega * c.omega), 1.0, 1e-4);
  EXPECT_EQ(model.k_1_s2, c.omega * c.omega);
}

TEST(MeanModel, WithJ2ItPredictsTheTruthsFreeFlightBetterThanHcw) {
  Case c;
  const Result<RelativeModel> fitted = FitMeanRelativeModel(c.gravity, c.chief, c.deputy_O, c.omega, c.period, 1.0);
  ASSERT_TRUE(fitted.ok()) << fitted.Message();
  const RelativeModel& model = *fitted.value;
  EXPECT_GT(std::abs(model.a_rad_s / c.omega - 1.0), 1e-4);  // J2 moves it by parts in a thousand
  // four orbits of free flight, integrated on their own (ARKODE, 60 s outputs), against each
  // model's free motion from the same start
  Eigen::VectorXd y0(12);
  y0 << c.chief, InertialOfRelative(c.chief, c.deputy_O);
  const CvodeRhs rhs = [&](double, const double* y, double* ydot) {
    for (int s = 0; s < 2; ++s) {
      Eigen::Map<Eigen::Vector3d>(ydot + 6 * s) = Eigen::Map<const Eigen::Vector3d>(y + 6 * s + 3);
      Eigen::Map<Eigen::Vector3d>(ydot + 6 * s + 3) = GravityAccel_I(c.gravity, Eigen::Map<const Eigen::Vector3d>(y + 6 * s));
    }
    return Status{};
  };
  CvodeSettings settings;
  settings.rtol = 1e-12;
  settings.atol = Eigen::VectorXd::Constant(12, 1e-8);
  RungeKutta ode(rhs, 0.0, y0, settings);
  const Matrix6d a_fit = model.SystemMatrix(), a_hcw = HcwSystemMatrix(c.omega);
  Eigen::Vector2d err_fit = Eigen::Vector2d::Zero(), err_hcw = Eigen::Vector2d::Zero();  // max |along|, |radial|
  for (double t = 60.0; t <= 4.0 * c.period; t += 60.0) {
    const Status advanced = ode.Advance(t);
    ASSERT_TRUE(advanced.ok()) << advanced.Message();
    const Eigen::VectorXd y = ode.y();
    const Vector6d truth = RelativeOfInertial(y.head<6>(), y.tail<6>());
    const Vector6d d_fit = (a_fit * t).exp() * c.deputy_O - truth, d_hcw = (a_hcw * t).exp() * c.deputy_O - truth;
    err_fit = err_fit.cwiseMax(Eigen::Vector2d(std::abs(d_fit(0)), std::abs(d_fit(2))));
    err_hcw = err_hcw.cwiseMax(Eigen::Vector2d(std::abs(d_hcw(0)), std::abs(d_hcw(2))));
  }
  // HCW's radial error grows orbit by orbit (3.9 m after four); the fit's stays under half a metre
  EXPECT_LT(err_fit(1), 0.2 * err_hcw(1)) << err_fit.transpose() << " against " << err_hcw.transpose();
  EXPECT_LT(err_fit(0), 0.5 * err_hcw(0)) << err_fit.transpose() << " against " << err_hcw.transpose();
}

}  // namespace
}  // namespace aeroform
