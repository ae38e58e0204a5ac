// The plate slew law of models.md §5.2.
#include "engine/core/slew.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "engine/core/units.h"

namespace aeroform {
namespace {

const SlewLimits kLimits{DegToRad(1.0)};  // 1 deg/s^2

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

Eigen::Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

TEST(Slew, StepCommandFromRestArrivesInExactlyTheMinimumSteps) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> delta_dist(1e-4, kPi / 2);
  for (double dt : {1.0, 0.5, 0.1, 2.0}) {
    for (double a_deg : {1.0, 5.0, 0.5}) {
      const SlewLimits limits{DegToRad(a_deg)};
      for (int trial = 0; trial < 200; ++trial) {
        const double delta = delta_dist(rng);
        const Eigen::Vector3d n0 = RandomUnit(rng);
        const Eigen::Vector3d axis = n0.cross(RandomUnit(rng)).normalized();
        const Eigen::Vector3d target = Eigen::AngleAxisd(delta, axis) * n0;
        const int expected = static_cast<int>(
            std::ceil(2.0 * std::sqrt(delta / limits.max_accel_rad_s2) / dt));
        PlateAttitude att{n0, Eigen::Vector3d::Zero()};
        int steps = 0;
        bool arrived = false;
        while (!arrived && steps < expected + 10) {
          arrived = SlewStep(limits, target, dt, att).arrived;
          ++steps;
        }
        ASSERT_EQ(steps, expected) << "delta = " << delta << " a = " << a_deg << " dt = " << dt;
        EXPECT_LT(AngleBetween(att.n_O, target), 1e-12);
        EXPECT_EQ(att.w_rad_s_O.norm(), 0.0);
      }
    }
  }
}

TEST(Slew, AccelerationBoundIsNeverExceeded) {
  std::mt19937 rng(5);
  for (double dt : {1.0, 0.25}) {
    PlateAttitude att{RandomUnit(rng), Eigen::Vector3d::Zero()};
    Eigen::Vector3d cmd = RandomUnit(rng);
    for (int k = 0; k < 20000; ++k) {
      if (k % 37 == 0) cmd = RandomUnit(rng);  // commands that jump mid-manoeuvre
      const Eigen::Vector3d w_before = att.w_rad_s_O;
      SlewStep(kLimits, cmd, dt, att);
      ASSERT_LE((att.w_rad_s_O - w_before).norm(), kLimits.max_accel_rad_s2 * dt * (1 + 1e-12));
      ASSERT_NEAR(att.n_O.norm(), 1.0, 1e-12);
    }
  }
}

TEST(Slew, TargetIsTheNearerSideOfTheTwoSidedPlate) {
  const Eigen::Vector3d n0 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d near = Eigen::AngleAxisd(DegToRad(10.0), Eigen::Vector3d::UnitY()) * n0;
  PlateAttitude att{n0, Eigen::Vector3d::Zero()};
  int steps = 0;
  while (!SlewStep(kLimits, -near, 1.0, att).arrived) ++steps;  // commanded as the far side
  ++steps;
  EXPECT_EQ(steps, static_cast<int>(std::ceil(2 * std::sqrt(DegToRad(10.0) / kLimits.max_accel_rad_s2))));
  EXPECT_LT(AngleBetween(att.n_O, near), 1e-12);  // it turned 10°, not 170°
}

TEST(Slew, UnswitchedStepsFollowTheStatedTrapezoid) {
  // far from the target the plate accelerates at a_max: travel (s + s_new)/2 · dt per step
  PlateAttitude att{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()};
  const Eigen::Vector3d target = Eigen::Vector3d::UnitX();  // 90° away
  const double a = kLimits.max_accel_rad_s2;
  double angle_before = 0.0;
  for (int k = 1; k <= 5; ++k) {
    SlewStep(kLimits, target, 1.0, att);
    const double angle = AngleBetween(Eigen::Vector3d::UnitZ(), att.n_O);
    EXPECT_NEAR(angle - angle_before, ((k - 1) * a + k * a) / 2.0, 1e-14);
    EXPECT_NEAR(att.w_rad_s_O.norm(), k * a, 1e-15);
    angle_before = angle;
  }
}

TEST(Slew, RateLimitIsRespected) {
  const SlewLimits limits{DegToRad(1.0), DegToRad(2.0)};
  PlateAttitude att{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Zero()};
  const Eigen::Vector3d target = Eigen::Vector3d::UnitX();
  int steps = 0;
  while (!SlewStep(limits, target, 1.0, att).arrived && steps < 1000) {
    ASSERT_LE(att.w_rad_s_O.norm(), limits.max_rate_rad_s * (1 + 1e-12));
    ++steps;
  }
  // 90° at 2°/s with 2 s to accelerate and 2 s to brake: 47 s in all
  EXPECT_EQ(steps + 1, 47);
  EXPECT_LT(AngleBetween(att.n_O, target), 1e-12);
}

}  // namespace
}  // namespace aeroform
