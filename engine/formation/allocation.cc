#include "engine/formation/allocation.h"

#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/core/number_text.h"
#include "engine/core/search.h"
#include "engine/core/units.h"

namespace aeroform {
namespace {

constexpr int kSamples = 96;         // samples of θ2 along one ũ1 curve
constexpr int kRows = 129;           // tabulated curves, evenly in ϑ = θ1 at θ2 = 0 (see CurveOf)
constexpr int kInverseKnots = 257;   // sin θ of p, evenly over p ∈ [p(π/2), 0]

// p, dp/ds and g of (K-37, K-38) in s = sin θ, c = cos θ: the cubic of p needs no trigonometry
struct Surface {
  double e, h, a;  // ε, η, η(1 − ε)
  explicit Surface(const PlateSurface& s) : e(s.epsilon), h(s.eta), a(s.eta * (1.0 - s.epsilon)) {}
  double P(double s) const { return ((-2.0 * e * s + h * (e - 1.0)) * s + (e - 1.0)) * s; }
  double DpDs(double s) const { return (-6.0 * e * s + 2.0 * h * (e - 1.0)) * s + (e - 1.0); }
  double G(double s, double c) const { return -c * s * (a + 2.0 * e * s); }
  double DgDtheta(double s, double c) const { return s * s * (a + 2.0 * e * s) - c * c * (a + 4.0 * e * s); }
};

// The root of f in [lo, hi] (f(lo), f(hi) of opposite signs, or one of them zero), to two ulps: near
// a curve's end L is steep, and θ2 there is small.
template <class F>
double RootIn(F&& f, double lo, double f_lo, double hi, double f_hi) {
  if (f_lo == 0.0) return lo;
  if (f_hi == 0.0) return hi;
  std::uintmax_t iterations = 100;
  const auto [a, b] = boost::math::tools::toms748_solve(
      f, lo, hi, f_lo, f_hi,
      [](double x, double y) { return std::abs(y - x) <= 4.5e-16 * std::max(std::abs(x), std::abs(y)) + 1e-300; },
      iterations);
  return 0.5 * (a + b);
}

}  // namespace

struct Allocator::Tables {
  double p_end = 0.0;                                  // p(π/2)
  std::array<double, kInverseKnots> s_of_p{};         // at p = p_end·i/(kInverseKnots − 1)
  std::vector<std::array<double, kSamples + 1>> rows;  // L at θ2 = end·j/kSamples, for each row's ũ1
};

// One ũ1 ≥ 0 curve, θ2 ∈ [0, end]; `samples` locate its features, exact evaluations settle them.
struct Allocator::Curve {
  double u1 = 0.0, end = 0.0;
  std::array<double, kSamples + 1> samples{};
  double At(int j) const { return j == kSamples ? end : end * j / kSamples; }  // the end exactly
};

AllocationLimits LimitsOf(const PlateSurface& surface) {
  AllocationLimits l;
  l.u1 = std::abs(PlateP(kPi / 2.0, surface));
  const double theta = GoldenMax([&](double t) { return -PlateG(t, surface); }, 0.0, kPi / 2.0);
  l.lateral = -2.0 * PlateG(theta, surface);
  return l;
}

Allocator::Allocator(const PlateSurface& surface) : s_(surface), limits_(LimitsOf(surface)) {
  auto tables = std::make_shared<Tables>();
  const Surface f(s_);
  tables->p_end = f.P(1.0);
  for (int i = 0; i < kInverseKnots; ++i) {
    const double target = tables->p_end * i / (kInverseKnots - 1);
    tables->s_of_p[static_cast<size_t>(i)] = Bisect([&](double s) { return f.P(s) - target; }, 0.0, 1.0, 200, 0.0);
  }
  tables_ = tables;  // InverseS starts from it below
  tables->rows.resize(kRows);
  for (int r = 0; r < kRows; ++r) {
    Curve c;
    c.u1 = r == kRows - 1 ? limits_.u1 : -f.P(std::sin(kPi / 2.0 * r / (kRows - 1)));
    c.end = Theta2Max(c.u1);
    for (int j = 0; j <= kSamples; ++j) tables->rows[static_cast<size_t>(r)][static_cast<size_t>(j)] = Lateral(c, c.At(j));
  }
}

double Allocator::InverseS(double value) const {
  // p falls monotonically in s on [0, 1]: Newton from the tabulated inverse settles in two or
  // three steps; where the cubic is flat (ε = 1 at s = 0) bisection takes over
  const Surface f(s_);
  const double p_end = tables_->p_end;
  if (value >= 0.0) return 0.0;
  if (value <= p_end) return 1.0;
  const double x_knot = value / p_end * (kInverseKnots - 1);
  const int i = std::min(static_cast<int>(x_knot), kInverseKnots - 2);
  const double w = x_knot - i;
  double x = (1.0 - w) * tables_->s_of_p[static_cast<size_t>(i)] + w * tables_->s_of_p[static_cast<size_t>(i + 1)];
  for (int k = 0; k < 12; ++k) {
    const double df = f.DpDs(x);
    if (!(df < -1e-9)) break;
    const double next = std::clamp(x - (f.P(x) - value) / df, 0.0, 1.0);
    const bool settled = std::abs(next - x) <= 1e-15;
    x = next;
    if (settled) return x;
  }
  return Bisect([&](double s) { return f.P(s) - value; }, 0.0, 1.0, 200, 0.0);
}

double Allocator::InverseP(double value) const { return std::asin(InverseS(value)); }

double Allocator::Theta2Max(double u1) const {
  // θ1 reaches π/2 where p(θ2) = u1 + p(π/2)
  return InverseP(std::min(0.0, u1 + PlateP(kPi / 2.0, s_)));
}

// At the curve's end θ1 = π/2 by definition. Near it cos θ1 = √(1 − s1²) turns an ulp of s1 into
// 1e-8, so the end is taken as it is rather than through p's inverse.
double Allocator::Theta1Of(const Curve& c, double theta2) const {
  return theta2 >= c.end ? kPi / 2.0 : InverseP(PlateP(theta2, s_) - c.u1);
}

Allocator::CurvePoint Allocator::PointOf(const Curve& c, double theta2) const {
  CurvePoint q{0.0, 0.0, std::sin(theta2), std::cos(theta2)};
  if (theta2 >= c.end) {
    q.s1 = 1.0;  // the end, as Theta1Of takes it
  } else {
    q.s1 = InverseS(Surface(s_).P(q.s2) - c.u1);
    q.c1 = std::sqrt(std::max(0.0, 1.0 - q.s1 * q.s1));
  }
  return q;
}

double Allocator::Lateral(const Curve& c, double theta2) const {
  const Surface f(s_);
  const CurvePoint q = PointOf(c, theta2);
  return -(f.G(q.s1, q.c1) + f.G(q.s2, q.c2));
}

double Allocator::LateralSlope(const Curve& c, double theta2) const {
  // p(θ1) = p(θ2) − ũ1 gives dθ1/dθ2 = p'(θ2)/p'(θ1), with p'(θ) = cos θ · dp/ds
  const Surface f(s_);
  const auto [s1, c1, s2, c2] = PointOf(c, theta2);
  const double dp1 = c1 * f.DpDs(s1), dp2 = c2 * f.DpDs(s2);
  // at the curve's end θ1 = π/2 and the slope is unbounded: L falls steeply into the end
  const double dtheta1 = std::abs(dp1) > 1e-150 ? dp2 / dp1 : 1e150;
  return std::clamp(-(f.DgDtheta(s1, c1) * dtheta1 + f.DgDtheta(s2, c2)), -1e150, 1e150);
}

Allocator::Curve Allocator::CurveOf(double u1) const {
  // rows are even in ϑ = θ1 at θ2 = 0, not in ũ1: near max|p| a curve's L falls like √(max|p| − ũ1)
  // but linearly in ϑ, so that interpolating between rows stays close there too
  Curve c;
  c.u1 = u1;
  c.end = Theta2Max(u1);
  const double x = InverseP(-u1) / (kPi / 2.0) * (kRows - 1);
  const int r = std::clamp(static_cast<int>(x), 0, kRows - 2);
  const double w = x - r;
  const auto& a = tables_->rows[static_cast<size_t>(r)];
  const auto& b = tables_->rows[static_cast<size_t>(r + 1)];
  for (size_t j = 0; j < c.samples.size(); ++j) c.samples[j] = (1.0 - w) * a[j] + w * b[j];
  return c;
}

Allocator::Extremum Allocator::Refine(const Curve& c, int j, double sign) const {
  // climb sign·L from sample j with exact slopes until the slope changes sign in a window of two
  // sample intervals, then settle the stationary point
  auto slope = [&](double t) { return sign * LateralSlope(c, t); };
  int lo = std::max(0, j - 1), hi = std::min(kSamples, j + 1);
  double g_lo = slope(c.At(lo)), g_hi = slope(c.At(hi));
  for (int step = 0; step <= kSamples; ++step) {
    if (g_lo > 0.0 && g_hi < 0.0) {
      const double t = RootIn(slope, c.At(lo), g_lo, c.At(hi), g_hi);
      return {t, Lateral(c, t)};
    }
    if (g_lo <= 0.0 && g_hi <= 0.0 && lo > 0) {  // falling: the top is to the left
      hi = lo, g_hi = g_lo, lo = lo - 1, g_lo = slope(c.At(lo));
    } else if (g_lo >= 0.0 && g_hi >= 0.0 && hi < kSamples) {  // rising: to the right
      lo = hi, g_lo = g_hi, hi = hi + 1, g_hi = slope(c.At(hi));
    } else {
      break;  // at an end of the curve, or in a valley: the better window end
    }
  }
  const double l_lo = Lateral(c, c.At(lo)), l_hi = Lateral(c, c.At(hi));
  return sign * l_lo >= sign * l_hi ? Extremum{c.At(lo), l_lo} : Extremum{c.At(hi), l_hi};
}

LateralBounds Allocator::BoundsOf(const Curve& c, Extremum* lowest, Extremum* highest) const {
  if (c.end <= 0.0) {  // ũ1 = max|p|: the curve is the one point θ2 = 0, θ1 = π/2
    const Extremum only{0.0, Lateral(c, 0.0)};
    if (lowest) *lowest = only;
    if (highest) *highest = only;
    return {only.lateral, only.lateral};
  }
  // every sampled local extremum within a margin of the sampled best is settled, so that the
  // interpolation error of the samples cannot pick the lower of two nearly equal tops
  const double span = *std::max_element(c.samples.begin(), c.samples.end()) -
                      *std::min_element(c.samples.begin(), c.samples.end());
  const double margin = 1e-3 * span + 1e-12;
  auto best = [&](double sign) {
    double top = -std::numeric_limits<double>::infinity();
    for (const double l : c.samples) top = std::max(top, sign * l);
    Extremum e{0.0, sign > 0.0 ? 0.0 : std::numeric_limits<double>::infinity()};
    bool found = false;
    for (int j = 0; j <= kSamples; ++j) {
      const double v = sign * c.samples[static_cast<size_t>(j)];
      // (a flat run of samples counts once, at its right end)
      const bool local = (j == 0 || v >= sign * c.samples[static_cast<size_t>(j - 1)]) &&
                         (j == kSamples || v > sign * c.samples[static_cast<size_t>(j + 1)]);
      if (!local || v < top - margin) continue;
      const Extremum r = Refine(c, j, sign);
      if (!found || sign * r.lateral > sign * e.lateral) e = r, found = true;
    }
    return e;
  };
  const Extremum hi = best(1.0), lo = best(-1.0);
  if (lowest) *lowest = lo;
  if (highest) *highest = hi;
  return {lo.lateral, hi.lateral};
}

LateralBounds Allocator::Bounds(double u1_signed) const {
  return BoundsOf(CurveOf(std::min(std::abs(u1_signed), limits_.u1)), nullptr, nullptr);
}

Allocation Allocator::Allocate(const Eigen::Vector3d& u_demand, AllocationMode mode, double last_u2) const {
  // cross-track: a lateral force along ±y changes sign by tilting the plates through edge-on (2θ)
  // rather than by turning them half round (docs/methods.md, "Plate motion")
  const Eigen::Vector3d u = mode == AllocationMode::kCrossTrack ? Eigen::Vector3d(u_demand(0), u_demand(1), 0.0) : u_demand;
  Allocation out;
  const double lateral = std::hypot(u(1), u(2));
  // with no lateral demand at all (an in-plane manoeuvre) φ2 is free: π/2 (a radial lift), but
  // cross_track keeps the lift along ±y on the last side (none: +ũ2), the force its design expects
  double phi2 = lateral > 0.0                          ? std::atan2(-u(2), -u(1))
                : mode == AllocationMode::kCrossTrack ? (last_u2 < 0.0 ? 0.0 : kPi)
                                                      : kPi / 2.0;
  if (phi2 < 0.0) phi2 += 2.0 * kPi;
  const double u1 = std::abs(u(0));
  double theta1 = 0.0, theta2 = 0.0;  // for ũ1 ≥ 0; swapped below for ũ1 < 0
  if (u1 > limits_.u1) {
    // out of range along-track: the limit, no lateral force
    out.saturated = true;
    theta1 = kPi / 2.0;
    theta2 = 0.0;
  } else {
    const Curve c = CurveOf(u1);
    Extremum lowest, highest;
    const LateralBounds b = BoundsOf(c, &lowest, &highest);
    if (lateral > b.hi) {
      out.saturated = true;
      theta2 = highest.theta2;
      theta1 = Theta1Of(c, theta2);
    } else if (lateral < b.lo) {
      out.unrealisable = true;
      theta2 = mode == AllocationMode::kThesis ? highest.theta2 : lowest.theta2;
      // a small demand of either sign gets ±L_min: following its sign flips the lift every step
      // the demand crosses zero, faster than the slew limit lets the plates follow
      if (mode == AllocationMode::kCrossTrack && (last_u2 > 0.0 || last_u2 < 0.0)) phi2 = last_u2 > 0.0 ? kPi : 0.0;
      theta1 = Theta1Of(c, theta2);
    } else {
      // every θ2 on the curve with L(θ2) = lateral; of those the smallest θ1 + θ2
      auto f = [&](double t) { return Lateral(c, t) - lateral; };
      double best_sum = std::numeric_limits<double>::infinity();
      auto consider = [&](double t2) {
        const double t1 = Theta1Of(c, t2);
        if (t1 + t2 < best_sum) best_sum = t1 + t2, theta1 = t1, theta2 = t2;
      };
      // a crossing the samples show is settled exactly in its interval; when the samples' error
      // moved it across a sample, it is in a neighbouring interval
      std::array<bool, kSamples> tried{};
      auto settle = [&](int k) {
        if (k < 0 || k >= kSamples || tried[static_cast<size_t>(k)]) return false;
        tried[static_cast<size_t>(k)] = true;
        const double a = c.At(k), b_end = c.At(k + 1), f_a = f(a), f_b = f(b_end);
        if (f_a != 0.0 && f_b != 0.0 && (f_a < 0.0) == (f_b < 0.0)) return false;
        consider(RootIn(f, a, f_a, b_end, f_b));
        return true;
      };
      for (int k = 0; k < kSamples; ++k) {
        const double f_a = c.samples[static_cast<size_t>(k)] - lateral;
        const double f_b = c.samples[static_cast<size_t>(k + 1)] - lateral;
        if ((f_a < 0.0) == (f_b < 0.0) && f_a != 0.0 && f_b != 0.0) continue;
        if (!settle(k) && !settle(k - 1)) settle(k + 1);
      }
      // a demand just inside a bound crosses twice between two samples, on either side of the top
      for (const Extremum& e : {highest, lowest}) {
        const int k = std::clamp(static_cast<int>(e.theta2 / c.end * kSamples), 0, kSamples - 1);
        const double f_e = e.lateral - lateral;
        for (const double t : {c.At(k), c.At(k + 1)}) {
          const double f_t = f(t);
          if (t != e.theta2 && f_e != 0.0 && f_t != 0.0 && (f_e < 0.0) != (f_t < 0.0)) {
            consider(RootIn(f, std::min(t, e.theta2), t < e.theta2 ? f_t : f_e, std::max(t, e.theta2),
                            t < e.theta2 ? f_e : f_t));
          }
        }
      }
      // the bounds hold the demand, so some interval does: if the samples hid it, every one exactly
      if (!std::isfinite(best_sum)) {
        for (int k = 0; k < kSamples; ++k) settle(k);
      }
      if (!std::isfinite(best_sum)) {
        // the demand is a bound to within rounding: that extremum
        theta2 = std::abs(highest.lateral - lateral) <= std::abs(lowest.lateral - lateral) ? highest.theta2
                                                                                           : lowest.theta2;
        theta1 = Theta1Of(c, theta2);
      }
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
