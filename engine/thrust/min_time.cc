#include "engine/thrust/min_time.h"

#include <Eigen/LU>
#include <algorithm>
#include <optional>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "engine/core/units.h"

namespace aeroform {
namespace {

// 8-point Gauss–Legendre nodes and weights on [−1, 1], by Newton on the Legendre polynomial
// (computed, so that no digit of a table can be mistyped)
struct GaussLegendre8 {
  double x[8], w[8];
  GaussLegendre8() {
    constexpr int n = 8;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(3.14159265358979323846 * (i + 0.75) / (n + 0.5)), dp = 0.0;
      for (int it = 0; it < 100; ++it) {
        double p0 = 1.0, p1 = z;
        for (int k = 2; k <= n; ++k) {
          const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
          p0 = p1, p1 = p2;
        }
        dp = n * (z * p1 - p0) / (z * z - 1.0);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-16) break;
      }
      x[i] = -z;
      w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
    }
  }
};
const GaussLegendre8 kGauss;
constexpr double kPanel = 0.5;   // quadrature panel length (the costate turns once per 2π)
constexpr double kTMax = 1e4;    // no stage of [C] comes near

// The stage's variables and controls.
struct Shape {
  std::vector<int> states, controls;
  int n() const { return static_cast<int>(states.size()); }
  int m() const { return static_cast<int>(controls.size()); }
};

Shape ShapeOf(ThrustStage stage) {
  switch (stage) {
    case ThrustStage::kJoint: return {{0, 1, 2, 3, 4, 5}, {0, 1, 2}};
    case ThrustStage::kLongitudinal: return {{0, 1, 2, 3}, {0, 1}};
    case ThrustStage::kLateral: return {{4, 5}, {2}};
  }
  return {};
}

// Bᵀψ of the stage's controls only, and the unit thrust along it (zero where it vanishes).
Eigen::Vector3d StageSwitching(const Shape& sh, const ThrustState& psi) {
  const Eigen::Vector3d v = ThrustSwitching(psi);
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  for (int k : sh.controls) out(k) = v(k);
  return out;
}

Eigen::Vector3d StageDirection(const Shape& sh, const ThrustState& psi) {
  const Eigen::Vector3d v = StageSwitching(sh, psi);
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

Eigen::VectorXd Restrict(const Shape& sh, const ThrustState& x) {
  Eigen::VectorXd r(sh.n());
  for (int i = 0; i < sh.n(); ++i) r(i) = x(sh.states[static_cast<size_t>(i)]);
  return r;
}

ThrustState Embed(const Shape& sh, const Eigen::VectorXd& r) {
  ThrustState x = ThrustState::Zero();
  for (int i = 0; i < sh.n(); ++i) x(sh.states[static_cast<size_t>(i)]) = r(i);
  return x;
}

// J(s) = Φ(−s) B of the stage: v(s) = J(s)ᵀ η is the switching function.
Eigen::MatrixXd Columns(const Shape& sh, double s) {
  static const Eigen::Matrix<double, 6, 3> b = ThrustInputMatrix();
  Eigen::MatrixXd j(sh.n(), sh.m());
  for (int k = 0; k < sh.m(); ++k) {
    const ThrustState col = ThrustFreeMotion(b.col(sh.controls[static_cast<size_t>(k)]), -s);
    j.col(k) = Restrict(sh, col);
  }
  return j;
}

// x(η, T) = ∫₀ᵀ J w ds with w = v/|v|, h = ∫|v|, and ∂x/∂η: the integrals over [0, T].
struct Pass {
  Eigen::VectorXd x;
  Eigen::MatrixXd dx_deta;
  double h = 0.0;
};

// Times in (a, b) where the scalar switching function changes sign (one control only).
void SignChanges(const Shape& sh, const Eigen::VectorXd& eta, double a, double b, std::vector<double>& out) {
  auto v = [&](double s) { return (Columns(sh, s).transpose() * eta)(0); };
  double fa = v(a);
  const double fb = v(b);
  if (fa == 0.0 || fa * fb >= 0.0) return;
  double lo = a, hi = b;
  for (int i = 0; i < 80 && hi - lo > 1e-15 * std::max(1.0, hi); ++i) {
    const double mid = 0.5 * (lo + hi), fm = v(mid);
    if ((fm < 0.0) == (fa < 0.0)) lo = mid, fa = fm; else hi = mid;
  }
  out.push_back(0.5 * (lo + hi));
}

// The segments [0, T] is cut into: panels, and for one control also at the switches.
std::vector<double> Breaks(const Shape& sh, const Eigen::VectorXd& eta, double t, std::vector<double>* switches) {
  std::vector<double> cuts = {0.0};
  const int panels = std::max(1, static_cast<int>(std::ceil(t / kPanel)));
  for (int p = 1; p <= panels; ++p) {
    const double a = t * (p - 1) / panels, b = t * p / panels;
    if (sh.m() == 1) {
      std::vector<double> z;
      SignChanges(sh, eta, a, b, z);
      for (double s : z) {
        cuts.push_back(s);
        if (switches) switches->push_back(s);
      }
    }
    cuts.push_back(b);
  }
  return cuts;
}

// ∫ over [a, b] of (J w, |v|) by 8-point Gauss–Legendre.
Eigen::VectorXd GaussPiece(const Shape& sh, const Eigen::VectorXd& eta, double a, double b) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(sh.n() + 1);
  const double half = 0.5 * (b - a);
  for (int q = 0; q < 8; ++q) {
    const double s = a + half * (1.0 + kGauss.x[q]);
    const Eigen::MatrixXd j = Columns(sh, s);
    const Eigen::VectorXd v = j.transpose() * eta;
    const double speed = v.norm();
    if (speed == 0.0) continue;
    sum.head(sh.n()) += half * kGauss.w[q] * (j * v / speed);
    sum(sh.n()) += half * kGauss.w[q] * speed;
  }
  return sum;
}

// [a, b] split until halving changes the integrals by less than `density` per unit length: where
// |v| nearly vanishes the thrust turns over very short times, and a fixed panel would miss it.
void Refine(const Shape& sh, const Eigen::VectorXd& eta, double a, double b, const Eigen::VectorXd& whole,
            double density, int depth, std::vector<double>& cuts) {
  const double mid = 0.5 * (a + b);
  const Eigen::VectorXd left = GaussPiece(sh, eta, a, mid), right = GaussPiece(sh, eta, mid, b);
  const double change = (left + right - whole).cwiseAbs().maxCoeff();
  // (a change at the round-off of the values themselves cannot be refined away)
  const double round_off = 1e-15 * (left.cwiseAbs() + right.cwiseAbs()).maxCoeff();
  if (depth >= 24 || change <= std::max(density * (b - a), round_off)) {
    cuts.push_back(b);
    return;
  }
  Refine(sh, eta, a, mid, left, density, depth + 1, cuts);
  Refine(sh, eta, mid, b, right, density, depth + 1, cuts);
}

// The error per unit time that keeps the whole integral to 1e-13 of the state over [0, t].
double Density(const Eigen::VectorXd& x0, double t) { return 1e-13 * std::max(1.0, x0.norm()) / std::max(1.0, t); }

// The pieces of [0, t] on which Gauss–Legendre is accurate (cuts include 0 and t).
std::vector<double> Pieces(const Shape& sh, const Eigen::VectorXd& eta, double t, double density,
                           std::vector<double>* switches) {
  const std::vector<double> coarse = Breaks(sh, eta, t, switches);
  std::vector<double> cuts = {coarse.front()};
  for (size_t c = 1; c < coarse.size(); ++c) {
    if (coarse[c] <= coarse[c - 1]) continue;
    Refine(sh, eta, coarse[c - 1], coarse[c], GaussPiece(sh, eta, coarse[c - 1], coarse[c]), density, 0, cuts);
  }
  return cuts;
}

Pass Integrate(const Shape& sh, const Eigen::VectorXd& eta, double t, double density, bool jacobian) {
  Pass p;
  p.x = Eigen::VectorXd::Zero(sh.n());
  if (jacobian) p.dx_deta = Eigen::MatrixXd::Zero(sh.n(), sh.n());
  std::vector<double> switches;
  const std::vector<double> cuts = Pieces(sh, eta, t, density, &switches);
  for (size_t c = 1; c < cuts.size(); ++c) {
    const double a = cuts[c - 1], b = cuts[c], half = 0.5 * (b - a);
    if (half <= 0.0) continue;
    for (int q = 0; q < 8; ++q) {
      const double s = a + half * (1.0 + kGauss.x[q]), wq = half * kGauss.w[q];
      const Eigen::MatrixXd j = Columns(sh, s);
      const Eigen::VectorXd v = j.transpose() * eta;
      const double speed = v.norm();
      if (speed == 0.0) continue;
      const Eigen::VectorXd w = v / speed;
      p.x += wq * (j * w);
      p.h += wq * speed;
      if (jacobian && sh.m() > 1) {
        const Eigen::MatrixXd proj = Eigen::MatrixXd::Identity(sh.m(), sh.m()) - w * w.transpose();
        p.dx_deta += (wq / speed) * (j * proj * j.transpose());
      }
    }
  }
  if (jacobian && sh.m() == 1) {
    // sign(v) moves with η only at its zeros: each adds 2 J Jᵀ / |v'|
    for (double s : switches) {
      const double d = 1e-6;
      const double slope = ((Columns(sh, s + d).transpose() * eta)(0) - (Columns(sh, s - d).transpose() * eta)(0)) / (2 * d);
      const Eigen::VectorXd j = Columns(sh, s).col(0);
      if (slope != 0.0) p.dx_deta += (2.0 / std::abs(slope)) * (j * j.transpose());
    }
  }
  return p;
}

// T(η): where the support function h(η, T) reaches ηᵀX0 (h grows with T); 0 if ηᵀX0 ≤ 0; at
// most t_cap (a direction whose h grows slowly need not be followed far: it is not the optimum's).
double TimeOf(const Shape& sh, const Eigen::VectorXd& eta, const Eigen::VectorXd& x0, double t_cap = kTMax) {
  const double target = eta.dot(x0);
  if (target <= 0.0) return 0.0;
  const int n = sh.n();
  double a = 0.0, h = 0.0;
  while (a < t_cap) {
    std::vector<double> coarse = {a};
    if (sh.m() == 1) SignChanges(sh, eta, a, a + kPanel, coarse);
    coarse.push_back(a + kPanel);
    std::vector<double> cuts = {a};
    for (size_t c = 1; c < coarse.size(); ++c) {
      Refine(sh, eta, coarse[c - 1], coarse[c], GaussPiece(sh, eta, coarse[c - 1], coarse[c]), 1e-12 * std::max(1.0, x0.norm()), 0, cuts);
    }
    for (size_t c = 1; c < cuts.size(); ++c) {
      const double piece = GaussPiece(sh, eta, cuts[c - 1], cuts[c])(n);
      if (h + piece >= target) {
        // inside this piece: bisect on the partial integral
        double lo = cuts[c - 1], hi = cuts[c];
        for (int i = 0; i < 100 && hi - lo > 1e-15 * std::max(1.0, hi); ++i) {
          const double mid = 0.5 * (lo + hi);
          if (h + GaussPiece(sh, eta, cuts[c - 1], mid)(n) < target) lo = mid; else hi = mid;
        }
        return 0.5 * (lo + hi);
      }
      h += piece;
    }
    a += kPanel;
  }
  return t_cap;
}

// The residual of the shooting equations in integral form: x(η, T) − X0 and (|η|² − 1)/2.
Eigen::VectorXd Residual(const Shape& sh, const Eigen::VectorXd& eta, double t, const Eigen::VectorXd& x0) {
  Eigen::VectorXd f(sh.n() + 1);
  f << Integrate(sh, eta, t, Density(x0, t), false).x - x0, 0.5 * (eta.squaredNorm() - 1.0);
  return f;
}

// RK4 of state and costate from (x0, ψ0) over [0, t_f], cut at the switches: the checks.
void Verify(const Shape& sh, ThrustStage stage, const ThrustState& x0, MinTimeSolution& sol) {
  const Eigen::Matrix<double, 6, 6> a = ThrustSystemMatrix();
  const Eigen::Matrix<double, 6, 3> b = ThrustInputMatrix();
  auto direction = [&](const ThrustState& psi) { return StageDirection(sh, psi); };
  using Pair = Eigen::Matrix<double, 12, 1>;
  // a single control is constant between its switches: each segment takes the sign of its middle
  // (evaluating the sign at a switch itself would pick either side)
  std::optional<Eigen::Vector3d> held;
  auto control = [&](const ThrustState& psi) { return held ? *held : direction(psi); };
  auto rhs = [&](const Pair& y) {
    const ThrustState x = y.head<6>(), psi = y.tail<6>();
    Pair d;
    d << a * x + b * control(psi), -a.transpose() * psi;
    return d;
  };
  auto turn_rate = [&](const ThrustState& psi) {
    // |du/dt| = |v' − u (u·v')| / |v| with v' = Bᵀψ' (masked)
    const Eigen::Vector3d v = StageSwitching(sh, psi), u = direction(psi);
    const Eigen::Vector3d dv = StageSwitching(sh, -a.transpose() * psi);
    return v.norm() > 0.0 ? (dv - u * u.dot(dv)).norm() / v.norm() : 0.0;
  };
  std::vector<double> cuts = {0.0};
  if (sh.m() == 1) {
    std::vector<double> sw;
    Breaks(sh, Restrict(sh, -sol.psi0), sol.t_f, &sw);
    cuts.insert(cuts.end(), sw.begin(), sw.end());
  }
  cuts.push_back(sol.t_f);
  Pair y;
  y << x0, sol.psi0;
  double max_h = 0.0, max_law = 0.0, max_rate = 0.0;
  auto check = [&](double t, const Pair& at) {
    const ThrustState x = at.head<6>(), psi = at.tail<6>();
    const Eigen::Vector3d u = control(psi);
    max_h = std::max(max_h, std::abs(psi.dot(a * x + b * u) - 1.0));
    // the closed-form programme against the direction of the integrated costate
    max_law = std::max(max_law, (ThrustControlAt(stage, sol.psi0, t) - direction(psi)).norm());
    if (sh.m() > 1) max_rate = std::max(max_rate, turn_rate(psi));
  };
  for (size_t c = 1; c < cuts.size(); ++c) {
    const double t0 = cuts[c - 1], t1 = cuts[c];
    if (t1 <= t0) continue;
    held.reset();
    if (sh.m() == 1) held = ThrustControlAt(stage, sol.psi0, 0.5 * (t0 + t1));
    double t = t0;
    while (t < t1) {
      // steps that turn the thrust by at most 1e-3 rad: short where it flips quickly
      const double rate = sh.m() > 1 ? turn_rate(y.tail<6>()) : 0.0;
      const double h = std::min({2e-3, 1e-3 / std::max(rate, 1e-12), t1 - t});
      const Pair k1 = rhs(y), k2 = rhs(y + 0.5 * h * k1), k3 = rhs(y + 0.5 * h * k2), k4 = rhs(y + h * k3);
      y += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      t = t1 - t <= h ? t1 : t + h;
      if (t < t1) check(t, y);
    }
  }
  sol.final_residual = Restrict(sh, y.head<6>()).norm();
  sol.max_abs_hamiltonian = max_h;
  sol.max_thrust_law_error = max_law;
  sol.max_turn_rate_deg = RadToDeg(max_rate);
}

}  // namespace

Eigen::Vector3d ThrustControlAt(ThrustStage stage, const ThrustState& psi0, double t) {
  return StageDirection(ShapeOf(stage), ThrustCostate(psi0, t));
}

namespace {

// Neustadt's ascent over directions η from the start (η, t): T(η) ≤ T* everywhere with equality at
// the optimum, so a step is taken only where T grows. ∇T = −(x − X0)/|v(T)|; the direction is the
// Newton one of the tangent-space system (∂x/∂η + ∂x/∂T ∇Tᵀ) d = σ ∇T, or the gradient where that
// fails. Stops in Newton's basin, or where no step improves T.
void Ascend(const Shape& sh, const Eigen::VectorXd& x0, Eigen::VectorXd& eta, double& t, int& iterations) {
  const int n = sh.n();
  double gradient_step = 1e-3;
  for (; iterations < 200; ++iterations) {
    const Pass p = Integrate(sh, eta, t, Density(x0, t), true);
    const Eigen::MatrixXd j_t = Columns(sh, t);
    const Eigen::VectorXd v_t = j_t.transpose() * eta;
    const double sigma = std::max(v_t.norm(), 1e-12);
    if ((p.x - x0).norm() < 1e-6 * x0.norm()) break;  // Newton's basin
    Eigen::VectorXd g = -(p.x - x0) / sigma;
    g -= eta * eta.dot(g);
    const Eigen::VectorXd x_t = j_t * (v_t / sigma);
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + 1, n + 1);
    k.topLeftCorner(n, n) = (p.dx_deta + x_t * g.transpose()) / sigma;
    k.topRightCorner(n, 1) = eta;
    k.bottomLeftCorner(1, n) = eta.transpose();
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n + 1);
    rhs.head(n) = g;
    Eigen::VectorXd d = k.fullPivLu().solve(rhs).head(n);
    bool improved = false;
    const double cap = 4.0 * t + 10.0;
    for (double alpha = 1.0; alpha > 1e-4 && !improved && d.allFinite(); alpha *= 0.5) {
      const Eigen::VectorXd next = (eta + alpha * d).normalized();
      const double t_next = TimeOf(sh, next, x0, cap);
      if (t_next > t) eta = next, t = t_next, improved = true;
    }
    for (int tries = 0; tries < 40 && !improved; ++tries) {
      const Eigen::VectorXd next = (eta + gradient_step * g).normalized();
      const double t_next = TimeOf(sh, next, x0, cap);
      if (t_next > t) {
        eta = next, t = t_next, improved = true;
        gradient_step *= 2.0;
      } else {
        gradient_step *= 0.5;
      }
    }
    if (!improved) break;
  }
}

// Newton on x(η, T) = X0, |η| = 1, with a backtracking line search; one step past the tolerance
// measures how far t_f still moves (sol.t_f_last_step). Returns the final residual's norm.
double Shoot(const Shape& sh, const Eigen::VectorXd& x0, Eigen::VectorXd& eta, double& t, MinTimeSolution& sol) {
  const int n = sh.n();
  double norm = Residual(sh, eta, t, x0).norm();
  bool converged = false;
  for (; sol.newton_iterations < 60; ++sol.newton_iterations) {
    if (converged) break;
    converged = norm < 1e-11 * std::max(1.0, x0.norm());
    const Pass p = Integrate(sh, eta, t, Density(x0, t), true);
    const Eigen::MatrixXd j_t = Columns(sh, t);
    const Eigen::VectorXd v_t = j_t.transpose() * eta;
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(n + 1, n + 1);
    jac.topLeftCorner(n, n) = p.dx_deta;
    jac.topRightCorner(n, 1) = v_t.norm() > 0.0 ? Eigen::VectorXd(j_t * v_t.normalized()) : Eigen::VectorXd::Zero(n);
    jac.bottomLeftCorner(1, n) = eta.transpose();
    Eigen::VectorXd f(n + 1);
    f << p.x - x0, 0.5 * (eta.squaredNorm() - 1.0);
    const Eigen::VectorXd dz = -jac.fullPivLu().solve(f);
    double lambda = 1.0;
    Eigen::VectorXd eta_try;
    double t_try = t, norm_try = norm;
    for (; lambda > 1e-8; lambda *= 0.5) {
      eta_try = eta + lambda * dz.head(n);
      t_try = std::max(0.0, t + lambda * dz(n));
      norm_try = Residual(sh, eta_try, t_try, x0).norm();
      if (norm_try < (1.0 - 1e-4 * lambda) * norm) break;
    }
    if (lambda <= 1e-8) {
      // no decrease left: at the tolerance already, that is convergence
      if (converged) sol.t_f_last_step = std::abs(lambda * dz(n));
      break;
    }
    sol.t_f_last_step = std::abs(t_try - t);
    eta = eta_try, t = t_try, norm = norm_try;
  }
  return norm;
}

// The costate of the maximum principle, ψ0 = −cη with c from H(0) = 0 (u0 = −w(0)), and the checks.
void Conclude(const Shape& sh, ThrustStage stage, const ThrustState& x0_full, const Eigen::VectorXd& eta, double t,
              MinTimeSolution& sol) {
  const ThrustState eta_full = Embed(sh, eta);
  const Eigen::VectorXd v0 = Columns(sh, 0.0).transpose() * eta;
  const double denom = v0.norm() - eta_full.dot(ThrustSystemMatrix() * x0_full);
  if (!(denom > 0.0)) {
    sol.message = "H(0) = 0 cannot be met with a positive costate scale";
    return;
  }
  sol.psi0 = -eta_full / denom;
  sol.t_f = t;
  Verify(sh, stage, x0_full, sol);
  sol.ok = sol.final_residual < 1e-8 && sol.max_abs_hamiltonian < 1e-8 && sol.t_f_last_step < 1e-6;
  if (!sol.ok) {
    char buf[200];
    std::snprintf(buf, sizeof buf, "verification failed: final residual %.3g, max |H| %.3g, last t_f step %.3g",
                  sol.final_residual, sol.max_abs_hamiltonian, sol.t_f_last_step);
    sol.message = buf;
  }
}

}  // namespace

MinTimeSolution SolveMinTime(ThrustStage stage, const ThrustState& x0_full) {
  // with one part already at the origin the joint problem is the other part's: its costate is
  // zero there, and a single lateral control must be treated as such (it switches)
  if (stage == ThrustStage::kJoint && x0_full.head<4>().isZero()) return SolveMinTime(ThrustStage::kLateral, x0_full);
  if (stage == ThrustStage::kJoint && x0_full.tail<2>().isZero()) return SolveMinTime(ThrustStage::kLongitudinal, x0_full);
  const Shape sh = ShapeOf(stage);
  const Eigen::VectorXd x0 = Restrict(sh, x0_full);
  MinTimeSolution sol;
  if (x0.norm() == 0.0) {
    sol.ok = true;  // already there
    return sol;
  }
  Eigen::VectorXd eta = x0.normalized();
  double t = TimeOf(sh, eta, x0);
  Ascend(sh, x0, eta, t, sol.ascent_iterations);
  const double norm = Shoot(sh, x0, eta, t, sol);
  if (!(norm < 1e-9 * std::max(1.0, x0.norm()))) {
    char buf[120];
    std::snprintf(buf, sizeof buf, "the shooting equations did not converge (residual %.3g)", norm);
    sol.message = buf;
    return sol;
  }
  Conclude(sh, stage, x0_full, eta, t, sol);
  return sol;
}

ThrustSolutions SolveBothSchemes(const ThrustState& x0) {
  ThrustSolutions s;
  s.joint = SolveMinTime(ThrustStage::kJoint, x0);
  s.longitudinal = SolveMinTime(ThrustStage::kLongitudinal, x0);
  // β = 0 leaves the lateral oscillation to turn freely over the longitudinal stage
  s.lateral_start = ThrustFreeMotion(x0, s.longitudinal.t_f);
  for (int i = 0; i < 4; ++i) s.lateral_start(i) = 0.0;
  s.lateral = SolveMinTime(ThrustStage::kLateral, s.lateral_start);
  return s;
}

}  // namespace aeroform
