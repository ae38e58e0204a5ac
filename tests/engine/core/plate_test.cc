// The plate force against a direct evaluation of (K-6) and the p/g form (K-37, K-38).
#include "engine/core/plate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/core/units.h"

namespace aeroform {
namespace {

const PlateSurface kSurface{0.1, 0.1};
constexpr double kK = 1.37e-5;  // m/s^2

// (K-6) written out component by component with the flow along +x, for a normal of either side.
Eigen::Vector3d DirectK6(Eigen::Vector3d n, double k, double eps, double eta) {
  if (n.x() < 0) n = -n;
  const double c = n.x();  // e_v · n
  Eigen::Vector3d f;
  f.x() = -k * ((1 - eps) * c + 2 * eps * c * c * n.x() + (1 - eps) * eta * c * n.x());
  f.y() = -k * (2 * eps * c * c * n.y() + (1 - eps) * eta * c * n.y());
  f.z() = -k * (2 * eps * c * c * n.z() + (1 - eps) * eta * c * n.z());
  return f;
}

TEST(Plate, VectorFormMatchesDirectK6ForRandomNormals) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const Eigen::Vector3d f = PlateForce(n, Eigen::Vector3d::UnitX(), kK, kSurface);
    EXPECT_LT((f - DirectK6(n, kK, 0.1, 0.1)).norm(), 1e-15 * kK) << n.transpose();
  }
}

TEST(Plate, AngleFormMatchesVectorForm) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> theta(0, kPi / 2), phi(0, 2 * kPi);
  for (int i = 0; i < 1000; ++i) {
    const PlateAngles a{theta(rng), phi(rng)};
    const Eigen::Vector3d f = PlateForce(PlateNormal(a), Eigen::Vector3d::UnitX(), kK, kSurface);
    const double p = PlateP(a.theta_rad, kSurface), gg = PlateG(a.theta_rad, kSurface);
    const Eigen::Vector3d expected = kK * Eigen::Vector3d(p, gg * std::cos(a.phi_rad),
                                                          gg * std::sin(a.phi_rad));
    EXPECT_LT((f - expected).norm(), 1e-15 * kK);
  }
}

TEST(Plate, LimitsAndSigns) {
  // edge-on: no force; face-on: pure drag of k(1 + ε + η(1 − ε)) … as (K-37) gives at θ = π/2
  EXPECT_NEAR(PlateP(0.0, kSurface), 0.0, 1e-18);
  EXPECT_NEAR(PlateP(kPi / 2, kSurface), -2 * 0.1 + 0.1 * (0.1 - 1) + (0.1 - 1), 1e-15);
  EXPECT_NEAR(PlateG(kPi / 2, kSurface), 0.0, 1e-16);
  for (double t = 0.01; t < kPi / 2; t += 0.01) EXPECT_LE(PlateG(t, kSurface), 0.0);
}

TEST(Plate, DragOnlyGivesBxTimesSinAlphaDifference) {
  // §3.1: f2x − f1x = B_x (sin α2 − sin α1), B_x = −k(1 − ε), attitude θ = α, φ = 90°
  const double bx = -kK * (1 - kSurface.epsilon);
  for (double a1 : {0.0, 0.3, 1.2}) {
    for (double a2 : {0.0, 0.7, kPi / 2}) {
      const Eigen::Vector3d e_v = Eigen::Vector3d::UnitX();
      const double df = PlateDragOnlyForce(PlateNormal({a2, kPi / 2}), e_v, kK, kSurface).x() -
                        PlateDragOnlyForce(PlateNormal({a1, kPi / 2}), e_v, kK, kSurface).x();
      EXPECT_NEAR(df, bx * (std::sin(a2) - std::sin(a1)), 1e-18);
    }
  }
}

TEST(Plate, AnglesOfNormalInvertsPlateNormal) {
  for (double theta : {0.2, 1.0, 1.5}) {
    for (double phi : {0.0, 1.0, 3.0, 4.5, 6.2}) {
      const PlateAngles a = AnglesOfNormal(-PlateNormal({theta, phi}));  // the other side
      EXPECT_NEAR(a.theta_rad, theta, 1e-12);
      EXPECT_NEAR(a.phi_rad, phi, 1e-12);
    }
  }
  // edge-on, both sides are the same plate: φ is reported in [0, π)
  for (double phi : {0.5, 4.0}) {
    for (double side : {1.0, -1.0}) {
      const PlateAngles a = AnglesOfNormal(side * PlateNormal({0.0, phi}));
      EXPECT_EQ(a.theta_rad, 0.0);
      EXPECT_NEAR(a.phi_rad, std::fmod(phi, kPi), 1e-12);
    }
  }
}

}  // namespace
}  // namespace aeroform
