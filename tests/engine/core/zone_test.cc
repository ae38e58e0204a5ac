// The forbidden zone (models.md §4.1) against the χ² tables, a Monte Carlo covariance and the
// covariance's differential equation.
#include "engine/core/zone.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace aeroform {
namespace {

constexpr double kOmega = 0.0011483863709268406;  // rad/s, r0 = 6711 km

TEST(ChiSquare, QuantilesMatchTheTablesAndInvertTheCdf) {
  // 6 degrees of freedom: the textbook 0.95 and 0.99 points
  EXPECT_NEAR(ChiSquare6Quantile(0.05), 12.591587, 1e-6);
  EXPECT_NEAR(ChiSquare6Quantile(0.01), 16.811894, 1e-6);
  EXPECT_NEAR(ChiSquare6Quantile(0.5), 5.348121, 1e-6);  // the median
  for (double eps : {0.9, 0.1, 1e-3, 1e-6, 1e-9, 1e-12}) {
    const double x = ChiSquare6Quantile(eps);
    EXPECT_NEAR(1.0 - ChiSquare6Cdf(x), eps, 1e-12 * std::max(eps, 1e-3)) << eps;
  }
}

TEST(Zone, StartsAsChiTimesTheSigmaOfPosition) {
  const Matrix6d p0 = InitialErrorCovariance(0.01, 1e-4);
  const double chi = std::sqrt(ChiSquare6Quantile(1e-6));
  EXPECT_NEAR(ZoneRadius(p0, chi), chi * 0.01, 1e-15);
}

TEST(Zone, CovarianceFollowsItsDifferentialEquation) {
  // P' = A P + P Aᵀ (K-13), by central differences of the closed-form propagation
  const Matrix6d p0 = InitialErrorCovariance(0.01, 1e-4);
  const Matrix6d a = HcwSystemMatrix(kOmega);
  for (double t : {100.0, 2000.0, 5000.0}) {
    const double h = 0.5;
    const Matrix6d dp = (PropagateCovariance(p0, kOmega, t + h) - PropagateCovariance(p0, kOmega, t - h)) / (2 * h);
    const Matrix6d p = PropagateCovariance(p0, kOmega, t);
    EXPECT_LT((dp - (a * p + p * a.transpose())).norm(), 1e-8 * p.norm()) << t;
  }
}

TEST(Zone, CovarianceMatchesAMonteCarloOfTheErrors) {
  const Matrix6d p0 = InitialErrorCovariance(0.01, 1e-4);
  std::mt19937 rng(42);
  std::normal_distribution<double> n;
  const double t = 3000.0;
  const Matrix6d phi = HcwTransition(kOmega, t);
  Matrix6d sample = Matrix6d::Zero();
  const int count = 200000;
  for (int i = 0; i < count; ++i) {
    Vector6d e;
    for (int k = 0; k < 6; ++k) e(k) = std::sqrt(p0(k, k)) * n(rng);
    const Vector6d et = phi * e;
    sample += et * et.transpose();
  }
  sample /= count;
  const Matrix6d p = PropagateCovariance(p0, kOmega, t);
  // each entry within 5 standard errors of its Monte Carlo estimate
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const double se = std::sqrt((p(i, i) * p(j, j) + p(i, j) * p(i, j)) / count);
      EXPECT_NEAR(sample(i, j), p(i, j), 5 * se) << i << "," << j;
    }
  }
}

TEST(Zone, TheThesisInputsGiveAZoneOfAboutElevenMetres) {
  // models.md §4.1: σ_p = 1 cm, σ_v = 0.1 mm/s, ε = 1e-6, one orbit: the thesis rounds its zone to 11 m
  const double period = 2 * M_PI / kOmega;
  const ZoneProfile z = ZoneRadiusProfile(InitialErrorCovariance(0.01, 1e-4), kOmega,
                                          std::sqrt(ChiSquare6Quantile(1e-6)), period, 1.0);
  EXPECT_GT(z.max_radius_m, 9.0);
  EXPECT_LT(z.max_radius_m, 13.0);
  RecordProperty("max_zone_radius_m", std::to_string(z.max_radius_m));
  // the radius grows with the error's drift: largest late in the orbit
  EXPECT_GT(z.max_time_s, 0.5 * period);
  // and the velocity variance the thesis prints literally (0.1 cm²/s²) gives about 300 m
  const ZoneProfile literal = ZoneRadiusProfile(InitialErrorCovariance(0.01, std::sqrt(1e-5)), kOmega,
                                                std::sqrt(ChiSquare6Quantile(1e-6)), period, 10.0);
  EXPECT_GT(literal.max_radius_m, 200.0);
  EXPECT_LT(literal.max_radius_m, 400.0);
}

}  // namespace
}  // namespace aeroform
