// Attitude allocation (models.md §5.1): round trips through the plate force, and the admissible
// region against brute force over the (θ1, θ2) square.
#include "engine/lqr/allocation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <random>
#include <thread>
#include <vector>

#include "engine/core/units.h"

namespace aeroform {
namespace {

const PlateSurface kSurface{0.1, 0.1};

TEST(Allocation, RegionBoundsMatchBruteForce) {
  const Allocator a(kSurface);
  // every (θ1, θ2) on a fine grid: its ũ1 and L must lie inside the bounds of its ũ1, and the
  // bounds are reached by some grid point to within the grid's resolution
  const int n = 600;
  const int bins = 24;
  std::vector<double> lo(bins, 1e9), hi(bins, -1e9), centre(bins);
  const double width = a.LimitU1() / bins;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double t1 = kPi / 2 * i / n, t2 = kPi / 2 * j / n;
      const double u1 = PlateP(t2, kSurface) - PlateP(t1, kSurface);
      const double l = -(PlateG(t1, kSurface) + PlateG(t2, kSurface));
      if ((i * 7 + j) % 11 == 0) {  // a sample of the grid against the exact bounds of its ũ1
        const LateralBounds b = a.Bounds(u1);
        ASSERT_GE(l, b.lo - 1e-9) << std::setprecision(17) << t1 << " " << t2 << " " << u1 << " " << b.lo;
        ASSERT_LE(l, b.hi + 1e-9) << std::setprecision(17) << t1 << " " << t2 << " " << u1 << " " << b.hi;
      }
      // thin slices of ũ1 around bin centres
      const int k = static_cast<int>(std::floor(std::abs(u1) / width));
      if (k < bins && std::abs(std::abs(u1) - (k + 0.5) * width) < 5e-4) {
        lo[k] = std::min(lo[k], l), hi[k] = std::max(hi[k], l);
      }
    }
  }
  // the square's edges θ2 = 0 and θ1 = π/2, where the curves end, finely
  for (int i = 0; i <= 400000; ++i) {
    const double t = kPi / 2 * i / 400000;
    for (const auto& [t1, t2] : {std::pair{t, 0.0}, std::pair{kPi / 2, t}}) {
      const double u1 = PlateP(t2, kSurface) - PlateP(t1, kSurface);
      const double l = -(PlateG(t1, kSurface) + PlateG(t2, kSurface));
      const int k = static_cast<int>(std::floor(std::abs(u1) / width));
      if (k < bins && std::abs(std::abs(u1) - (k + 0.5) * width) < 5e-4) {
        lo[k] = std::min(lo[k], l), hi[k] = std::max(hi[k], l);
      }
    }
  }
  for (int k = 1; k < bins - 1; ++k) {
    const LateralBounds b = a.Bounds((k + 0.5) * width);
    EXPECT_NEAR(hi[k], b.hi, 3e-3) << k;
    EXPECT_NEAR(lo[k], b.lo, 3e-3) << k;
    EXPECT_GT(b.lo, 0.0) << "the gap: " << k;
  }
  EXPECT_NEAR(a.Bounds(0.0).lo, 0.0, 1e-12);
  EXPECT_NEAR(a.Bounds(0.0).hi, a.LimitLateral(), 1e-12);
}

TEST(Allocation, RealisableDemandsRoundTripThroughThePlateForce) {
  const Allocator a(kSurface);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  int tried = 0;
  for (int i = 0; i < 3000; ++i) {
    const double u1 = (2 * uni(rng) - 1) * a.LimitU1();
    const LateralBounds b = a.Bounds(u1);
    const double l = b.lo + uni(rng) * (b.hi - b.lo);
    const double dir = 2 * kPi * uni(rng);
    const Eigen::Vector3d demand(u1, l * std::cos(dir), l * std::sin(dir));
    const Allocation al = a.Allocate(demand, AllocationMode::kThesis);
    EXPECT_FALSE(al.saturated || al.unrealisable);
    // evaluate (K-6) with the allocated normals: f2 − f1 over k is the demand
    const Eigen::Vector3d e_v = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d f1 = PlateForce(PlateNormal(al.sat1), e_v, 1.0, kSurface);
    const Eigen::Vector3d f2 = PlateForce(PlateNormal(al.sat2), e_v, 1.0, kSurface);
    ASSERT_LT((f2 - f1 - demand).norm(), 1e-9) << u1 << " " << l << " " << dir;
    ++tried;
  }
  EXPECT_EQ(tried, 3000);
}

TEST(Allocation, SmallerThetaSumOfTheTwoSolutions) {
  const Allocator a(kSurface);
  const double u1 = 0.3;
  const LateralBounds b = a.Bounds(u1);
  const Allocation al = a.Allocate({u1, 0.5 * (b.lo + b.hi), 0.0}, AllocationMode::kThesis);
  // brute force over θ2 on the curve: no pair with the same (ũ1, L) has a smaller θ1 + θ2
  const double target = 0.5 * (b.lo + b.hi);
  for (int i = 0; i <= 20000; ++i) {
    const double t2 = (kPi / 2) * i / 20000;
    const double p1 = PlateP(t2, kSurface) - u1;
    if (p1 < PlateP(kPi / 2, kSurface)) break;
    const double t1 = a.InverseP(p1);
    const double l = -(PlateG(t1, kSurface) + PlateG(t2, kSurface));
    if (std::abs(l - target) < 1e-4) {
      EXPECT_GE(t1 + t2, al.sat1.theta_rad + al.sat2.theta_rad - 1e-3);
    }
  }
}

TEST(Allocation, SaturationRules) {
  const Allocator a(kSurface);
  // along-track beyond the limit: the limit with no lateral force
  const Allocation over = a.Allocate({2.0, 0.1, 0.0}, AllocationMode::kThesis);
  EXPECT_TRUE(over.saturated);
  EXPECT_NEAR(over.u_tilde(0), a.LimitU1(), 1e-12);
  EXPECT_NEAR(over.u_tilde.tail<2>().norm(), 0.0, 1e-12);
  // lateral beyond the bound: ũ1 exact, the bound, the direction kept
  const LateralBounds b = a.Bounds(0.4);
  const Allocation wide = a.Allocate({0.4, 0.0, 5.0}, AllocationMode::kThesis);
  EXPECT_TRUE(wide.saturated);
  EXPECT_NEAR(wide.u_tilde(0), 0.4, 1e-9);
  EXPECT_NEAR(wide.u_tilde(2), b.hi, 1e-9);
  EXPECT_NEAR(wide.u_tilde(1), 0.0, 1e-12);
  // inside the gap: the thesis takes L_max, the nearest mode L_min
  const Allocation gap_thesis = a.Allocate({0.4, -1e-3, 0.0}, AllocationMode::kThesis);
  const Allocation gap_nearest = a.Allocate({0.4, -1e-3, 0.0}, AllocationMode::kNearest);
  EXPECT_TRUE(gap_thesis.unrealisable && gap_nearest.unrealisable);
  EXPECT_NEAR(gap_thesis.u_tilde(1), -b.hi, 1e-9);
  EXPECT_NEAR(gap_nearest.u_tilde(1), -b.lo, 1e-9);
  EXPECT_NEAR(gap_nearest.u_tilde(0), 0.4, 1e-9);
}

TEST(Allocation, CrossTrackIsTheNearestRuleWithoutTheRadialDemand) {
  const Allocator a(kSurface);
  for (const double u1 : {-1.2, -0.4, 0.0, 0.3, 0.9}) {
    for (const double u2 : {-0.3, -1e-3, 0.0, 2e-3, 0.05, 0.4}) {
      for (const double u3 : {-0.2, 0.0, 0.01, 0.3}) {
        const Allocation cross = a.Allocate({u1, u2, u3}, AllocationMode::kCrossTrack);
        const Allocation nearest = a.Allocate({u1, u2, 0.0}, AllocationMode::kNearest);
        EXPECT_EQ(cross.sat1.theta_rad, nearest.sat1.theta_rad) << u1 << " " << u2 << " " << u3;
        EXPECT_EQ(cross.sat2.theta_rad, nearest.sat2.theta_rad);
        // with no lateral demand nearest's φ2 is arbitrary (π/2, a radial lift); cross_track's is ±y
        if (u2 != 0.0) {
          EXPECT_EQ(cross.sat2.phi_rad, nearest.sat2.phi_rad);
        }
        EXPECT_EQ(cross.saturated, nearest.saturated);
        EXPECT_EQ(cross.unrealisable, nearest.unrealisable);
        // the lift stays across the track: no radial force, with or without a lateral demand
        EXPECT_LT(std::abs(cross.u_tilde(2)), 1e-15 * (1.0 + std::abs(cross.u_tilde(1))));
      }
    }
  }
}

TEST(Allocation, CrossTrackKeepsTheLastLiftsSideInsideTheGapOnly) {
  const Allocator a(kSurface);
  const double u1 = 0.4, l_min = a.Bounds(u1).lo;
  ASSERT_GT(l_min, 1e-3);
  for (const double last : {-0.05, 0.02}) {
    const double side = last > 0.0 ? 1.0 : -1.0;
    for (const double u2 : {-0.5 * l_min, -1e-6, 0.0, 1e-6, 0.5 * l_min, 0.99 * l_min}) {
      // inside the gap: ±L_min on the side of the last command, whatever the demand's sign
      const Allocation gap = a.Allocate({u1, u2, 0.01}, AllocationMode::kCrossTrack, last);
      EXPECT_TRUE(gap.unrealisable);
      EXPECT_NEAR(gap.u_tilde(1), side * l_min, 1e-9) << last << " " << u2;
      EXPECT_NEAR(gap.u_tilde(0), u1, 1e-9);
      EXPECT_LT(std::abs(gap.u_tilde(2)), 1e-15);
    }
    // outside it the demand is met, on its own side
    for (const double u2 : {-1.5 * l_min, 1.5 * l_min}) {
      const Allocation met = a.Allocate({u1, u2, 0.0}, AllocationMode::kCrossTrack, last);
      EXPECT_FALSE(met.unrealisable);
      EXPECT_NEAR(met.u_tilde(1), u2, 1e-9);
    }
  }
  // no last command (none yet, or a NaN): the demand's own sign, as the nearest rule
  for (const double none : {0.0, std::nan("")}) {
    EXPECT_NEAR(a.Allocate({u1, -1e-6, 0.0}, AllocationMode::kCrossTrack, none).u_tilde(1), -l_min, 1e-9);
    EXPECT_NEAR(a.Allocate({u1, 1e-6, 0.0}, AllocationMode::kCrossTrack, none).u_tilde(1), l_min, 1e-9);
  }
  // no lateral demand at all: still along ±y, on the last side (none: +ũ2), never radial
  for (const double last : {0.0, std::nan(""), 0.03, -0.03}) {
    const Allocation none = a.Allocate({u1, 0.0, 0.0}, AllocationMode::kCrossTrack, last);
    EXPECT_TRUE(none.unrealisable);
    EXPECT_NEAR(none.u_tilde(1), last < 0.0 ? -l_min : l_min, 1e-9) << last;
    EXPECT_LT(std::abs(none.u_tilde(2)), 1e-15) << last;
  }
  // the other rules ignore it
  EXPECT_NEAR(a.Allocate({u1, -1e-6, 0.0}, AllocationMode::kNearest, 0.05).u_tilde(1), -l_min, 1e-9);
}

// An independent reference for one ũ1 ≥ 0 curve: θ1 of θ2 by bisection in θ, the tops found by a
// dense scan and settled where a central difference of L changes sign.
struct ReferenceCurve {
  PlateSurface s;
  double u1, end;
  ReferenceCurve(const PlateSurface& surface, double u1_in) : s(surface), u1(u1_in) {
    end = Theta1(std::min(0.0, u1 + PlateP(kPi / 2, s)));  // θ1 reaches π/2
  }
  // the θ with p(θ) = value (p falls on [0, π/2])
  double Theta1(double value) const {
    double lo = 0.0, hi = kPi / 2;
    if (value >= 0.0) return 0.0;
    for (int i = 0; i < 64; ++i) {  // past the last bit of θ
      const double mid = 0.5 * (lo + hi);
      (PlateP(mid, s) > value ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
  double At(int j, int n) const { return j == n ? end : end * j / n; }
  double Lateral(double t2) const {
    const double t1 = t2 >= end ? kPi / 2 : Theta1(PlateP(t2, s) - u1);
    return -(PlateG(t1, s) + PlateG(t2, s));
  }
  // θ2 of the largest (sign = 1) or smallest (sign = −1) L on the curve
  double Top(double sign) const {
    const int n = 2000;
    int best = 0;
    for (int j = 1; j <= n; ++j) {
      if (sign * Lateral(At(j, n)) > sign * Lateral(At(best, n))) best = j;
    }
    if (best == 0 || best == n) return At(best, n);
    const double h = 1e-5;
    auto slope = [&](double t) { return sign * (Lateral(std::min(end, t + h)) - Lateral(std::max(0.0, t - h))); };
    double lo = At(best - 1, n), hi = At(best + 1, n);
    if (!(slope(lo) > 0.0 && slope(hi) < 0.0)) return At(best, n);
    for (int i = 0; i < 100; ++i) {
      const double mid = 0.5 * (lo + hi);
      (slope(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }
};

// θ2 of an allocation on the ũ1 ≥ 0 curve (the satellites swap for ũ1 < 0)
double CurveTheta2(const Allocation& a, double u1) { return u1 >= 0.0 ? a.sat2.theta_rad : a.sat1.theta_rad; }

// Surfaces whose curves have one top (ε = 0.1) and two (ε = 0.8), and a large η.
const PlateSurface kSurfaces[] = {{0.1, 0.1}, {0.8, 0.1}, {0.5, 2.0}};

TEST(Allocation, BoundsAndSaturatedAnglesAreTheCurveTopsToANanoradian) {
  for (const PlateSurface& s : kSurfaces) {
    const Allocator a(s);
    for (int i = 0; i <= 40; ++i) {
      const double u1 = a.LimitU1() * (i == 40 ? 0.999 : i / 40.0) * (i % 2 ? -1.0 : 1.0);
      const ReferenceCurve ref(s, std::abs(u1));
      const double t_hi = ref.Top(1.0), t_lo = ref.Top(-1.0);
      const LateralBounds b = a.Bounds(u1);
      EXPECT_NEAR(b.hi, ref.Lateral(t_hi), 1e-13) << s.epsilon << " " << s.eta << " " << u1;
      EXPECT_NEAR(b.lo, ref.Lateral(t_lo), 1e-13) << s.epsilon << " " << s.eta << " " << u1;
      // outside the region and inside the gap, in every direction: the top, with ũ1 exact
      for (const double dir : {0.3, 2.3, 4.3}) {
        const Eigen::Vector3d e(0.0, std::cos(dir), std::sin(dir));
        const Allocation wide = a.Allocate(Eigen::Vector3d(u1, 0, 0) + 1.5 * b.hi * e, AllocationMode::kThesis);
        ASSERT_TRUE(wide.saturated);
        EXPECT_NEAR(CurveTheta2(wide, u1), t_hi, 1e-9) << s.epsilon << " " << s.eta << " " << u1;
        EXPECT_NEAR(wide.u_tilde(0), u1, 1e-12);
        if (b.lo <= 1e-9) continue;  // no gap at ũ1 = 0
        for (const auto mode : {AllocationMode::kThesis, AllocationMode::kNearest}) {
          const Allocation gap = a.Allocate(Eigen::Vector3d(u1, 0, 0) + 0.5 * b.lo * e, mode);
          ASSERT_TRUE(gap.unrealisable);
          EXPECT_NEAR(CurveTheta2(gap, u1), mode == AllocationMode::kThesis ? t_hi : t_lo, 1e-9)
              << s.epsilon << " " << s.eta << " " << u1;
          EXPECT_NEAR(gap.u_tilde(0), u1, 1e-12);
        }
      }
    }
  }
}

TEST(Allocation, EveryDemandOfADenseGridInsideTheRegionIsMetExactly) {
  // the region's edges included: L = L_min and L = L_max exactly, and just inside them
  for (const PlateSurface& s : kSurfaces) {
    // within 1e-8 rad of face-on a plate angle is as fine as sin θ's last bit allows: cos θ moves
    // in steps of √(2·2⁻⁵³), and g with it by (η(1 − ε) + 2ε) times that
    const double face_on_step = (s.eta * (1 - s.epsilon) + 2 * s.epsilon) * std::sqrt(2 * 0x1p-53);
    const Allocator a(s);
    for (int i = 0; i <= 60; ++i) {
      const double u1 = a.LimitU1() * (-1.0 + 2.0 * i / 60) * (i == 60 || i == 0 ? 0.9999 : 1.0);
      const LateralBounds b = a.Bounds(u1);
      for (int j = -1; j <= 41; ++j) {
        // (the bounds themselves by a few ulps inside, so that rounding in |ũ2, ũ3| keeps them in)
        const double l = j < 0    ? b.lo + 1e-9
                         : j > 40 ? b.hi - 1e-9
                                  : std::clamp(b.lo + (b.hi - b.lo) * j / 40, b.lo * (1 + 1e-15), b.hi * (1 - 1e-15));
        const double dir = 0.7 * j;
        const Eigen::Vector3d demand(u1, l * std::cos(dir), l * std::sin(dir));
        const Allocation al = a.Allocate(demand, AllocationMode::kThesis);
        ASSERT_FALSE(al.saturated || al.unrealisable) << s.epsilon << " " << u1 << " " << j;
        const bool face_on = std::max(al.sat1.theta_rad, al.sat2.theta_rad) > kPi / 2 - 1e-6;
        ASSERT_LT(std::abs(al.u_tilde(0) - u1), 1e-12);
        ASSERT_LT((al.u_tilde - demand).norm(), 1e-12 + (face_on ? face_on_step : 0.0))
            << s.epsilon << " " << s.eta << " " << u1 << " " << j;
      }
    }
  }
}

TEST(Allocation, AllocatorsBuiltOnManyThreadsForManySurfacesAllocateAlike) {
  // the tables are shared between allocators of one surface, and the process keeps only a few
  // surfaces': 24 surfaces (pairs of them sharing ε), built again and again on four threads, must
  // each place demands around their own bounds as the exact method does (wrong tables would not)
  std::vector<PlateSurface> surfaces;
  for (int i = 0; i < 24; ++i) surfaces.push_back({0.05 + 0.07 * (i / 2), 0.1 + 0.5 * (i % 2)});
  std::atomic<int> mismatches{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int k = 0; k < 12; ++k) {
        const Allocator a(surfaces[static_cast<size_t>((k * 7 + t * 5) % 24)]);
        for (int i = 1; i < 10; ++i) {
          const double u1 = a.LimitU1() * i / 10;
          const LateralBounds b = a.Bounds(u1);
          for (const double l : {0.5 * b.lo, 0.999 * b.lo, 1.001 * b.lo, 0.5 * (b.lo + b.hi), 0.999 * b.hi, 1.001 * b.hi}) {
            const Eigen::Vector3d demand(u1, 0.6 * l, -0.8 * l);
            const Allocation fast = a.Allocate(demand, AllocationMode::kNearest);
            const Allocation exact = a.AllocateExact(demand, AllocationMode::kNearest);
            if (fast.saturated != exact.saturated || fast.unrealisable != exact.unrealisable ||
                std::abs(fast.sat1.theta_rad - exact.sat1.theta_rad) > 1e-9 ||
                std::abs(fast.sat2.theta_rad - exact.sat2.theta_rad) > 1e-9) {
              ++mismatches;
            }
          }
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches.load(), 0);
}

TEST(Allocation, TheInverseOfPIsExactToTheLastBits) {
  // against bisection in s = sin θ to the last bit, over the whole range, for surfaces where p is
  // steep, flat at face-on (ε = 1 at s = 0) and in between
  for (const PlateSurface& s : {kSurfaces[0], kSurfaces[1], kSurfaces[2], PlateSurface{1.0, 0.0}, PlateSurface{0.999, 0.0}}) {
    const Allocator a(s);
    const double p_end = PlateP(kPi / 2, s);
    double worst = 0.0;
    for (int i = 0; i <= 20000; ++i) {
      const double value = p_end * i / 20000;
      double lo = 0.0, hi = 1.0;
      for (int k = 0; k < 80; ++k) {
        const double mid = 0.5 * (lo + hi);
        const double p = ((-2 * s.epsilon * mid + s.eta * (s.epsilon - 1)) * mid + (s.epsilon - 1)) * mid;
        (p > value ? lo : hi) = mid;
      }
      worst = std::max(worst, std::abs(std::sin(a.InverseP(value)) - 0.5 * (lo + hi)));
    }
    EXPECT_LT(worst, 4e-16) << s.epsilon << " " << s.eta;
  }
}

// Issue 21's check of the fast path: a dense grid of demands, inside the region, beyond it and in
// the gap, near its edges (a bound ± 1e-12 to ± 1e-3 of the largest lateral), in several directions,
// under every rule. The fast path must give the exact method's flags, and its angles to 1e-9 rad;
// and it must decide most demands itself, or it is not a fast path.
TEST(Allocation, TheFastPathGivesTheExactMethodsAnglesOnADenseGrid) {
  for (const PlateSurface& s : kSurfaces) {
    const Allocator a(s);
    double worst = 0.0;
    long demands = 0, exact = 0;
    for (int i = 0; i <= 400; ++i) {
      const double u1 = a.LimitU1() * (-1.02 + 2.04 * i / 400);
      const LateralBounds b = a.Bounds(std::min(std::abs(u1), a.LimitU1()));
      std::vector<double> laterals;
      for (int j = 0; j <= 60; ++j) laterals.push_back(1.1 * a.LimitLateral() * j / 60);
      for (const double bound : {b.lo, b.hi}) {
        for (const double d : {1e-12, 1e-9, 1e-6, 1e-3}) {
          laterals.push_back(bound + d * a.LimitLateral());
          laterals.push_back(std::max(0.0, bound - d * a.LimitLateral()));
        }
      }
      for (size_t j = 0; j < laterals.size(); ++j) {
        const double dir = 0.37 * static_cast<double>(i + 3 * j);
        const Eigen::Vector3d demand(u1, laterals[j] * std::cos(dir), laterals[j] * std::sin(dir));
        for (const auto mode : {AllocationMode::kThesis, AllocationMode::kNearest, AllocationMode::kCrossTrack}) {
          const double last = j % 3 == 0 ? 0.0 : j % 3 == 1 ? 0.02 : -0.02;
          const Allocation fast = a.Allocate(demand, mode, last);
          const Allocation ref = a.AllocateExact(demand, mode, last);
          if (j <= 60) {  // the share over the even part of the grid (near a bound it must be exact)
            ++demands;
            exact += fast.settled_exactly ? 1 : 0;
          }
          ASSERT_FALSE(ref.settled_exactly);
          ASSERT_EQ(fast.saturated, ref.saturated) << s.epsilon << " " << s.eta << " " << u1 << " " << laterals[j];
          ASSERT_EQ(fast.unrealisable, ref.unrealisable) << s.epsilon << " " << s.eta << " " << u1 << " " << laterals[j];
          for (const auto& [x, y] : {std::pair{fast.sat1.theta_rad, ref.sat1.theta_rad}, {fast.sat2.theta_rad, ref.sat2.theta_rad},
                                     {fast.sat1.phi_rad, ref.sat1.phi_rad}, {fast.sat2.phi_rad, ref.sat2.phi_rad}}) {
            worst = std::max(worst, std::abs(x - y));
            ASSERT_LE(std::abs(x - y), 1e-9) << s.epsilon << " " << s.eta << " " << u1 << " " << laterals[j];
          }
        }
      }
    }
    const double share = static_cast<double>(exact) / static_cast<double>(demands);
    std::cout << "(ε, η) = (" << s.epsilon << ", " << s.eta << "): largest angle change " << worst
              << " rad; of the " << demands << " evenly spread demands, " << 100 * share << " % settled by the exact method\n";
    EXPECT_LT(share, 0.1);
  }
}

}  // namespace
}  // namespace aeroform
