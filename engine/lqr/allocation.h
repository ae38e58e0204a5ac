#pragma once
// Attitude allocation (docs/models.md §5.1, K-46, K-47): from a demanded ũ = (f2 − f1)/k to the
// plate angles θ1, θ2 and φ2 (φ1 = φ2 + π), and the exact admissible region of ũ.
//
// ũ1 = p(θ2) − p(θ1) and the lateral magnitude L = |g(θ1) + g(θ2)| along (ũ2, ũ3), with
// φ2 = atan2(−ũ3, −ũ2) since g ≤ 0. For a given ũ1 the pairs (θ1, θ2) form a curve; L on it spans
// [L_min(ũ1), L_max(ũ1)], and L_min > 0 for 0 < |ũ1| < max|p|: small lateral demands cannot be
// met exactly (the gap).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/plate.h"

namespace aeroform {

/// What to do with a lateral demand inside the gap (below L_min).
enum class AllocationMode {
  kThesis,   // [K]: the largest L on the ũ1 curve, direction kept (K-47)
  kNearest,  // the achievable L nearest to the demand (L_min)
  kCrossTrack,  // kNearest with the radial demand ũ3 dropped: the lift along ±y, flipped through edge-on;
                // inside the gap the lift keeps the side it was last commanded to
};

/// The scene's names of the modes (controller.lqr.allocation, whose "auto" resolves to one of them).
inline constexpr std::pair<std::string_view, AllocationMode> kAllocationModeNames[] = {
    {"thesis", AllocationMode::kThesis}, {"nearest", AllocationMode::kNearest},
    {"cross_track", AllocationMode::kCrossTrack}};

inline std::string_view AllocationModeName(AllocationMode mode) {
  for (const auto& [name, m] : kAllocationModeNames) {
    if (m == mode) return name;
  }
  return {};
}

/// One allocation: the angles, and how the demand was met.
struct Allocation {
  PlateAngles sat1, sat2;
  Eigen::Vector3d u_tilde = Eigen::Vector3d::Zero();  // what these angles give, (f2 − f1)/k
  bool saturated = false;     // demand outside the outer bound (|ũ1| > max|p| or L > L_max)
  bool unrealisable = false;  // demand inside the gap (L < L_min)
  bool settled_exactly = false;  // the tables could not place the demand: the exact method's answer
};

/// The admissible lateral range for one ũ1.
struct LateralBounds {
  double lo = 0.0, hi = 0.0;
};

/// The outer limits of the region, cheap to compute (no tables).
struct AllocationLimits {
  double u1 = 0.0;       // max|p| = |p(π/2)|: the along-track limit of ũ1
  double lateral = 0.0;  // the largest lateral magnitude, at ũ1 = 0
};
AllocationLimits LimitsOf(const PlateSurface& surface);

/// The allocation for one plate surface (both satellites alike).
///
/// Construction tabulates the ũ1 curves (a few milliseconds, once per surface in a process):
/// sampled L along each curve, and each curve's shape (its ends and extrema, exact). Allocate places the demand against the
/// shape interpolated between two tabulated curves, and settles the one angle it needs by Newton's
/// method with analytic derivatives (docs/performance.md, "The LQR allocation"). A demand the
/// tables cannot place for certain (near a bound, or where the shape changes between two curves)
/// goes to AllocateExact: the tables choose where to look, never the answer.
class Allocator {
 public:
  explicit Allocator(const PlateSurface& surface);

  double LimitU1() const { return limits_.u1; }
  double LimitLateral() const { return limits_.lateral; }

  /// [L_min, L_max] of the lateral magnitude for ũ1 (|ũ1| ≤ LimitU1()), exact to ~1e-14.
  LateralBounds Bounds(double u1) const;

  /// Angles for the demand ũ under the saturation rules. `last_u2` is the cross-track ũ2 of the
  /// last command (0 or NaN: none), which kCrossTrack keeps the side of inside the gap.
  Allocation Allocate(const Eigen::Vector3d& u_tilde, AllocationMode mode, double last_u2 = 0.0) const;

  /// The same by the exact method alone: every extremum and crossing of the sampled curve settled
  /// by bracketing root finders (the reference the fast path is tested against).
  Allocation AllocateExact(const Eigen::Vector3d& u_tilde, AllocationMode mode, double last_u2 = 0.0) const;

  /// The θ with p(θ) = value, for value in [p(π/2), 0].
  double InverseP(double value) const;

 private:
  struct Tables;
  struct Curve;
  struct SampledCurve;
  struct Shape;
  struct Extremum {
    double theta2 = 0.0, lateral = 0.0;
  };
  struct OnCurve {  // an allocation on the ũ1 ≥ 0 curve, before the satellites swap for ũ1 < 0
    double theta1 = 0.0, theta2 = 0.0;
    bool saturated = false, unrealisable = false, found = false;
  };
  struct Derivatives {  // L and its first two derivatives in θ2 along a curve
    double lateral, slope, curvature;
  };
  void BuildTables();
  double InverseS(double p_value) const;  // sin θ of InverseP, without the asin
  double Theta2Max(double u1) const;
  SampledCurve CurveOf(double u1) const;
  Shape ShapeOf(double u1) const;
  double MarginOf(int row) const;
  OnCurve Place(double u1, double lateral, AllocationMode mode) const;  // the fast path
  OnCurve PlaceExactly(double u1, double lateral, AllocationMode mode) const;
  Allocation Solve(const Eigen::Vector3d& u_demand, AllocationMode mode, double last_u2, bool fast) const;
  std::pair<int, double> RowAt(double vartheta) const;  // the tabulated curves around ϑ, and the weight
  double GuessIn(int row, double w, const Curve& c, double t0, double l0, double t1, double l1, double lateral) const;
  double RowU1(double row) const;                  // ũ1 of a (fractional) row
  Derivatives DerivativesAt(const Curve& c, double theta2) const;
  double Stationary(const Curve& c, double guess, double sign) const;
  double Crossing(const Curve& c, double guess, double lo, double hi, double direction, double lateral) const;
  struct CurvePoint {
    double s1, c1, s2, c2;  // sin and cos of θ1 and θ2
  };
  CurvePoint PointOf(const Curve& c, double theta2) const;  // θ1 of θ2 on the curve
  double Lateral(const Curve& c, double theta2) const;
  Extremum Refine(const SampledCurve& c, int sample, double sign) const;
  LateralBounds BoundsOf(const SampledCurve& c, Extremum* lowest, Extremum* highest) const;
  double Theta1Of(const Curve& c, double theta2) const;

  PlateSurface s_;
  AllocationLimits limits_;
  std::shared_ptr<const Tables> tables_;  // shared by copies: read-only after construction
};

/// The admissible region tabulated over ũ1 ∈ [−max|p|, max|p|] (symmetric in ũ1).
struct RegionTable {
  std::vector<double> u1, lateral_min, lateral_max;
};
RegionTable TabulateRegion(const Allocator& allocator, int points = 401);

/// admissible_region.csv: u1, lateral_min, lateral_max (ũ units).
std::string RegionCsv(const RegionTable& table);

}  // namespace aeroform
