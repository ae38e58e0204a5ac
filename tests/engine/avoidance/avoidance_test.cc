// Collision avoidance (models.md §4) against independent derivations: numerical integration of
// the in-plane HCW equations, finite differences, quadrature, and the tangency conditions.
#include "engine/avoidance/avoidance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "engine/core/units.h"
#include "engine/core/zone.h"

namespace aeroform {
namespace {

// the thesis' example on its V = 7.69 km/s orbit (models.md §4.2)
struct Thesis {
  double mu = 3.986004418e14, v = 7690.0;
  double r0 = mu / (v * v);
  double w = std::sqrt(mu / (r0 * r0 * r0));
  double period = 2.0 * kPi / w;
  double b_x = -1e-11 * v * v * 0.6 / 26.0 * 0.9;  // −ρ(1−ε)V²S/m
  double radius = ZoneRadiusProfile(InitialErrorCovariance(0.01, 1e-4), w,
                                    std::sqrt(ChiSquare6Quantile(1e-6)), period, 1.0)
                      .max_radius_m;
  Vector6d x0 = (Vector6d() << -45.0, 0.0, -48.0, 0.1, 0.0, 0.0).finished();

  AvoidanceProblem Problem(double lead_orbits) const {
    const FreePrediction f = PredictFreeMotion(x0, w, radius, period);
    AvoidanceProblem p;
    p.omega_rad_s = w;
    p.period_s = period;
    p.b_x_mps2 = b_x;
    p.zone_radius_m = radius;
    p.rel0_O = x0;
    p.entry_time_s = f.entry_time_s;
    p.t0_s = f.entry_time_s - lead_orbits * period;
    p.window_s = period;
    return p;
  }
  Vector4d StateAt(double t) const { return InPlaneOf(HcwTransition(w, t) * x0); }
};

// RK4 on s' = A s + b(σ) with an along-track force a(σ), m/s², from s at σ = 0 to σ = sigma.
Vector4d Integrate(double w, Vector4d s, const std::function<double(double)>& a, double sigma,
                   double h = 0.25) {
  auto f = [&](double t, const Vector4d& x) {
    return Vector4d(x(1), -2.0 * w * x(3) + a(t), x(3), 2.0 * w * x(1) + 3.0 * w * w * x(2));
  };
  const int n = static_cast<int>(std::ceil(sigma / h));
  const double dt = sigma / n;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const Vector4d k1 = f(t, s), k2 = f(t + 0.5 * dt, s + 0.5 * dt * k1),
                   k3 = f(t + 0.5 * dt, s + 0.5 * dt * k2), k4 = f(t + dt, s + dt * k3);
    s += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return s;
}

TEST(Avoidance, ForceResponsesMatchNumericalIntegration) {
  const Thesis th;
  for (double sigma : {1.0, 100.0, 1500.0, 4000.0}) {
    const Vector4d c = Integrate(th.w, Vector4d::Zero(), [](double) { return 1.0; }, sigma);
    const Vector4d r = Integrate(th.w, Vector4d::Zero(), [](double t) { return t; }, sigma);
    EXPECT_LT((ConstantForceResponse(th.w, sigma) - c).norm(), 1e-9 * std::max(1.0, c.norm())) << sigma;
    EXPECT_LT((RampForceResponse(th.w, sigma) - r).norm(), 1e-9 * std::max(1.0, r.norm())) << sigma;
  }
}

TEST(Avoidance, LinearLawStateMatchesNumericalIntegration) {
  const Thesis th;
  const AvoidanceProblem p = th.Problem(0.3);
  const Vector4d s0 = th.StateAt(p.t0_s);
  const double u0 = -0.6, tau = 2000.0;
  for (double sigma : {300.0, 2000.0, 2600.0}) {
    const Vector4d expect = Integrate(
        th.w, s0, [&](double t) { return t < tau ? th.b_x * u0 * (1.0 - t / tau) : 0.0; }, sigma, 0.125);
    EXPECT_LT((LinearLawState(p, s0, u0, tau, sigma) - expect).norm(), 1e-8) << sigma;
  }
}

TEST(Avoidance, TangencyJacobianMatchesFiniteDifferences) {
  const Thesis th;
  const AvoidanceProblem p = th.Problem(0.3);
  for (const auto& [u0, t_T] : {std::pair{0.0, p.entry_time_s}, std::pair{-0.7, 4000.0}, std::pair{0.4, 4500.0}}) {
    const TangencyResidual r = LinearLawTangency(p, u0, t_T);
    const double du = 1e-6, dt = 1e-3;
    const Eigen::Vector2d d_u0 =
        (LinearLawTangency(p, u0 + du, t_T).f - LinearLawTangency(p, u0 - du, t_T).f) / (2 * du);
    const Eigen::Vector2d d_t =
        (LinearLawTangency(p, u0, t_T + dt).f - LinearLawTangency(p, u0, t_T - dt).f) / (2 * dt);
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(r.jacobian(i, 0), d_u0(i), 1e-6 * std::max(1.0, std::abs(d_u0(i)))) << u0;
      EXPECT_NEAR(r.jacobian(i, 1), d_t(i), 1e-6 * std::max(1e-3, std::abs(d_t(i)))) << u0;
    }
  }
}

TEST(Avoidance, FreePredictionFindsTheFirstEntryAndTheClosestApproach) {
  const Thesis th;
  const FreePrediction f = PredictFreeMotion(th.x0, th.w, th.radius, th.period);
  ASSERT_TRUE(f.entered);
  const Vector6d c = HcwConstantsFromState(th.x0, th.w);
  auto d = [&](double t) {
    const Vector6d x = HcwFreeMotion(c, th.w, t);
    return std::hypot(x(0), x(2));
  };
  EXPECT_NEAR(d(f.entry_time_s), th.radius, 1e-9);
  for (double t = 0.0; t < f.entry_time_s - 1e-6; t += 0.5) EXPECT_GT(d(t), th.radius) << t;
  for (double t = 0.0; t <= th.period; t += 0.5) EXPECT_GE(d(t), f.closest_approach_m - 1e-9) << t;
  EXPECT_NEAR(d(f.closest_approach_time_s), f.closest_approach_m, 1e-12);

  // on h = 340 km above 6371 km the same start misses the zone
  const double r0 = 6711e3, w = std::sqrt(th.mu / (r0 * r0 * r0));
  const FreePrediction miss = PredictFreeMotion(th.x0, w, th.radius, 2.0 * kPi / w);
  EXPECT_FALSE(miss.entered);
  EXPECT_GT(miss.closest_approach_m, th.radius);
}

TEST(Avoidance, LinearLawMeetsTheTangencyConditionsAndIsAdmissible) {
  const Thesis th;
  const AvoidanceProblem p = th.Problem(0.3);
  const LinearLawPlan plan = PlanLinearLaw(p);
  ASSERT_TRUE(plan.realisable);
  EXPECT_GT(plan.tangency_time_s, p.t0_s);
  EXPECT_LE(std::abs(plan.u0), 1.0);
  // the end state by integration touches the circle tangentially
  const double tau = plan.tangency_time_s - p.t0_s;
  auto a = [&](double t) { return t < tau ? th.b_x * plan.u0 * (1.0 - t / tau) : 0.0; };
  const Vector4d s_T = Integrate(th.w, th.StateAt(p.t0_s), a, tau, 0.125);
  EXPECT_NEAR(std::hypot(s_T(0), s_T(2)), th.radius, 1e-6);
  EXPECT_NEAR((s_T(0) * s_T(1) + s_T(2) * s_T(3)) / (th.radius * std::hypot(s_T(1), s_T(3))), 0.0, 1e-6);
  EXPECT_LT((s_T - plan.s_T).norm(), 1e-6);
  // reached from outside, no earlier crossing: the integrated arc stays out of the zone
  Vector4d s = th.StateAt(p.t0_s);
  for (double t = 0.0; t + 5.0 < tau; t += 5.0) {
    s = Integrate(th.w, s, [&](double q) { return a(t + q); }, 5.0, 0.25);
    EXPECT_GT(std::hypot(s(0), s(2)), th.radius - 1e-6) << t;
  }
  EXPECT_NEAR(plan.q, -plan.u0 * plan.u0 * tau / 3.0, 1e-9);
}

TEST(Avoidance, LateStartHasNoRealisableManoeuvre) {
  const Thesis th;
  const AvoidanceProblem p = th.Problem(0.05);
  const LinearLawPlan plan = PlanLinearLaw(p);
  EXPECT_FALSE(plan.realisable);
  ASSERT_TRUE(plan.required_abs_u0.has_value());
  EXPECT_GT(*plan.required_abs_u0, 1.0);
  // the roots exist (tangency is reachable) but every one needs |u0| > 1 or crosses the zone
  EXPECT_GT(plan.roots_found, 0);
}

TEST(Avoidance, GramianMatchesQuadrature) {
  const Thesis th;
  const double tau = 2300.0;
  const Vector4d b(0.0, th.b_x, 0.0, 0.0);
  // composite Simpson over 4000 intervals
  Matrix4d q = Matrix4d::Zero();
  const int n = 4000;
  for (int k = 0; k <= n; ++k) {
    const double r = tau * k / n;
    const Vector4d g = InPlaneTransition(th.w, r) * b;
    q += (k == 0 || k == n ? 1.0 : k % 2 ? 4.0 : 2.0) * g * g.transpose();
  }
  q *= tau / (3.0 * n);
  const Matrix4d w = InPlaneGramian(th.w, th.b_x, tau);
  EXPECT_LT((w - q).norm(), 1e-9 * q.norm());
}

TEST(Avoidance, OptimalControlMeetsItsBoundaryConditionsAndContainsTheLinearLaw) {
  const Thesis th;
  const AvoidanceProblem p = th.Problem(0.3);
  const LinearLawPlan lin = PlanLinearLaw(p);
  ASSERT_TRUE(lin.realisable);
  const Vector4d s0 = th.StateAt(p.t0_s);
  const double tau = lin.tangency_time_s - p.t0_s;
  for (const double t : {tau, 0.9 * tau, 1.02 * tau}) {
    const OptimalControl oc = MinimumEnergyControl(p, s0, lin.s_T, t);
    const Vector4d end =
        Integrate(th.w, s0, [&](double q) { return th.b_x * oc.U(th.w, th.b_x, q); }, t, 0.125);
    EXPECT_LT((end - lin.s_T).norm(), 1e-6) << t;
    // ∫u² by Simpson equals the Gramian's cost
    double cost = 0.0;
    const int n = 2000;
    for (int k = 0; k <= n; ++k) {
      const double uk = oc.U(th.w, th.b_x, t * k / n);
      cost += (k == 0 || k == n ? 1.0 : k % 2 ? 4.0 : 2.0) * uk * uk;
    }
    EXPECT_NEAR(cost * t / (3.0 * n), oc.cost_s, 1e-6 * oc.cost_s) << t;
  }
  // for the linear law's own T the optimum is the linear law
  const OptimalControl same = MinimumEnergyControl(p, s0, lin.s_T, tau);
  EXPECT_NEAR(-same.cost_s, lin.q, 1e-6 * std::abs(lin.q));
  for (double sigma = 0.0; sigma <= tau; sigma += tau / 50) {
    EXPECT_NEAR(same.U(th.w, th.b_x, sigma), lin.u0 * (1.0 - sigma / tau), 1e-6) << sigma;
  }
}

TEST(Avoidance, HamiltonianIsMinusTheSlopeOfTheCost) {
  const Thesis th;
  const AvoidanceProblem p = th.Problem(0.3);
  const LinearLawPlan lin = PlanLinearLaw(p);
  const Vector4d s0 = th.StateAt(p.t0_s);
  for (double tau : {1800.0, 2300.0, 3000.0}) {
    const double h = 1e-2;
    const double slope = (MinimumEnergyControl(p, s0, lin.s_T, tau + h).cost_s -
                          MinimumEnergyControl(p, s0, lin.s_T, tau - h).cost_s) / (2 * h);
    const double hamiltonian = MinimumEnergyControl(p, s0, lin.s_T, tau).hamiltonian;
    EXPECT_NEAR(-hamiltonian, slope, 1e-5 * std::max(1.0, std::abs(slope))) << tau;
  }
}

TEST(Avoidance, FreeTimeOptimumIsNeverWorseThanTheLinearLaw) {
  const Thesis th;
  for (double lead : {0.3, 0.4, 0.5}) {
    const AvoidanceProblem p = th.Problem(lead);
    const LinearLawPlan lin = PlanLinearLaw(p);
    ASSERT_TRUE(lin.realisable) << lead;
    const Vector4d s0 = th.StateAt(p.t0_s);
    const FreeTimeOptimum opt = PlanOptimalFreeTime(p, s0, lin.s_T, lin.tangency_time_s - p.t0_s);
    EXPECT_TRUE(opt.control.admissible) << lead;
    EXPECT_GE(-opt.control.cost_s, lin.q - 1e-9 * std::abs(lin.q)) << lead;
    if (!opt.constrained) {
      EXPECT_NEAR(opt.control.hamiltonian, 0.0, 1e-6) << lead;
    }
  }
}

TEST(Avoidance, ReportSamplesTheFlownPlan) {
  const Thesis th;
  const AvoidanceReport r = PlanAvoidance(th.w, th.period, th.b_x, th.radius, th.x0, {0.3, false});
  ASSERT_TRUE(r.flies());
  EXPECT_DOUBLE_EQ(r.PlannedU(th.w, th.b_x, r.start_time_s - 1.0), 0.0);
  EXPECT_DOUBLE_EQ(r.PlannedU(th.w, th.b_x, r.start_time_s), r.linear->u0);
  EXPECT_DOUBLE_EQ(r.PlannedU(th.w, th.b_x, r.linear->tangency_time_s + 1.0), 0.0);
  // the tangency is the closest point of the controlled arc; the plan's minimum is not above it
  EXPECT_LE(r.planned_min_distance_m, th.radius + 1e-9);
  EXPECT_NEAR(r.tangency_state_O.head<3>().norm(), th.radius, 1e-6);  // y stays 0 here
}

}  // namespace
}  // namespace aeroform
