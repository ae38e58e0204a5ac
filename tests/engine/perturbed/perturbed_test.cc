// The perturbed truth model (models.md §6) against conservation laws, the analytic J2 nodal
// regression, HCW to first order, finite differences, and its own inverse.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "engine/core/sim.h"
#include "engine/core/units.h"
#include "engine/output/telemetry.h"
#include "engine/perturbed/cvode.h"
#include "engine/perturbed/orbit.h"
#include "engine/perturbed/perturbed.h"
#include "engine/scene/scene.h"

namespace aeroform {
namespace {

constexpr double kMu = 3.986004418e14;
constexpr double kR1 = 6718e3;

std::shared_ptr<const Model> Compile(const std::string& toml) {
  const auto parsed = ParseScene(toml, "test.toml", {});
  EXPECT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto model = CompileScene(*parsed.value);
  EXPECT_TRUE(model.ok()) << FormatAll(model.diagnostics);
  return model.ok() ? *model.value : nullptr;
}

// A perturbed scene: gravity only unless `extra` says otherwise.
std::string Scene(const std::string& extra) {
  return "[physics]\nmodel = \"perturbed\"\n" + extra;
}

// Runs to the end and returns the final state.
State RunToEnd(const Model& m) {
  RunObserver none;
  const RunResult r = aeroform::Run(m, none, false);
  EXPECT_EQ(r.status, RunResult::Status::kComplete) << r.error;
  return r.final_state;
}

TEST(Orbit, RelativeStateRoundTripsThroughInertial) {
  const Vector6d x1 = CircularOrbitState_I(kR1, kMu, DegToRad(51.7), 0.3, 1.1);
  Vector6d rel;
  rel << 120.0, -15.0, 40.0, 0.05, 0.011, -0.2;
  const Vector6d back = RelativeOfInertial(x1, InertialOfRelative(x1, rel));
  EXPECT_LT((back - rel).head<3>().norm(), 1e-8);
  EXPECT_LT((back - rel).tail<3>().norm(), 1e-11);
}

TEST(Orbit, RelativeVelocityIsTheRateOfTheRelativePositionInTheRotatingFrame) {
  // two circular orbits given in closed form; central differences of r(t) = G(R2 − R1)
  const double n1 = std::sqrt(kMu / (kR1 * kR1 * kR1));
  const double r2 = kR1 + 150.0, n2 = std::sqrt(kMu / (r2 * r2 * r2));
  auto states = [&](double t) {
    return std::pair{CircularOrbitState_I(kR1, kMu, 0.9, 0.2, n1 * t),
                     CircularOrbitState_I(r2, kMu, 0.9 + 1e-5, 0.2, n2 * t + 2e-5)};
  };
  for (double t : {0.0, 1000.0, 4000.0}) {
    const double h = 0.5;
    const auto [a1, a2] = states(t + h);
    const auto [b1, b2] = states(t - h);
    const Eigen::Vector3d rate =
        (RelativeOfInertial(a1, a2).head<3>() - RelativeOfInertial(b1, b2).head<3>()) / (2 * h);
    const auto [x1, x2] = states(t);
    EXPECT_LT((RelativeOfInertial(x1, x2).tail<3>() - rate).norm(), 1e-6) << t;
  }
}

TEST(Orbit, J2AccelerationIsTheGradientOfItsPotential) {
  // the J2 parts alone (with and without J2), so that the central term's round-off stays out
  const GravityParams g, central{g.mu_m3_s2, 0.0, g.radius_j2_m};
  const Eigen::Vector3d r(4.1e6, -2.3e6, 4.9e6);
  const Eigen::Vector3d a_j2 = GravityAccel_I(g, r) - GravityAccel_I(central, r);
  auto j2_energy = [&](const Eigen::Vector3d& p) {
    Vector6d x = Vector6d::Zero();
    x.head<3>() = p;
    return OrbitEnergy(g, x) - OrbitEnergy(central, x);
  };
  for (int k = 0; k < 3; ++k) {
    const double h = 10.0;
    const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(k);
    // the energy is kinetic minus the potential: its negative gradient is the acceleration
    const double grad = (j2_energy(r + e) - j2_energy(r - e)) / (2 * h);
    EXPECT_NEAR(-grad, a_j2(k), 1e-7 * a_j2.norm()) << k;
  }
  EXPECT_GT(a_j2.norm(), 1e-3 * GravityAccel_I(g, r).norm());  // J2 is there
}

TEST(Integrators, AFailingRightHandSideIsAnErrorWithItsReason) {
  Eigen::VectorXd y0(1), atol(1);
  y0 << 1.0;
  atol << 1e-12;
  const CvodeRhs rhs = [](double t, const double* y, double* ydot) {
    ydot[0] = -y[0];
    if (t > 2.0) return Status::Fail("beyond the table");
    return Status{};
  };
  // (ARKODE's global error is tens of times its local tolerance: 8e-9 over [0, 1] at 1e-10)
  const CvodeSettings settings{1e-12, atol, 100000};
  std::vector<std::unique_ptr<OdeIntegrator>> all;
  all.push_back(std::make_unique<Cvode>(rhs, 0.0, y0, settings));
  all.push_back(std::make_unique<RungeKutta>(rhs, 0.0, y0, settings));
  for (const auto& ode : all) {
    SCOPED_TRACE(ode.get() == all.front().get() ? "adams" : "runge_kutta");
    ASSERT_TRUE(ode->Advance(1.0).ok());
    EXPECT_NEAR(ode->y()(0), std::exp(-1.0), 1e-8);
    // a restart from another state continues from there
    Eigen::VectorXd y1(1);
    y1 << 2.0;
    ode->Restart(1.0, y1);
    ASSERT_TRUE(ode->Advance(1.5).ok());
    EXPECT_NEAR(ode->y()(0), 2.0 * std::exp(-0.5), 1e-8);
    const Status beyond = ode->Advance(3.0);
    EXPECT_FALSE(beyond.ok());
    EXPECT_NE(beyond.Message().find("beyond the table"), std::string::npos) << beyond.Message();
    EXPECT_GT(ode->rhs_evaluations(), 0);
  }
}

TEST(Integrators, TheRungeKuttaPairTakesOneStepOfEightEvaluationsATick) {
  // an oscillator at the orbital rate, ticks of 1 s: one Verner step per tick, its 8 stages and
  // nothing more (the default interpolant at the stop time would add 4 evaluations a tick)
  const double w = 1.15e-3;
  Eigen::VectorXd y0(2), atol(2);
  y0 << 1.0, 0.0;
  atol << 1e-20, 1e-20;
  const CvodeRhs rhs = [w](double /*t*/, const double* y, double* ydot) {
    ydot[0] = y[1];
    ydot[1] = -w * w * y[0];
    return Status{};
  };
  RungeKutta ode(rhs, 0.0, y0, CvodeSettings{1e-14, atol, 100000});
  const int ticks = 1000;
  for (int k = 1; k <= ticks; ++k) ASSERT_TRUE(ode.Advance(k).ok());
  EXPECT_EQ(ode.rhs_evaluations(), 8 * ticks);
  EXPECT_NEAR(ode.y()(0), std::cos(w * ticks), 1e-13);
  EXPECT_NEAR(ode.y()(1), -w * std::sin(w * ticks), 1e-16);
}

TEST(Perturbed, KeplerOrbitKeepsEnergyMomentumAndPositionOverAnOrbit) {
  // at each tolerance the invariants hold to what ~350 Adams steps of that tolerance allow
  // (2000 × rtol), and at the default the position after an orbit is good to a millimetre
  // (the Runge–Kutta integrator steps exactly to each of the 5431 ticks, and holds the same bounds)
  for (const char* integrator : {"adams", "runge_kutta"})
  for (const char* rtol : {"1e-10", "1e-12", ""}) {
    const std::string tolerance = *rtol ? std::string("rtol = ") + rtol + "\n" : "";
    const auto m = Compile(Scene("j2 = 0\nintegrator = \"" + std::string(integrator) + "\"\n" + tolerance +
                                 "[aero]\nenabled = false\n[time]\nduration_orbits = 1\n"));
    ASSERT_TRUE(m);
    SCOPED_TRACE(integrator);
    const double bound = 2000.0 * (*rtol ? std::atof(rtol) : 1e-14);
    const State end = RunToEnd(*m);
    const GravityParams g{kMu, 0.0, 6378e3};
    const Vector6d x0 = CircularOrbitState_I(kR1, kMu, DegToRad(51.7), 0.0, 0.0);
    const Vector6d x = end.truth->x_I[0];
    EXPECT_LT(std::abs(OrbitEnergy(g, x) / OrbitEnergy(g, x0) - 1.0), bound) << rtol;
    const Eigen::Vector3d h0 = x0.head<3>().cross(x0.tail<3>()), h = x.head<3>().cross(x.tail<3>());
    EXPECT_LT((h - h0).norm() / h0.norm(), bound) << rtol;
    if (*rtol) continue;
    // the circular orbit in closed form at the run's end
    const double n = std::sqrt(kMu / (kR1 * kR1 * kR1));
    const Vector6d exact = CircularOrbitState_I(kR1, kMu, DegToRad(51.7), 0.0, n * m->TimeOf(m->n_ticks));
    EXPECT_LT((x - exact).head<3>().norm(), 1e-3);
  }
}

TEST(Perturbed, J2KeepsTheEnergyAndRegressesTheNodeAtTheSecularRate) {
  const auto m = Compile(Scene("[aero]\nenabled = false\n[time]\nduration_s = 86400\nstep_s = 60\n"));
  ASSERT_TRUE(m);
  // a least-squares slope of the node over the day, sampled every step
  State s = InitialState(*m);
  const GravityParams g{kMu, 1082.6e-6, 6378e3};
  const double e0 = OrbitEnergy(g, s.truth->x_I[0]);
  double sum_t = 0, sum_w = 0, sum_tt = 0, sum_tw = 0;
  int count = 0;
  while (s.tick < m->n_ticks) {
    ASSERT_EQ(Step(*m, s).status, StepStatus::kOk);
    const double t = m->TimeOf(s.tick), w = RaanOf(s.truth->x_I[0]);
    sum_t += t, sum_w += w, sum_tt += t * t, sum_tw += t * w, ++count;
  }
  EXPECT_NEAR(OrbitEnergy(g, s.truth->x_I[0]) / e0 - 1.0, 0.0, 1e-10);
  const double slope = (count * sum_tw - sum_t * sum_w) / (count * sum_tt - sum_t * sum_t);
  const double n = std::sqrt(kMu / (kR1 * kR1 * kR1));
  const double secular = -1.5 * n * 1082.6e-6 * std::pow(6378e3 / kR1, 2) * std::cos(DegToRad(51.7));
  EXPECT_NEAR(slope / secular, 1.0, 0.01);  // osculating vs mean elements: a percent
}

TEST(Perturbed, CloseSatellitesMoveAsHcwToFirstOrder) {
  // closed relative orbits, gravity only: the difference from HCW is of second order in the
  // size ρ, so doubling ρ quadruples it, and it stays a small fraction of ρ
  auto difference_m = [](double scale) {
    const Vector6d c = scale * (Vector6d() << 0, 0, 100, 0, 10, 0).finished();
    std::string constants;
    for (int i = 0; i < 6; ++i) constants += (i ? ", " : "") + std::to_string(c(i));
    const auto m = Compile(Scene("j2 = 0\n[aero]\nenabled = false\n[time]\nduration_orbits = 1\n"
                                 "[initial]\nrelative_hcw_constants_m = [" + constants + "]\n"));
    const State end = RunToEnd(*m);
    const Vector6d hcw = HcwFreeMotion(c, m->orbit.omega_rad_s, m->TimeOf(m->n_ticks));
    return (end.sat[1].x_O - end.sat[0].x_O - hcw).head<3>().norm();
  };
  const double d100 = difference_m(1.0), d200 = difference_m(2.0);
  EXPECT_NEAR(d200 / d100, 4.0, 0.1);
  EXPECT_LT(d100, 1e-3 * 200.0);  // against the orbit's 200 m extent
}

TEST(Perturbed, ConstantDragTakesEnergyAtTheRateOfItsPower) {
  // plates face-on in still air of constant density, no J2: dE/dt = a·v = −|a_drag| v
  const auto m = Compile(Scene("j2 = 0\n[aero]\ndensity_kg_m3 = 1e-11\n[time]\nduration_s = 600\n"
                               "[satellites.sat1]\ntheta0_deg = 90\n[satellites.sat2]\ntheta0_deg = 90\n"));
  ASSERT_TRUE(m);
  const State end = RunToEnd(*m);
  const GravityParams g{kMu, 0.0, 6378e3};
  const Vector6d x0 = CircularOrbitState_I(kR1, kMu, DegToRad(51.7), 0.0, 0.0);
  const double v = std::sqrt(kMu / kR1);
  const SatelliteParams& s = m->sat[0];
  // face-on: −k[(1−ε) + 2ε + (1−ε)η] along the flow, plus the body's ½ C_D S0 share
  const double k = 1e-11 * v * v * s.plate_area_m2 / s.mass_kg;
  const double drag = k * (0.9 + 0.2 + 0.9 * 0.1) + 0.5 * 1e-11 * v * v * 2.2 * 0.1 / 26.0;
  const double de = OrbitEnergy(g, end.truth->x_I[0]) - OrbitEnergy(g, x0);
  EXPECT_NEAR(de / (-drag * v * 600.0), 1.0, 2e-3);
}

TEST(Perturbed, ARunStopsWithAClearErrorWhereTheDensityModelEnds) {
  // an orbit above the GOST model's 1500 km
  const auto m = Compile(Scene("altitude_km = 1600\n[atmosphere]\nmodel = \"gost2004\"\n[time]\nduration_s = 5\n"));
  ASSERT_TRUE(m);
  RunObserver none;
  const RunResult r = aeroform::Run(*m, none, false);
  EXPECT_EQ(r.status, RunResult::Status::kDynamicsFailed);
  EXPECT_NE(r.error.find("1500 km"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("satellite 1"), std::string::npos) << r.error;
}

// A linear twin that stops being finite stops the run, though the truth goes on (its state was
// dropped unread). The twin flies in the assumed density, here absurdly large; the truth in GOST's.
TEST(Perturbed, ALinearTwinThatStopsBeingFiniteStopsTheRun) {
  const auto m = Compile(Scene("[atmosphere]\nmodel = \"gost2004\"\n[aero]\ndensity_kg_m3 = 1e305\n"
                               "[controller]\ntype = \"fixed\"\n[controller.fixed]\ntheta2_deg = 90\n"
                               "[time]\nduration_s = 20\n"));
  ASSERT_TRUE(m);
  ASSERT_TRUE(m->linear_twin);
  RunObserver none;
  const RunResult r = aeroform::Run(*m, none, false);
  EXPECT_EQ(r.status, RunResult::Status::kNonFinite);
  EXPECT_LT(r.ticks_done, 20);
  EXPECT_TRUE(r.final_state.truth->x_I[1].allFinite());
}

TEST(Perturbed, ACopiedStateStepsTheSameAsTheOriginal) {
  // a copy must not share the other's integrator history
  const auto m = Compile(Scene("[atmosphere]\nmodel = \"gost2004\"\n[time]\nduration_s = 50\n"
                               "[initial]\nrelative_state = [0, 0, 50, 0, 0.1, 0]\n"));
  ASSERT_TRUE(m);
  State a = InitialState(*m);
  for (int i = 0; i < 20; ++i) Step(*m, a);
  State b = a;
  for (int i = 0; i < 10; ++i) Step(*m, a);
  for (int i = 0; i < 10; ++i) Step(*m, b);
  // a copy is a value: the two step on exactly alike (they shared one integrator and drifted 1e-4 m)
  EXPECT_EQ(a.truth->x_I[0], b.truth->x_I[0]);
  EXPECT_EQ(a.truth->x_I[1], b.truth->x_I[1]);
  EXPECT_EQ(a.sat[1].x_O, b.sat[1].x_O);
  // and a copy made later, stepped alone, agrees with the original stepped alone
  State c = a;
  for (int i = 0; i < 5; ++i) Step(*m, c);
  for (int i = 0; i < 5; ++i) Step(*m, a);
  EXPECT_EQ(a.truth->x_I[1], c.truth->x_I[1]);
}

TEST(Perturbed, ADayOfJ2FlightAgreesWithAnIndependentRungeKutta) {
  // the shipped check scene against classical RK4 at 1 s steps (which agrees with 0.5 s steps to
  // 0.1 mm after the day)
  const auto parsed = LoadScene(AEROFORM_SOURCE_DIR "/scenes/j2_free_flight.toml", {});
  ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto compiled = CompileScene(*parsed.value);
  ASSERT_TRUE(compiled.ok()) << FormatAll(compiled.diagnostics);
  const Model& m = **compiled.value;
  const State start = InitialState(m), end = RunToEnd(m);
  const GravityParams g;
  const auto f = [&](const Vector6d& x) {
    Vector6d d;
    d << x.tail<3>(), GravityAccel_I(g, x.head<3>());
    return d;
  };
  for (size_t i = 0; i < 2; ++i) {
    Vector6d x = start.truth->x_I[i];
    const double h = 1.0;
    for (int64_t k = 0; k < static_cast<int64_t>(m.TimeOf(m.n_ticks) / h); ++k) {
      const Vector6d k1 = f(x), k2 = f(x + 0.5 * h * k1), k3 = f(x + 0.5 * h * k2), k4 = f(x + h * k3);
      x += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    EXPECT_LT((end.truth->x_I[i] - x).head<3>().norm(), 0.005) << "satellite " << i + 1;
    EXPECT_LT((end.truth->x_I[i] - x).tail<3>().norm(), 5e-6) << "satellite " << i + 1;
  }
}

TEST(Perturbed, CorotatingAirMovesWithTheEarth) {
  const auto still = Compile(Scene("inclination_deg = 0\n"));
  const auto turning = Compile(Scene("inclination_deg = 0\n[atmosphere]\ncorotating = true\n"));
  ASSERT_TRUE(still && turning);
  const Vector6d x = InitialState(*still).truth->x_I[0];
  const auto& a = static_cast<const PerturbedDynamics&>(*still->dynamics);
  const auto& b = static_cast<const PerturbedDynamics&>(*turning->dynamics);
  EXPECT_EQ(a.AirVelocity_I(x), x.tail<3>());
  // an equatorial prograde orbit: the air moves along with it at ω_E r
  EXPECT_NEAR(b.AirVelocity_I(x).norm(), x.tail<3>().norm() - kEarthRate_rad_s * kR1, 1e-9);
}

TEST(Perturbed, SnapshotsSayWhetherTheAirActs) {
  // the frames leave out the flow and the plate forces when it does not
  const auto off = Compile(Scene("[aero]\nenabled = false\n"));
  const auto on = Compile(Scene(""));
  ASSERT_TRUE(off && on);
  EXPECT_FALSE(MakeSnapshot(*off, InitialState(*off), 0).air);
  EXPECT_TRUE(MakeSnapshot(*on, InitialState(*on), 0).air);
  const auto linear = Compile("[physics]\nmodel = \"linear\"\n");
  ASSERT_TRUE(linear);
  EXPECT_TRUE(MakeSnapshot(*linear, InitialState(*linear), 0).air);
}

TEST(Perturbed, TheControllerKeepsTheLinearModelAndTheAssumedDensity) {
  const auto m = Compile(Scene("[atmosphere]\nmodel = \"gost2004\"\n[aero]\ndensity_kg_m3 = 7e-12\n"));
  ASSERT_TRUE(m);
  const double v = std::sqrt(kMu / kR1);
  EXPECT_NEAR(m->sat[0].k_mps2, 7e-12 * v * v * 0.6 / 26.0, 1e-20);
  EXPECT_NEAR(m->orbit.r0_m, kR1, 1e-6);  // R_E,J2 + h
  ASSERT_TRUE(m->linear_twin);
  EXPECT_FALSE(m->linear_twin->dynamics);
  // the truth's own density at satellite 1 comes from GOST, not from the assumption
  const State s = InitialState(*m);
  EXPECT_GT(std::abs(s.truth->density_kg_m3[0] / 7e-12 - 1.0), 0.05);
}

TEST(Perturbed, TheLqrStillSteersTheDeputyOntoTheReferenceUnderJ2AndGost) {
  // the chapter-2 manoeuvre in the perturbed truth: the in-plane error (100 m) falls by a factor
  // of ten within two orbits, while the truth and the linear twin part by metres, not by the error
  const std::vector<std::string> two_orbits = {"time.duration_orbits=2"};
  const auto parsed = LoadScene(AEROFORM_SOURCE_DIR "/scenes/k2_perturbed_reconfiguration.toml", two_orbits);
  ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto compiled = CompileScene(*parsed.value);
  ASSERT_TRUE(compiled.ok()) << FormatAll(compiled.diagnostics);
  TelemetryRecorder recorder(**compiled.value, nullptr);
  const RunResult r = aeroform::Run(**compiled.value, recorder, false);
  ASSERT_EQ(r.status, RunResult::Status::kComplete) << r.error;
  ASSERT_EQ(recorder.orbit_error_constants().size(), 2u);
  const Vector6d c = recorder.orbit_error_constants().back();
  EXPECT_LT(std::hypot(c(1), c(2)), 10.0);
  EXPECT_GT(recorder.truth().linear_difference_max_m, 0.1);   // the truth is not the linear model
  EXPECT_LT(recorder.truth().linear_difference_max_m, 50.0);
  // the GOST density on this orbit swings about its mean over the day-night side
  EXPECT_LT(recorder.truth().density1_min_kg_m3, 0.8 * recorder.truth().density1_max_kg_m3);
  EXPECT_GT(recorder.controller_cost(), 0.0);
  EXPECT_GT(recorder.controller_cost_linear(), 0.0);
}

TEST(Perturbed, TheJ2DesignModelLowersTheInPlaneFloorUnderJ2AndGost) {
  // k2_perturbed_smooth over its 8 orbits: the error against the reference after the last orbit,
  // designed on HCW and on the fitted J2 model (docs/methods.md, "A design model with J2")
  auto final_amplitudes = [](const std::string& design) {
    const std::vector<std::string> overrides = {"run.linear_twin=false", "controller.lqr.design_model=\"" + design + "\""};
    const auto parsed = LoadScene(AEROFORM_SOURCE_DIR "/scenes/k2_perturbed_smooth.toml", overrides);
    EXPECT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
    const auto compiled = CompileScene(*parsed.value);
    EXPECT_TRUE(compiled.ok()) << FormatAll(compiled.diagnostics);
    EXPECT_EQ((*compiled.value)->reference_model.has_value(), design == "j2_mean");
    TelemetryRecorder recorder(**compiled.value, nullptr);
    EXPECT_EQ(aeroform::Run(**compiled.value, recorder, false).status, RunResult::Status::kComplete);
    const Vector6d c = recorder.orbit_error_constants().back();
    return Eigen::Vector2d(std::hypot(c(1), c(2)), std::hypot(c(4), c(5)));
  };
  const Eigen::Vector2d hcw = final_amplitudes("hcw"), j2 = final_amplitudes("j2_mean");
  EXPECT_LT(j2(0), 0.3);             // the target, m
  EXPECT_LT(j2(0), 0.6 * hcw(0));    // 0.16 m against 0.33 m when measured
  EXPECT_LT(j2(1), 1.2 * hcw(1));    // the out-of-plane floor stays where it was (0.07 m)
}

}  // namespace
}  // namespace aeroform
