#include "engine/formation/allocation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "engine/core/number_text.h"
#include "engine/core/search.h"
#include "engine/core/units.h"

namespace aeroform {
namespace {

constexpr int kSamples = 96;  // coarse samples of a curve before refining

}  // namespace

Allocator::Allocator(const PlateSurface& surface) : s_(surface) {
  limit_u1_ = std::abs(PlateP(kPi / 2.0, s_));
  const double theta = GoldenMax([&](double t) { return -PlateG(t, s_); }, 0.0, kPi / 2.0);
  limit_lateral_ = -2.0 * PlateG(theta, s_);
}

double Allocator::InverseP(double value) const {
  // p as a function of s = sin θ is the cubic −2ε s³ + η(ε−1) s² + (ε−1) s, falling and concave on
  // [0, 1]: Newton from s = 0 overshoots once, then descends monotonically onto the root
  if (value >= 0.0) return 0.0;
  if (value <= PlateP(kPi / 2.0, s_)) return kPi / 2.0;
  const double e = s_.epsilon, h = s_.eta;
  double x = 0.0;
  for (int i = 0; i < 50; ++i) {
    const double f = ((-2.0 * e * x + h * (e - 1.0)) * x + (e - 1.0)) * x - value;
    const double df = (-6.0 * e * x + 2.0 * h * (e - 1.0)) * x + (e - 1.0);
    const double next = std::clamp(x - f / df, 0.0, 1.0);
    if (std::abs(next - x) <= 1e-16) {
      x = next;
      break;
    }
    x = next;
  }
  return std::asin(x);
}

double Allocator::Theta2Max(double u1) const {
  // θ1 reaches π/2 where p(θ2) = u1 + p(π/2)
  return InverseP(std::min(0.0, u1 + PlateP(kPi / 2.0, s_)));
}

double Allocator::Lateral(double u1, double theta2) const {
  return -(PlateG(Theta1(u1, theta2), s_) + PlateG(theta2, s_));
}

Allocator::CurveSamples Allocator::SampleCurve(double u1) const {
  CurveSamples c;
  c.end = Theta2Max(u1);
  c.lateral.resize(kSamples + 1);
  for (int i = 0; i <= kSamples; ++i) c.lateral[static_cast<size_t>(i)] = Lateral(u1, c.end * i / kSamples);
  return c;
}

LateralBounds Allocator::BoundsOf(double u1, const CurveSamples& c) const {
  const double end = c.end;
  LateralBounds b{std::numeric_limits<double>::infinity(), 0.0};
  int i_lo = 0, i_hi = 0;
  for (int i = 0; i <= kSamples; ++i) {
    const double l = c.lateral[static_cast<size_t>(i)];
    if (l < b.lo) b.lo = l, i_lo = i;
    if (l > b.hi) b.hi = l, i_hi = i;
  }
  // refine each extremum between its neighbouring samples
  auto window = [&](int i) {
    return std::pair{end * std::max(0, i - 1) / kSamples, end * std::min(kSamples, i + 1) / kSamples};
  };
  const auto [a_hi, b_hi] = window(i_hi);
  b.hi = std::max(b.hi, Lateral(u1, GoldenMax([&](double t) { return Lateral(u1, t); }, a_hi, b_hi)));
  const auto [a_lo, b_lo] = window(i_lo);
  b.lo = std::min(b.lo, Lateral(u1, GoldenMax([&](double t) { return -Lateral(u1, t); }, a_lo, b_lo)));
  return b;
}

LateralBounds Allocator::Bounds(double u1_signed) const {
  const double u1 = std::min(std::abs(u1_signed), limit_u1_);
  return BoundsOf(u1, SampleCurve(u1));
}

Allocation Allocator::Allocate(const Eigen::Vector3d& u, AllocationMode mode) const {
  Allocation out;
  const double lateral = std::hypot(u(1), u(2));
  double phi2 = lateral > 0.0 ? std::atan2(-u(2), -u(1)) : kPi / 2.0;
  if (phi2 < 0.0) phi2 += 2.0 * kPi;
  const double u1 = std::abs(u(0));
  double theta1 = 0.0, theta2 = 0.0;  // for ũ1 ≥ 0; swapped below for ũ1 < 0
  if (u1 > limit_u1_) {
    // out of range along-track: the limit, no lateral force
    out.saturated = true;
    theta1 = kPi / 2.0;
    theta2 = 0.0;
  } else {
    // one sampling of the ũ1 curve serves the bounds and the search for the target
    const CurveSamples curve = SampleCurve(u1);
    const LateralBounds b = BoundsOf(u1, curve);
    double target = lateral;
    if (lateral > b.hi) {
      out.saturated = true;
      target = b.hi;
    } else if (lateral < b.lo) {
      out.unrealisable = true;
      target = mode == AllocationMode::kThesis ? b.hi : b.lo;
    }
    // every θ2 on the curve with L(θ2) = target; of those the smallest θ1 + θ2
    const double end = curve.end;
    double best_sum = std::numeric_limits<double>::infinity();
    auto consider = [&](double t2) {
      const double t1 = Theta1(u1, t2);
      if (t1 + t2 < best_sum) best_sum = t1 + t2, theta1 = t1, theta2 = t2;
    };
    double best_gap = std::numeric_limits<double>::infinity(), nearest = 0.0;
    double prev_t = 0.0, prev_f = curve.lateral[0] - target;
    for (int i = 0; i <= kSamples; ++i) {
      const double t = end * i / kSamples;
      const double f = curve.lateral[static_cast<size_t>(i)] - target;
      if (std::abs(f) < best_gap) best_gap = std::abs(f), nearest = t;
      if (f == 0.0) {
        consider(t);
      } else if (i > 0 && (f < 0.0) != (prev_f < 0.0) && prev_f != 0.0) {
        consider(Bisect([&](double tt) { return Lateral(u1, tt) - target; }, prev_t, t, 60, 0.0));
      }
      prev_t = t, prev_f = f;
    }
    if (!std::isfinite(best_sum)) {
      // the target is an extremum the samples straddle without a sign change: its refined argmax
      const double lo = std::max(0.0, nearest - end / kSamples), hi = std::min(end, nearest + end / kSamples);
      consider(GoldenMax([&](double t) { return -std::abs(Lateral(u1, t) - target); }, lo, hi));
    }
  }
  if (u(0) < 0.0) std::swap(theta1, theta2);
  out.sat1 = {theta1, std::fmod(phi2 + kPi, 2.0 * kPi)};
  out.sat2 = {theta2, phi2};
  const double g = PlateG(theta1, s_) + PlateG(theta2, s_);
  out.u_tilde = {PlateP(theta2, s_) - PlateP(theta1, s_), g * std::cos(phi2), g * std::sin(phi2)};
  return out;
}

RegionTable TabulateRegion(const Allocator& a, int points) {
  RegionTable t;
  for (int i = 0; i < points; ++i) {
    const double u1 = a.LimitU1() * (2.0 * i / (points - 1) - 1.0);
    const LateralBounds b = a.Bounds(u1);
    t.u1.push_back(u1);
    t.lateral_min.push_back(b.lo);
    t.lateral_max.push_back(b.hi);
  }
  return t;
}

std::string RegionCsv(const RegionTable& t) {
  std::string csv = "u1,lateral_min,lateral_max\n";
  for (size_t i = 0; i < t.u1.size(); ++i) {
    csv += FormatNumber(t.u1[i]) + "," + FormatNumber(t.lateral_min[i]) + "," + FormatNumber(t.lateral_max[i]) + "\n";
  }
  return csv;
}

}  // namespace aeroform
