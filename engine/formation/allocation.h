#pragma once
// Attitude allocation (models.md §5.1, K-46, K-47): from a demanded ũ = (f2 − f1)/k to the plate
// angles θ1, θ2 and φ2 (φ1 = φ2 + π), and the exact admissible region of ũ.
//
// ũ1 = p(θ2) − p(θ1) and the lateral magnitude L = |g(θ1) + g(θ2)| along (ũ2, ũ3), with
// φ2 = atan2(−ũ3, −ũ2) since g ≤ 0. For a given ũ1 the pairs (θ1, θ2) form a curve; L on it spans
// [L_min(ũ1), L_max(ũ1)], and L_min > 0 for 0 < |ũ1| < max|p|: small lateral demands cannot be
// met exactly (the gap).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/core/plate.h"

namespace aeroform {

/// What to do with a lateral demand inside the gap (below L_min).
enum class AllocationMode {
  kThesis,   // [K]: the largest L on the ũ1 curve, direction kept (K-47)
  kNearest,  // the achievable L nearest to the demand (L_min)
};

/// One allocation: the angles, and how the demand was met.
struct Allocation {
  PlateAngles sat1, sat2;
  Eigen::Vector3d u_tilde = Eigen::Vector3d::Zero();  // what these angles give, (f2 − f1)/k
  bool saturated = false;     // demand outside the outer bound (|ũ1| > max|p| or L > L_max)
  bool unrealisable = false;  // demand inside the gap (L < L_min)
};

/// The admissible lateral range for one ũ1.
struct LateralBounds {
  double lo = 0.0, hi = 0.0;
};

/// The allocation for one plate surface (both satellites alike).
class Allocator {
 public:
  explicit Allocator(const PlateSurface& surface);

  /// max|p| = |p(π/2)|: the along-track limit of ũ1.
  double LimitU1() const { return limit_u1_; }
  /// The largest lateral magnitude, at ũ1 = 0 (both plates at the θ of max|g|).
  double LimitLateral() const { return limit_lateral_; }

  /// [L_min, L_max] of the lateral magnitude for ũ1 (|ũ1| ≤ LimitU1()), exact to ~1e-12.
  LateralBounds Bounds(double u1) const;

  /// Angles for the demand ũ under the saturation rules.
  Allocation Allocate(const Eigen::Vector3d& u_tilde, AllocationMode mode) const;

  /// The θ with p(θ) = value, for value in [p(π/2), 0].
  double InverseP(double value) const;

 private:
  // On the curve of ũ1 ≥ 0: θ1 of θ2, the curve's end θ2max, and L there.
  double Theta1(double u1, double theta2) const { return InverseP(PlateP(theta2, s_) - u1); }
  double Theta2Max(double u1) const;
  double Lateral(double u1, double theta2) const;
  // L at evenly spaced θ2 over the curve [0, end] of ũ1 ≥ 0; the bounds refine its extrema
  struct CurveSamples {
    double end = 0.0;
    std::vector<double> lateral;
  };
  CurveSamples SampleCurve(double u1) const;
  LateralBounds BoundsOf(double u1, const CurveSamples& curve) const;

  PlateSurface s_;
  double limit_u1_ = 0.0;
  double limit_lateral_ = 0.0;
};

/// The admissible region tabulated over ũ1 ∈ [−max|p|, max|p|] (symmetric in ũ1).
struct RegionTable {
  std::vector<double> u1, lateral_min, lateral_max;
};
RegionTable TabulateRegion(const Allocator& allocator, int points = 401);

/// admissible_region.csv: u1, lateral_min, lateral_max (ũ units).
std::string RegionCsv(const RegionTable& table);

}  // namespace aeroform
