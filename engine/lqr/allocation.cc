#include "engine/lqr/allocation.h"

#include <algorithm>
#include <array>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <mutex>
#include <vector>

#include "engine/core/number_text.h"
#include "engine/core/search.h"
#include "engine/core/units.h"

namespace aeroform {
namespace {

constexpr int kSamples = 96;         // samples of θ2 along one ũ1 curve
constexpr int kRows = 129;           // tabulated curves, evenly in ϑ = θ1 at θ2 = 0 (see CurveOf)
constexpr int kInverseKnots = 257;   // sin θ of p, evenly over p ∈ [p(π/2), 0]
constexpr int kMaxBreaks = 8;        // a curve's ends and interior extrema
constexpr double kInf = std::numeric_limits<double>::infinity();

// p, dp/ds and g of (K-37, K-38) in s = sin θ, c = cos θ: the cubic of p needs no trigonometry
struct Surface {
  double e, h, a;  // ε, η, η(1 − ε)
  explicit Surface(const PlateSurface& s) : e(s.epsilon), h(s.eta), a(s.eta * (1.0 - s.epsilon)) {}
  double P(double s) const { return ((-2.0 * e * s + h * (e - 1.0)) * s + (e - 1.0)) * s; }
  double DpDs(double s) const { return (-6.0 * e * s + 2.0 * h * (e - 1.0)) * s + (e - 1.0); }
  double G(double s, double c) const { return -c * s * (a + 2.0 * e * s); }
  double DgDtheta(double s, double c) const { return s * s * (a + 2.0 * e * s) - c * c * (a + 4.0 * e * s); }
  // the second derivatives in θ, for Newton's method on the slope of L
  double D2pDtheta2(double s, double c) const { return (-12.0 * e * s + 2.0 * h * (e - 1.0)) * c * c - DpDs(s) * s; }
  double D2gDtheta2(double s, double c) const { return 4.0 * a * s * c - 2.0 * e * c * (2.0 * c * c - 7.0 * s * s); }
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

// A curve's shape: its ends and its interior extrema (exact), between which L is strictly
// monotone, the segments rising and falling in turn.
struct Allocator::Shape {
  int n = 0;                                          // breakpoints; 0: no usable shape
  std::array<double, kMaxBreaks> frac{}, lateral{};  // θ2/end and L at each
};

struct Allocator::Tables {
  double p_end = 0.0;                                  // p(π/2)
  std::array<double, kInverseKnots> s_of_p{};         // at p = p_end·i/(kInverseKnots − 1)
  std::array<double, kInverseKnots> ds_dp{};          // its slope there, 1/(dp/ds)
  std::vector<std::array<double, kSamples + 1>> rows;  // L at θ2 = end·j/kSamples, for each row's ũ1
  std::vector<Shape> shapes;                           // each row's
  // for each interval between rows, how far the interpolated breakpoints' L may be from the
  // truth; +inf where the shape changes within it and only the exact method decides
  std::vector<double> margins;
};

// One ũ1 ≥ 0 curve, θ2 ∈ [0, end].
struct Allocator::Curve {
  double u1 = 0.0, end = 0.0;
  double At(int j) const { return j == kSamples ? end : end * j / kSamples; }  // the end exactly
};

// With L interpolated at the tabulated θ2: the samples locate features, exact evaluations settle them.
struct Allocator::SampledCurve : Allocator::Curve {
  std::array<double, kSamples + 1> samples{};
};

AllocationLimits LimitsOf(const PlateSurface& surface) {
  AllocationLimits l;
  l.u1 = std::abs(PlateP(kPi / 2.0, surface));
  const double theta = GoldenMax([&](double t) { return -PlateG(t, surface); }, 0.0, kPi / 2.0);
  l.lateral = -2.0 * PlateG(theta, surface);
  return l;
}

Allocator::Allocator(const PlateSurface& surface) : s_(surface), limits_(LimitsOf(surface)) {
  // the tables depend on the surface alone and are read-only once built; a study builds a
  // controller for every point, so the process keeps the last few surfaces' tables
  static std::mutex mutex;
  static std::deque<std::pair<std::pair<double, double>, std::shared_ptr<const Tables>>> recent;
  const std::pair<double, double> key{s_.epsilon, s_.eta};
  const std::lock_guard<std::mutex> lock(mutex);
  for (const auto& entry : recent) {
    if (entry.first == key) {
      tables_ = entry.second;
      return;
    }
  }
  BuildTables();
  recent.emplace_back(key, tables_);
  if (recent.size() > 16) recent.pop_front();
}

void Allocator::BuildTables() {
  auto tables = std::make_shared<Tables>();
  const Surface f(s_);
  tables->p_end = f.P(1.0);
  for (int i = 0; i < kInverseKnots; ++i) {
    const double target = tables->p_end * i / (kInverseKnots - 1);
    const double knot = Bisect([&](double s) { return f.P(s) - target; }, 0.0, 1.0, 200, 0.0);
    tables->s_of_p[static_cast<size_t>(i)] = knot;
    tables->ds_dp[static_cast<size_t>(i)] = 1.0 / f.DpDs(knot);  // ±inf where p is flat (ε = 1 at s = 0)
  }
  tables_ = tables;  // InverseS starts from it below
  tables->rows.resize(kRows);
  for (int r = 0; r < kRows; ++r) {
    Curve c;
    c.u1 = RowU1(r);
    c.end = Theta2Max(c.u1);
    for (int j = 0; j <= kSamples; ++j) tables->rows[static_cast<size_t>(r)][static_cast<size_t>(j)] = Lateral(c, c.At(j));
  }
  // the shapes from the rows just tabulated, exact; then each interval's margin
  for (int r = 0; r < kRows; ++r) tables->shapes.push_back(ShapeOf(RowU1(r)));
  for (int r = 0; r + 1 < kRows; ++r) tables->margins.push_back(MarginOf(r));
}

double Allocator::InverseS(double value) const {
  // p falls monotonically in s on [0, 1]. The tabulated inverse, a cubic Hermite between knots,
  // starts Newton's method within about 1e-12, so that one step settles it: after a step below
  // 1e-10 what is left is of order its square. Where the cubic is flat (ε = 1 at s = 0) the slopes
  // are unbounded and bisection takes over.
  const Surface f(s_);
  const double p_end = tables_->p_end;
  if (value >= 0.0) return 0.0;
  if (value <= p_end) return 1.0;
  const double h = p_end / (kInverseKnots - 1);
  const double x_knot = value / p_end * (kInverseKnots - 1);
  const int i = std::min(static_cast<int>(x_knot), kInverseKnots - 2);
  const double t = x_knot - i, t2 = t * t, t3 = t2 * t;
  const size_t k0 = static_cast<size_t>(i), k1 = k0 + 1;
  double x = (2 * t3 - 3 * t2 + 1) * tables_->s_of_p[k0] + (t3 - 2 * t2 + t) * h * tables_->ds_dp[k0] +
             (-2 * t3 + 3 * t2) * tables_->s_of_p[k1] + (t3 - t2) * h * tables_->ds_dp[k1];
  if (!std::isfinite(x)) x = (1.0 - t) * tables_->s_of_p[k0] + t * tables_->s_of_p[k1];
  for (int k = 0; k < 12; ++k) {
    const double df = f.DpDs(x);
    if (!(df < -1e-9)) break;
    const double next = std::clamp(x - (f.P(x) - value) / df, 0.0, 1.0);
    const bool settled = std::abs(next - x) <= 1e-10;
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

double Allocator::RowU1(double row) const {
  return row >= kRows - 1 ? limits_.u1 : -Surface(s_).P(std::sin(kPi / 2.0 * row / (kRows - 1)));
}

std::pair<int, double> Allocator::RowAt(double vartheta) const {
  // rows are even in ϑ = θ1 at θ2 = 0, not in ũ1: near max|p| a curve's L falls like √(max|p| − ũ1)
  // but linearly in ϑ, so that interpolating between rows stays close there too
  const double x = vartheta / (kPi / 2.0) * (kRows - 1);
  const int r = std::clamp(static_cast<int>(x), 0, kRows - 2);
  return {r, x - r};
}

Allocator::SampledCurve Allocator::CurveOf(double u1) const {
  SampledCurve c;
  c.u1 = u1;
  c.end = Theta2Max(u1);
  const auto [r, w] = RowAt(InverseP(-u1));
  const auto& a = tables_->rows[static_cast<size_t>(r)];
  const auto& b = tables_->rows[static_cast<size_t>(r + 1)];
  for (size_t j = 0; j < c.samples.size(); ++j) c.samples[j] = (1.0 - w) * a[j] + w * b[j];
  return c;
}

Allocator::Extremum Allocator::Refine(const SampledCurve& c, int j, double sign) const {
  // climb sign·L from sample j with exact slopes until the slope changes sign in a window of two
  // sample intervals, then settle the stationary point
  auto slope = [&](double t) { return sign * DerivativesAt(c, t).slope; };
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

LateralBounds Allocator::BoundsOf(const SampledCurve& c, Extremum* lowest, Extremum* highest) const {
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

Allocator::Shape Allocator::ShapeOf(double u1) const {
  // the sampled extrema settled exactly, then every sample's exact slope checked against its
  // segment's direction: a shape that is not what the samples suggest is not used
  const SampledCurve c = CurveOf(u1);
  Shape sh;
  if (c.end <= 0.0) return sh;
  std::array<double, kMaxBreaks> theta{};
  int n = 0;
  theta[n] = 0.0, sh.lateral[n++] = Lateral(c, 0.0);
  for (int j = 1; j < kSamples; ++j) {
    const double before = c.samples[static_cast<size_t>(j)] - c.samples[static_cast<size_t>(j - 1)];
    const double after = c.samples[static_cast<size_t>(j + 1)] - c.samples[static_cast<size_t>(j)];
    if ((before > 0.0) == (after > 0.0) && before != 0.0 && after != 0.0) continue;
    const Extremum e = Refine(c, j, before > 0.0 ? 1.0 : -1.0);
    if (!(e.theta2 > theta[n - 1] + 1e-12 && e.theta2 < c.end)) continue;
    if (n == kMaxBreaks - 1) return Shape{};
    theta[n] = e.theta2, sh.lateral[n++] = e.lateral;
  }
  theta[n] = c.end, sh.lateral[n++] = Lateral(c, c.end);
  for (int k = 0; k + 1 < n; ++k) {
    const double direction = sh.lateral[k + 1] > sh.lateral[k] ? 1.0 : -1.0;
    if (sh.lateral[k + 1] == sh.lateral[k]) return Shape{};
    if (k > 0 && (sh.lateral[k] > sh.lateral[k - 1]) == (direction > 0.0)) return Shape{};
    for (int j = 1; j < kSamples; ++j) {
      const double t = c.At(j);
      if (t > theta[k] && t < theta[k + 1] && !(direction * DerivativesAt(c, t).slope > 0.0)) return Shape{};
    }
  }
  sh.n = n;
  for (int k = 0; k < n; ++k) sh.frac[k] = theta[k] / c.end;
  return sh;
}

double Allocator::MarginOf(int r) const {
  // the interior extrema's interpolation error at the interval's middle (where linear
  // interpolation's is largest), four times over; the ends are evaluated exactly at each demand
  const Shape& a = tables_->shapes[static_cast<size_t>(r)];
  const Shape& b = tables_->shapes[static_cast<size_t>(r + 1)];
  const Shape m = ShapeOf(RowU1(r + 0.5));
  for (const Shape* s : {&b, &m}) {
    if (a.n == 0 || s->n != a.n || (s->lateral[1] > s->lateral[0]) != (a.lateral[1] > a.lateral[0])) return kInf;
  }
  double error = 0.0;
  for (int k = 1; k + 1 < a.n; ++k) error = std::max(error, std::abs(m.lateral[k] - 0.5 * (a.lateral[k] + b.lateral[k])));
  return 4.0 * error + 1e-12;
}

Allocator::Derivatives Allocator::DerivativesAt(const Curve& c, double theta2) const {
  // along the curve p(θ1) = p(θ2) − ũ1: θ1' = p'(θ2)/p'(θ1), θ1'' = (p''(θ2) − p''(θ1)θ1'²)/p'(θ1),
  // with p'(θ) = cos θ · dp/ds
  const Surface f(s_);
  const auto [s1, c1, s2, c2] = PointOf(c, theta2);
  const double dp1 = c1 * f.DpDs(s1), dp2 = c2 * f.DpDs(s2);
  // at the curve's end θ1 = π/2 and the slope is unbounded: L falls steeply into the end
  const bool end = !(std::abs(dp1) > 1e-150);
  const double t1 = end ? 1e150 : dp2 / dp1;
  const double slope = std::clamp(-(f.DgDtheta(s1, c1) * t1 + f.DgDtheta(s2, c2)), -1e150, 1e150);
  Derivatives d{-(f.G(s1, c1) + f.G(s2, c2)), slope, kNaN};
  if (end) return d;
  const double t11 = (f.D2pDtheta2(s2, c2) - f.D2pDtheta2(s1, c1) * t1 * t1) / dp1;
  d.curvature = -(f.D2gDtheta2(s1, c1) * t1 * t1 + f.DgDtheta(s1, c1) * t11 + f.D2gDtheta2(s2, c2));
  return d;
}

// Newton's method converges quadratically from the tables' guess: a step below 1e-9 rad leaves an
// error of order its square, far below the last bit of θ. Anything else (a step out of its window,
// the wrong sign of a derivative, no convergence) is NaN, and the exact method decides.
constexpr double kSettled = 1e-9;

double Allocator::Stationary(const Curve& c, double guess, double sign) const {
  const double window = 4.0 * c.end / kSamples;
  double t = guess;
  for (int i = 0; i < 12; ++i) {
    const Derivatives d = DerivativesAt(c, t);
    if (!(sign * d.curvature < 0.0)) return kNaN;  // not a top of sign·L
    const double step = d.slope / d.curvature, next = t - step;
    if (!(std::abs(next - guess) <= window && next > 0.0 && next < c.end)) return kNaN;
    if (std::abs(step) <= kSettled) return next;
    t = next;
  }
  return kNaN;
}

double Allocator::Crossing(const Curve& c, double guess, double lo, double hi, double direction, double lateral) const {
  const double pad = 2.0 * c.end / kSamples;
  lo = std::max(0.0, lo - pad), hi = std::min(c.end, hi + pad);
  double t = guess;
  for (int i = 0; i < 12; ++i) {
    const Derivatives d = DerivativesAt(c, t);
    if (!(direction * d.slope > 0.0)) return kNaN;  // left the monotone segment
    const double step = (d.lateral - lateral) / d.slope, next = t - step;
    if (!(next >= lo && next <= hi)) return kNaN;
    if (std::abs(step) <= kSettled) return next;
    t = next;
  }
  return kNaN;
}

Allocator::OnCurve Allocator::Place(double u1, double lateral, AllocationMode mode) const {
  // the curve's ends exactly (θ2 = 0 at θ1 = ϑ, and θ1 = π/2 at the end), its interior extrema
  // interpolated between the two tabulated curves around it, within the interval's margin
  const Surface f(s_);
  const double s1 = InverseS(-u1), vartheta = std::asin(s1);
  const std::pair<int, double> row = RowAt(vartheta);  // (not a structured binding: the lambdas below take w)
  const int r = row.first;
  const double w = row.second;
  const double margin = tables_->margins[static_cast<size_t>(r)];
  if (!(margin < kInf)) return {};
  const Shape& a = tables_->shapes[static_cast<size_t>(r)];
  const Shape& b = tables_->shapes[static_cast<size_t>(r + 1)];
  const Curve c{u1, Theta2Max(u1)};
  if (!(c.end > 0.0)) return {};
  const int n = a.n;
  std::array<double, kMaxBreaks> lat{}, error{};
  for (int k = 1; k + 1 < n; ++k) lat[k] = (1.0 - w) * a.lateral[k] + w * b.lateral[k], error[k] = margin;
  lat[0] = -(f.G(s1, std::sqrt(std::max(0.0, 1.0 - s1 * s1))) + f.G(0.0, 1.0));  // as Lateral(c, 0)
  lat[n - 1] = Lateral(c, c.end);
  const double rounding = 1e-15 * limits_.lateral;
  error[0] = error[n - 1] = rounding;
  auto at = [&](int k) { return k == 0 ? 0.0 : k == n - 1 ? c.end : ((1.0 - w) * a.frac[k] + w * b.frac[k]) * c.end; };
  auto extreme = [&](int k, double sign) { return k == 0 || k == n - 1 ? at(k) : Stationary(c, at(k), sign); };
  // the breakpoints of L_max and L_min, unless another comes within the errors of them
  int highest = 0, lowest = 0;
  for (int k = 1; k < n; ++k) {
    if (lat[k] > lat[highest]) highest = k;
    if (lat[k] < lat[lowest]) lowest = k;
  }
  for (int k = 0; k < n; ++k) {
    if (k != highest && lat[k] + error[k] >= lat[highest] - error[highest]) return {};
    if (k != lowest && lat[k] - error[k] <= lat[lowest] + error[lowest]) return {};
  }
  OnCurve on;
  const double hi = lat[highest], lo = lat[lowest];
  if (lateral > hi + error[highest] + rounding) {
    on.saturated = true;
    on.theta2 = extreme(highest, 1.0);
  } else if (lateral < lo - error[lowest] - rounding) {
    on.unrealisable = true;
    on.theta2 = mode == AllocationMode::kThesis ? extreme(highest, 1.0) : extreme(lowest, -1.0);
  } else if (lateral > lo + error[lowest] + rounding && lateral < hi - error[highest] - rounding) {
    // the smallest θ1 + θ2 is the smallest θ2 (θ1 grows with θ2 along a curve): the first segment
    // whose range holds the demand, unless an earlier one comes too close to call
    on.theta2 = kNaN;
    for (int k = 0; k + 1 < n; ++k) {
      const double l0 = lat[k], l1 = lat[k + 1];
      const double low = std::min(l0, l1), high = std::max(l0, l1);
      const double e_low = l0 < l1 ? error[k] : error[k + 1], e_high = l0 < l1 ? error[k + 1] : error[k];
      if (lateral < low - e_low - rounding || lateral > high + e_high + rounding) continue;
      if (lateral <= low + e_low + rounding || lateral >= high - e_high - rounding) return {};
      on.theta2 = Crossing(c, GuessIn(r, w, c, at(k), l0, at(k + 1), l1, lateral), at(k), at(k + 1), l1 > l0 ? 1.0 : -1.0, lateral);
      break;
    }
  } else {
    return {};
  }
  if (!std::isfinite(on.theta2)) return {};
  on.theta1 = on.theta2 == 0.0 ? vartheta : Theta1Of(c, on.theta2);  // (Theta1Of(c, 0) is ϑ, found above)
  on.found = true;
  return on;
}

double Allocator::GuessIn(int r, double w, const Curve& c, double t0, double l0, double t1, double l1, double lateral) const {
  // the samples between two breakpoints, bisected for the crossing, then a straight line
  const auto& ra = tables_->rows[static_cast<size_t>(r)];
  const auto& rb = tables_->rows[static_cast<size_t>(r + 1)];
  const double direction = l1 > l0 ? 1.0 : -1.0;
  int j_lo = static_cast<int>(std::floor(t0 / c.end * kSamples)), j_hi = static_cast<int>(std::ceil(t1 / c.end * kSamples));
  double t_lo = t0, v_lo = l0, t_hi = t1, v_hi = l1;
  while (j_hi - j_lo > 1) {
    const int j = (j_lo + j_hi) / 2;
    const double v = (1.0 - w) * ra[static_cast<size_t>(j)] + w * rb[static_cast<size_t>(j)], t = c.At(j);
    if (t <= t0 || t >= t1) break;
    if (direction * (v - lateral) < 0.0) {
      j_lo = j, t_lo = t, v_lo = v;
    } else {
      j_hi = j, t_hi = t, v_hi = v;
    }
  }
  return std::clamp(t_lo + (t_hi - t_lo) * (lateral - v_lo) / (v_hi - v_lo), t_lo, t_hi);
}

Allocator::OnCurve Allocator::PlaceExactly(double u1, double lateral, AllocationMode mode) const {
  OnCurve on;
  on.found = true;
  double& theta1 = on.theta1;
  double& theta2 = on.theta2;
  const SampledCurve c = CurveOf(u1);
  Extremum lowest, highest;
  const LateralBounds b = BoundsOf(c, &lowest, &highest);
  if (lateral > b.hi) {
    on.saturated = true;
    theta2 = highest.theta2;
    theta1 = Theta1Of(c, theta2);
    return on;
  }
  if (lateral < b.lo) {
    on.unrealisable = true;
    theta2 = mode == AllocationMode::kThesis ? highest.theta2 : lowest.theta2;
    theta1 = Theta1Of(c, theta2);
    return on;
  }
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
    theta2 = std::abs(highest.lateral - lateral) <= std::abs(lowest.lateral - lateral) ? highest.theta2 : lowest.theta2;
    theta1 = Theta1Of(c, theta2);
  }
  return on;
}

Allocation Allocator::Allocate(const Eigen::Vector3d& u_demand, AllocationMode mode, double last_u2) const {
  return Solve(u_demand, mode, last_u2, /*fast=*/true);
}

Allocation Allocator::AllocateExact(const Eigen::Vector3d& u_demand, AllocationMode mode, double last_u2) const {
  return Solve(u_demand, mode, last_u2, /*fast=*/false);
}

Allocation Allocator::Solve(const Eigen::Vector3d& u_demand, AllocationMode mode, double last_u2, bool fast) const {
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
  OnCurve on;
  if (u1 > limits_.u1) {
    on = {kPi / 2.0, 0.0, true, false, true};  // out of range along-track: the limit, no lateral force
  } else {
    if (fast) on = Place(u1, lateral, mode);
    if (!on.found) {
      on = PlaceExactly(u1, lateral, mode);
      out.settled_exactly = fast;
    }
  }
  out.saturated = on.saturated;
  out.unrealisable = on.unrealisable;
  // a small demand of either sign gets ±L_min: following its sign flips the lift every step the
  // demand crosses zero, faster than the slew limit lets the plates follow
  if (on.unrealisable && mode == AllocationMode::kCrossTrack && (last_u2 > 0.0 || last_u2 < 0.0)) {
    phi2 = last_u2 > 0.0 ? kPi : 0.0;
  }
  double theta1 = on.theta1, theta2 = on.theta2;  // for ũ1 ≥ 0; swapped for ũ1 < 0
  if (u(0) < 0.0) std::swap(theta1, theta2);
  out.sat1 = {theta1, std::fmod(phi2 + kPi, 2.0 * kPi)};
  out.sat2 = {theta2, phi2};
  // (K-37, K-38) from one sine and cosine per angle
  const Surface f(s_);
  const double s1 = std::sin(theta1), c1 = std::cos(theta1), s2 = std::sin(theta2), c2 = std::cos(theta2);
  const double g = f.G(s1, c1) + f.G(s2, c2);
  out.u_tilde = {f.P(s2) - f.P(s1), g * std::cos(phi2), g * std::sin(phi2)};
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
