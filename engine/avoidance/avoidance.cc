#include "engine/avoidance/avoidance.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <unsupported/Eigen/MatrixFunctions>

#include "engine/core/search.h"
#include "engine/core/units.h"

namespace aeroform {
namespace {

// [x, x', z, z'] in the 6-D order [x, y, z, x', y', z']
constexpr int kInPlane[4] = {0, 3, 2, 5};

using Matrix8d = Eigen::Matrix<double, 8, 8>;
using Vector8d = Eigen::Matrix<double, 8, 1>;

Matrix4d InPlaneBlock(const Matrix6d& m) {
  Matrix4d out;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) out(i, j) = m(kInPlane[i], kInPlane[j]);
  }
  return out;
}

// 1 − cos x without cancellation
double OneMinusCos(double x) {
  const double s = std::sin(0.5 * x);
  return 2.0 * s * s;
}

Vector4d InputColumn(double b_x_mps2) { return {0.0, b_x_mps2, 0.0, 0.0}; }

// The stepping matrix of the state–costate system z = [s; λ], z' = [[A, −½bbᵀ], [0, −Aᵀ]] z,
// whose state part is the optimal path with u = −½ bᵀλ (Pontryagin, K-31).
Matrix8d StateCostateStep(double omega_rad_s, double b_x_mps2, double dt_s) {
  const Matrix4d a = InPlaneSystemMatrix(omega_rad_s);
  const Vector4d b = InputColumn(b_x_mps2);
  Matrix8d m = Matrix8d::Zero();
  m.topLeftCorner<4, 4>() = a;
  m.topRightCorner<4, 4>() = -0.5 * b * b.transpose();
  m.bottomRightCorner<4, 4>() = -a.transpose();
  return (m * dt_s).exp();
}

double InPlaneDistance(const Vector4d& s) { return std::hypot(s(0), s(2)); }

}  // namespace

Vector4d InPlaneOf(const Vector6d& x) { return {x(0), x(3), x(2), x(5)}; }

Matrix4d InPlaneTransition(double omega_rad_s, double t_s) {
  return InPlaneBlock(HcwTransition(omega_rad_s, t_s));
}

Matrix4d InPlaneSystemMatrix(double omega_rad_s) {
  return InPlaneBlock(HcwSystemMatrix(omega_rad_s));
}

Vector4d ConstantForceResponse(double w, double s) {
  const double ws = w * s;
  return {4.0 * OneMinusCos(ws) / (w * w) - 1.5 * s * s, -3.0 * s + 4.0 * std::sin(ws) / w,
          2.0 * (ws - std::sin(ws)) / (w * w), 2.0 * OneMinusCos(ws) / w};
}

Vector4d RampForceResponse(double w, double s) {
  const double ws = w * s;
  return {-0.5 * s * s * s + 4.0 * (ws - std::sin(ws)) / (w * w * w),
          -1.5 * s * s + 4.0 * OneMinusCos(ws) / (w * w),
          s * s / w - 2.0 * OneMinusCos(ws) / (w * w * w), 2.0 * s / w - 2.0 * std::sin(ws) / (w * w)};
}

FreePrediction PredictFreeMotion(const Vector6d& rel0, double w, double radius_m, double horizon_s) {
  FreePrediction out;
  const Vector6d c = HcwConstantsFromState(rel0, w);
  auto distance = [&](double t) {
    const Vector6d x = HcwFreeMotion(c, w, t);
    return std::hypot(x(0), x(2));
  };
  constexpr int kSamples = 20000;
  const double dt = horizon_s / kSamples;
  out.closest_approach_m = distance(0.0);
  int closest = 0;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = k * dt;
    const double d = distance(t);
    if (d < out.closest_approach_m) out.closest_approach_m = d, closest = k;
    if (!out.entered && d <= radius_m) {
      out.entered = true;
      out.entry_time_s =
          k == 0 ? 0.0 : Bisect([&](double tt) { return distance(tt) - radius_m; }, t - dt, t);
    }
  }
  // the minimum between the samples beside the closest one (golden section)
  const double t_min = GoldenMax([&](double t) { return -distance(t); }, std::max(0.0, (closest - 1) * dt),
                                 std::min(horizon_s, (closest + 1) * dt), 100, 1e-9);
  if (distance(t_min) < out.closest_approach_m) {
    out.closest_approach_m = distance(t_min);
    out.closest_approach_time_s = t_min;
  } else {
    out.closest_approach_time_s = closest * dt;
  }
  return out;
}

Vector4d LinearLawState(const AvoidanceProblem& p, const Vector4d& s_t0, double u0, double tau,
                        double sigma) {
  const double w = p.omega_rad_s;
  const double s = std::min(sigma, tau);
  Vector4d x = InPlaneTransition(w, s) * s_t0 +
               u0 * p.b_x_mps2 * (ConstantForceResponse(w, s) - RampForceResponse(w, s) / tau);
  if (sigma > tau) x = InPlaneTransition(w, sigma - tau) * x;
  return x;
}

TangencyResidual LinearLawTangency(const AvoidanceProblem& p, double u0, double t_T) {
  const double w = p.omega_rad_s;
  const double tau = t_T - p.t0_s;
  const Vector4d s_t0 = InPlaneOf(HcwTransition(w, p.t0_s) * p.rel0_O);
  const Vector4d g1 = RampForceResponse(w, tau);
  const Vector4d d_du0 = p.b_x_mps2 * (ConstantForceResponse(w, tau) - g1 / tau);
  const Vector4d e = InPlaneTransition(w, tau) * s_t0 + u0 * d_du0;
  // stretching the ramp: d/dτ [Φ s + u0 B_x (G0 − G1/τ)] = A e + u0 B_x G1/τ²
  const Vector4d d_dt = InPlaneSystemMatrix(w) * e + u0 * p.b_x_mps2 * g1 / (tau * tau);
  const double R = p.zone_radius_m;
  TangencyResidual r;
  r.s_T = e;
  r.f << e(0) * e(0) + e(2) * e(2) - R * R, e(0) * e(1) + e(2) * e(3);
  const Eigen::RowVector4d grad1(2.0 * e(0), 0.0, 2.0 * e(2), 0.0);
  const Eigen::RowVector4d grad2(e(1), e(0), e(3), e(2));
  r.jacobian << grad1 * d_du0, grad1 * d_dt, grad2 * d_du0, grad2 * d_dt;
  return r;
}

Admissibility CheckLinearLaw(const AvoidanceProblem& p, double u0, double t_T) {
  Admissibility a;
  const double tau = t_T - p.t0_s;
  a.after_start = tau > 0.0 && tau <= p.window_s * (1.0 + 1e-12);
  a.within_limit = std::abs(u0) <= 1.0;
  if (!(tau > 0.0)) return a;
  const Vector4d s_t0 = InPlaneOf(HcwTransition(p.omega_rad_s, p.t0_s) * p.rel0_O);
  const int n = std::clamp(static_cast<int>(tau / 0.5), 400, 20000);
  a.min_clearance_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    const double d = InPlaneDistance(LinearLawState(p, s_t0, u0, tau, tau * k / n));
    a.min_clearance_m = std::min(a.min_clearance_m, d - p.zone_radius_m);
  }
  // touching the circle at T from outside: every earlier point is out of it
  a.from_outside = a.min_clearance_m >= -1e-7 * p.zone_radius_m;
  return a;
}

// For fixed τ the end state is affine in u0, so x² + z² = R² is a quadratic in u0: follow both of
// its branches over the window and bracket the zeros of x x' + z z' on each. Every (u0, T) found.
std::vector<std::pair<double, double>> SearchTangencyRoots(const AvoidanceProblem& p) {
  const double R = p.zone_radius_m;
  const double w = p.omega_rad_s;
  const Vector4d s_t0 = InPlaneOf(HcwTransition(w, p.t0_s) * p.rel0_O);
  auto branch = [&](double tau, int sign) -> std::optional<std::pair<double, double>> {
    const Vector4d a = InPlaneTransition(w, tau) * s_t0;
    const Vector4d c = p.b_x_mps2 * (ConstantForceResponse(w, tau) - RampForceResponse(w, tau) / tau);
    const double qa = c(0) * c(0) + c(2) * c(2);
    const double qb = 2.0 * (a(0) * c(0) + a(2) * c(2));
    const double qc = a(0) * a(0) + a(2) * a(2) - R * R;
    const double disc = qb * qb - 4.0 * qa * qc;
    if (!(qa > 0.0) || disc < 0.0) return std::nullopt;
    const double root = (-qb + sign * std::sqrt(disc)) / (2.0 * qa);
    const Vector4d e = a + root * c;
    return std::pair{root, e(0) * e(1) + e(2) * e(3)};
  };
  constexpr int kGrid = 4000;
  std::vector<std::pair<double, double>> roots;  // (u0, T)
  for (const int sign : {-1, 1}) {
    std::optional<std::pair<double, double>> prev;
    double tau_prev = 0.0;
    for (int k = 1; k <= kGrid; ++k) {
      const double tau = p.window_s * k / kGrid;
      const auto cur = branch(tau, sign);
      if (prev && cur && (prev->second < 0.0) != (cur->second < 0.0)) {
        const double tau_root = Bisect(
            [&](double t) {
              const auto b = branch(t, sign);
              return b ? b->second : kNaN;
            },
            tau_prev, tau);
        if (const auto b = branch(tau_root, sign)) roots.emplace_back(b->first, p.t0_s + tau_root);
      }
      prev = cur;
      tau_prev = tau;
    }
  }
  return roots;
}

namespace {

// The closest distance of the free motion from the tangency state s_T over an orbit, sampled.
double CoastMinDistance(const AvoidanceProblem& p, const Vector4d& s_T) {
  constexpr int kSamples = 720;
  const Matrix4d step = InPlaneTransition(p.omega_rad_s, p.period_s / kSamples);
  Vector4d s = s_T;
  double min_m = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= kSamples; ++k) {
    s = step * s;
    min_m = std::min(min_m, InPlaneDistance(s));
  }
  return min_m;
}

// Whether that coast stays outside the zone (to a millionth of R).
bool CoastStaysOut(const AvoidanceProblem& p, const Vector4d& s_T) {
  return CoastMinDistance(p, s_T) >= p.zone_radius_m * (1.0 - 1e-6);
}

// Newton's method on the tangency conditions (K-18) from (u0, t_T), in place, stopping on a small
// step (K-19); whether it stopped there with a small residual.
bool NewtonTangency(const AvoidanceProblem& p, double& u0, double& t_T, int& iterations) {
  const double R = p.zone_radius_m;
  for (int it = 0; it < 60 && std::isfinite(u0) && std::isfinite(t_T); ++it) {
    iterations = it + 1;
    if (!(t_T - p.t0_s > 0.0)) break;
    const TangencyResidual r = LinearLawTangency(p, u0, t_T);
    const Eigen::FullPivLU<Eigen::Matrix2d> lu(r.jacobian);
    if (!lu.isInvertible()) break;
    const Eigen::Vector2d step = lu.solve(r.f);
    u0 -= step(0);
    t_T -= step(1);
    if (std::abs(step(0)) <= 1e-13 * std::max(1.0, std::abs(u0)) &&
        std::abs(step(1)) <= 1e-10 * std::max(1.0, std::abs(t_T))) {
      const TangencyResidual end = LinearLawTangency(p, u0, t_T);
      return std::abs(end.f(0)) <= 1e-8 * R * R && std::abs(end.f(1)) <= 1e-8 * R * R * p.omega_rad_s;
    }
  }
  return false;
}

}  // namespace

LinearLawPlan PlanLinearLaw(const AvoidanceProblem& p, RootChoice choice, const std::optional<NewtonStart>& warm) {
  LinearLawPlan plan;
  auto accept = [&](double u0, double t_T, const std::string& solver) {
    plan.realisable = true;
    plan.u0 = u0;
    plan.tangency_time_s = t_T;
    plan.s_T = LinearLawTangency(p, u0, t_T).s_T;
    plan.q = -u0 * u0 * (t_T - p.t0_s) / 3.0;
    plan.solver = solver;
  };

  // Newton (K-18) from (0, T0), or from the last plan's root
  double u0 = warm ? warm->u0 : 0.0, t_T = warm ? warm->tangency_time_s : p.entry_time_s;
  const bool converged = NewtonTangency(p, u0, t_T, plan.newton_iterations);
  const bool newton_ok = converged && CheckLinearLaw(p, u0, t_T).ok();
  if (warm && newton_ok &&
      (choice != RootChoice::kOutside || CoastStaysOut(p, LinearLawTangency(p, u0, t_T).s_T))) {
    accept(u0, t_T, "newton");
    return plan;
  }

  const std::vector<std::pair<double, double>> roots = SearchTangencyRoots(p);
  plan.roots_found = static_cast<int>(roots.size());
  // Newton's root when it is admissible (the thesis' method); else the admissible root with the
  // smallest |u0|, which is reported either way
  std::optional<std::pair<double, double>> best;
  for (const auto& [ru0, rT] : roots) {
    const Admissibility a = CheckLinearLaw(p, ru0, rT);
    if (!a.after_start || !a.from_outside) continue;
    if (a.within_limit) {
      if (!best || std::abs(ru0) < std::abs(best->first)) best = std::pair{ru0, rT};
    } else if (!plan.required_abs_u0 || std::abs(ru0) < *plan.required_abs_u0) {
      plan.required_abs_u0 = std::abs(ru0);
    }
  }
  if (best) plan.smallest_abs_u0 = std::abs(best->first);
  if (choice == RootChoice::kOutside) {
    // the admissible roots (Newton's among them) whose coast stays out, the least |u0| first
    std::optional<std::pair<double, double>> out;
    auto offer = [&](double ru0, double rT) {
      if (out && std::abs(ru0) >= std::abs(out->first)) return;
      if (CoastStaysOut(p, LinearLawTangency(p, ru0, rT).s_T)) out = std::pair{ru0, rT};
    };
    if (newton_ok) offer(u0, t_T);
    for (const auto& [ru0, rT] : roots) {
      if (CheckLinearLaw(p, ru0, rT).ok()) offer(ru0, rT);
    }
    if (out) {
      accept(out->first, out->second, newton_ok && out->first == u0 && out->second == t_T ? "newton" : "root search");
      plan.required_abs_u0.reset();
      return plan;
    }
  }
  if (newton_ok && !(choice == RootChoice::kSmallest && best && std::abs(best->first) < std::abs(u0))) {
    accept(u0, t_T, "newton");
    plan.required_abs_u0.reset();
  } else if (best) {
    accept(best->first, best->second, "root search");
    plan.required_abs_u0.reset();
  } else {
    plan.solver = "root search";
  }
  return plan;
}

Matrix4d InPlaneGramian(double w, double b_x, double tau) {
  // Van Loan: exp([[−A, bbᵀ], [0, Aᵀ]] τ) = [[·, G], [0, e^{Aᵀτ}]] and W = (e^{Aᵀτ})ᵀ G
  const Matrix4d a = InPlaneSystemMatrix(w);
  const Vector4d b = InputColumn(b_x);
  Matrix8d m = Matrix8d::Zero();
  m.topLeftCorner<4, 4>() = -a;
  m.topRightCorner<4, 4>() = b * b.transpose();
  m.bottomRightCorner<4, 4>() = a.transpose();
  const Matrix8d e = (m * tau).exp();
  const Matrix4d wm = e.bottomRightCorner<4, 4>().transpose() * e.topRightCorner<4, 4>();
  return 0.5 * (wm + wm.transpose());
}

double OptimalControl::U(double w, double b_x, double sigma) const {
  // bᵀ Φ(τ − σ)ᵀ ν
  return b_x * InPlaneTransition(w, tau_s - sigma).col(1).dot(nu);
}

OptimalControl MinimumEnergyControl(const AvoidanceProblem& p, const Vector4d& s_t0,
                                    const Vector4d& s_T, double tau) {
  const double w = p.omega_rad_s;
  OptimalControl oc;
  oc.tau_s = tau;
  const Vector4d delta = s_T - InPlaneTransition(w, tau) * s_t0;
  oc.nu = InPlaneGramian(w, p.b_x_mps2, tau).fullPivLu().solve(delta);
  oc.cost_s = delta.dot(oc.nu);
  const double u_T = p.b_x_mps2 * oc.nu(1);
  // H of the maximum principle for Q = −∫u² (K-32) with ψ(T) = 2ν: −u² + ψᵀ(A s + b u)
  oc.hamiltonian = u_T * u_T + 2.0 * oc.nu.dot(InPlaneSystemMatrix(w) * s_T);

  // sample the path and the control with the state–costate system (exact at the samples)
  constexpr int kSamples = 400;
  const Matrix8d step = StateCostateStep(w, p.b_x_mps2, tau / kSamples);
  Vector8d z;
  z << s_t0, -2.0 * InPlaneTransition(w, tau).transpose() * oc.nu;
  oc.max_abs_u = 0.0;
  oc.min_clearance_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= kSamples; ++k) {
    oc.max_abs_u = std::max(oc.max_abs_u, std::abs(0.5 * p.b_x_mps2 * z(5)));  // u = −½bᵀλ
    if (k < kSamples) {
      oc.min_clearance_m = std::min(oc.min_clearance_m, InPlaneDistance(z.head<4>()) - p.zone_radius_m);
    }
    z = step * z;
  }
  oc.max_abs_u = std::max(oc.max_abs_u, std::abs(u_T));
  oc.admissible = oc.max_abs_u <= 1.0 && oc.min_clearance_m >= -1e-6 * p.zone_radius_m;
  return oc;
}

FreeTimeOptimum PlanOptimalFreeTime(const AvoidanceProblem& p, const Vector4d& s_t0,
                                    const Vector4d& s_T, double tau_linear) {
  FreeTimeOptimum best;
  auto at = [&](double tau) { return MinimumEnergyControl(p, s_t0, s_T, tau); };
  OptimalControl prev = at(tau_linear);
  best.control = prev;
  // walk down J (dJ/dτ = −H) until H changes sign, a constraint stops the walk, or the window ends
  const double slope = -prev.hamiltonian;
  if (slope == 0.0) return best;
  const double dir = slope > 0.0 ? -1.0 : 1.0;
  const double d_tau = p.period_s / 500.0;
  const double tau_min = d_tau, tau_max = p.window_s;
  for (int i = 0; i < 1000; ++i) {
    const double tau = std::clamp(prev.tau_s + dir * d_tau, tau_min, tau_max);
    if (tau == prev.tau_s) {
      best.control = prev;
      best.constrained = true;  // the window ends
      return best;
    }
    const OptimalControl cur = at(tau);
    if (!cur.admissible) {
      // the last admissible τ of the walk, to bisection accuracy
      double good = prev.tau_s, bad = tau;
      for (int j = 0; j < 40; ++j) {
        const double mid = 0.5 * (good + bad);
        (at(mid).admissible ? good : bad) = mid;
      }
      best.control = at(good);
      best.constrained = true;
      return best;
    }
    if (-cur.hamiltonian * dir >= 0.0) {
      const double root = Bisect([&](double t) { return at(t).hamiltonian; }, std::min(prev.tau_s, tau),
                                 std::max(prev.tau_s, tau), 60);
      const OptimalControl r = at(root);
      best.control = r.admissible ? r : cur;
      best.constrained = !r.admissible;
      return best;
    }
    prev = cur;
  }
  best.control = prev;
  best.constrained = true;
  return best;
}

double FlownLaw::U(double w, double b_x, double t_s) const {
  if (!flies || t_s < start_s || t_s > end_s) return 0.0;
  const double sigma = t_s - start_s;
  if (optimal) return optimal->U(w, b_x, sigma);
  return u0 * (1.0 - sigma / (end_s - start_s));
}

double FlownLaw::MeanU(double w, double b_x, double t_s, double step_s) const {
  // over the part of the step inside [start, end], by 3-point Gauss–Legendre (exact for the ramp)
  const double a = std::max(t_s, start_s), b = std::min(t_s + step_s, end_s);
  if (!flies || !(b > a)) return 0.0;
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a), node = half * std::sqrt(0.6);
  const double integral = half * (5.0 / 9.0 * U(w, b_x, mid - node) + 8.0 / 9.0 * U(w, b_x, mid) +
                                  5.0 / 9.0 * U(w, b_x, mid + node));
  return integral / step_s;
}

PlanSamples SamplePlan(const AvoidanceProblem& p, const Vector4d& s_t0, const FlownLaw& law,
                       const Vector4d& s_end, const std::function<double(double)>& y_m, int samples,
                       int draw_every) {
  // sampled densely for the closest approach (a tangency is a local minimum only: the free motion
  // after it may come back into the zone), every draw_every-th sample kept for drawing
  const double w = p.omega_rad_s, period_s = p.period_s;
  const double tau_end = law.end_s - law.start_s;
  Vector8d z;
  Matrix8d step;
  if (law.optimal) {
    z << s_t0, -2.0 * InPlaneTransition(w, law.optimal->tau_s).transpose() * law.optimal->nu;
    step = StateCostateStep(w, p.b_x_mps2, period_s / samples);
  }
  PlanSamples out;
  out.min_distance_m = std::numeric_limits<double>::infinity();
  double after_min_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= samples; ++k) {
    const double sigma = period_s * k / samples;
    Vector4d s;
    if (!law.optimal) {
      s = LinearLawState(p, s_t0, law.u0, tau_end, sigma);
    } else if (sigma <= tau_end) {
      s = z.head<4>();
    } else {
      s = InPlaneTransition(w, sigma - tau_end) * s_end;
    }
    if (law.optimal) z = step * z;
    const double d = InPlaneDistance(s);
    if (d < out.min_distance_m) out.min_distance_m = d, out.min_distance_sigma_s = sigma;
    if (sigma > tau_end + 0.5 * period_s / samples) after_min_m = std::min(after_min_m, d);
    if (k % draw_every == 0) out.path_O.emplace_back(s(0), y_m(sigma), s(2));
  }
  out.reenters_zone = after_min_m < p.zone_radius_m * (1.0 - 1e-6);
  return out;
}

FlownLaw AvoidanceReport::Law() const {
  FlownLaw law;
  if (!flies()) return law;
  law.flies = true;
  law.start_s = start_time_s;
  law.end_s = EndTimeS();
  law.u0 = linear->u0;
  if (fly_optimal) law.optimal = optimal_free_t->control;
  return law;
}

double AvoidanceReport::EndTimeS() const {
  if (!flies()) return start_time_s;
  return fly_optimal ? start_time_s + optimal_free_t->control.tau_s : linear->tangency_time_s;
}

AvoidanceReport PlanAvoidance(double w, double period_s, double b_x, double radius_m,
                              const Vector6d& rel0, const AvoidanceSettings& settings) {
  AvoidanceReport r;
  r.zone_radius_m = radius_m;
  r.lead_orbits = settings.lead_orbits;
  r.fly_optimal = settings.fly_optimal;
  r.prediction = PredictFreeMotion(rel0, w, radius_m, period_s);
  const Vector6d c = HcwConstantsFromState(rel0, w);
  auto free_at = [&](double t) { return Eigen::Vector3d(HcwFreeMotion(c, w, t).head<3>()); };
  if (!r.prediction.entered) return r;
  r.entry_point_O = free_at(r.prediction.entry_time_s);

  AvoidanceProblem p;
  p.omega_rad_s = w;
  p.period_s = period_s;
  p.b_x_mps2 = b_x;
  p.zone_radius_m = radius_m;
  p.rel0_O = rel0;
  p.entry_time_s = r.prediction.entry_time_s;
  p.t0_s = p.entry_time_s - settings.lead_orbits * period_s;
  if (p.t0_s < 0.0) p.t0_s = 0.0, r.lead_clamped = true;
  p.window_s = period_s;
  r.start_time_s = p.t0_s;
  r.start_point_O = free_at(p.t0_s);
  r.linear = PlanLinearLaw(p, settings.root_choice);
  if (!r.linear->realisable) return r;

  const LinearLawPlan& lin = *r.linear;
  const Vector4d s_t0 = InPlaneOf(HcwTransition(w, p.t0_s) * rel0);
  const double tau_linear = lin.tangency_time_s - p.t0_s;
  r.optimal_fixed_t = MinimumEnergyControl(p, s_t0, lin.s_T, tau_linear);
  r.optimal_free_t = PlanOptimalFreeTime(p, s_t0, lin.s_T, tau_linear);
  const Vector6d free_T = HcwFreeMotion(c, w, lin.tangency_time_s);
  r.tangency_state_O << lin.s_T(0), free_T(1), lin.s_T(2), lin.s_T(1), free_T(4), lin.s_T(3);
  r.tangency_point_O = r.tangency_state_O.head<3>();

  // the flown plan from t0 over one orbit: the controlled arc, then free motion
  const PlanSamples samples = SamplePlan(p, s_t0, r.Law(), lin.s_T, [&](double sigma) { return free_at(p.t0_s + sigma).y(); });
  r.planned_min_distance_m = samples.min_distance_m;
  r.planned_min_distance_time_s = p.t0_s + samples.min_distance_sigma_s;
  r.planned_path_O = samples.path_O;
  r.planned_reenters_zone = samples.reenters_zone;
  return r;
}

}  // namespace aeroform
