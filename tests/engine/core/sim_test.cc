// The fixed-step loop: both satellites, common-mode drag, determinism.
#include "engine/core/sim.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "engine/core/number_text.h"
#include "engine/core/units.h"

namespace aeroform {
namespace {

// A model built by hand (the scene compiler has its own tests): r0 = 6711 km, 1 s steps.
Model TestModel(double density_kg_m3, std::shared_ptr<const Controller> controller) {
  Model m;
  m.name = "test";
  m.orbit.mu_m3_s2 = 3.986004418e14;
  m.orbit.r0_m = 6711e3;
  m.orbit.omega_rad_s = std::sqrt(m.orbit.mu_m3_s2 / std::pow(m.orbit.r0_m, 3));
  m.orbit.period_s = 2 * kPi / m.orbit.omega_rad_s;
  m.orbit.flow_speed_mps = std::sqrt(m.orbit.mu_m3_s2 / m.orbit.r0_m);
  m.density_kg_m3 = density_kg_m3;
  const double q = density_kg_m3 * m.orbit.flow_speed_mps * m.orbit.flow_speed_mps;
  for (SatelliteParams& s : m.sat) {
    s.mass_kg = 26;
    s.plate_area_m2 = 0.6;
    s.body_area_m2 = 0.1;
    s.body_drag_coefficient = 2.2;
    s.k_mps2 = q * 0.6 / 26;
    s.body_accel_mps2 = 0.5 * q * 2.2 * 0.1 / 26;
    s.slew.max_accel_rad_s2 = DegToRad(1.0);
    s.plate0 = {0.0, kPi / 2};
  }
  m.b_x_mps2 = -m.sat[0].k_mps2 * 0.9;
  m.step_s = 1.0;
  m.frame_interval_steps = 10;
  m.n_ticks = static_cast<int64_t>(std::ceil(m.orbit.period_s));
  m.phi_step = HcwTransition(m.orbit.omega_rad_s, m.step_s);
  m.gamma_step = HcwForceInput(m.orbit.omega_rad_s, m.step_s);
  m.controller = std::move(controller);
  return m;
}

std::shared_ptr<const Controller> Script() {
  std::array<std::vector<Keyframe>, 2> k;
  k[0] = {{0, {0, kPi / 2}}, {500, {kPi / 2, kPi / 2}}, {3000, {0.3, 1.0}}};
  k[1] = {{0, {0, kPi / 2}}, {800, {kPi / 4, 3 * kPi / 2}}, {4000, {0.1, kPi}}};
  return std::make_shared<ScriptedController>(k);
}

Vector6d RelConstants() {
  Vector6d c;
  c << 1.0, 0.0, 100.0, 5.0, 10.0, 3.0;  // m; c1 ≠ 0 drifts
  return c;
}

TEST(Sim, TwoSatellitesReproduceTheRelativeClosedForm) {
  Model m = TestModel(0.0, Script());  // no air: free motion
  m.n_ticks = static_cast<int64_t>(std::ceil(10 * m.orbit.period_s));
  m.x0_O[0] << 30.0, -5.0, 20.0, 0.01, 0.002, -0.03;
  m.x0_O[1] = m.x0_O[0] + StateFromHcwConstants(RelConstants(), m.orbit.omega_rad_s);
  State s = InitialState(m);
  double worst = 0.0;
  while (s.tick < m.n_ticks) {
    Step(m, s);
    if (s.tick % 1000 == 0 || s.tick == m.n_ticks) {
      const Vector6d exact = HcwFreeMotion(RelConstants(), m.orbit.omega_rad_s, m.TimeOf(s.tick));
      worst = std::max(worst, (s.sat[1].x_O - s.sat[0].x_O - exact).norm() / exact.norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
}

TEST(Sim, CommonModeCorrectionLeavesTheRelativeMotionUnchanged) {
  // relative motion stepped on its own with f2 − f1 equals the difference of the two satellites
  const Model m = [] {
    Model t = TestModel(5e-11, Script());
    t.x0_O[0].setZero();
    t.x0_O[1] = StateFromHcwConstants(RelConstants(), t.orbit.omega_rad_s);
    return t;
  }();
  State s = InitialState(m);
  Vector6d rel = s.sat[1].x_O - s.sat[0].x_O;
  double max_du = 0.0;
  while (s.tick < m.n_ticks) {
    const StepRecord r = Step(m, s);
    rel = m.phi_step * rel + m.gamma_step * r.du_mps2;
    max_du = std::max(max_du, r.du_mps2.norm());
  }
  EXPECT_GT(max_du, 1e-6);  // the plates did push
  EXPECT_LT((s.sat[1].x_O - s.sat[0].x_O - rel).norm(), 1e-9 * rel.norm());
  // each satellite carries ±(f2 − f1)/2 about O, so their sum flies free
  const Vector6d free_sum = HcwFreeMotion(RelConstants(), m.orbit.omega_rad_s, m.TimeOf(s.tick));
  EXPECT_LT((s.sat[0].x_O + s.sat[1].x_O - free_sum).norm(), 1e-9 * free_sum.norm());
}

TEST(Sim, EqualPlatesCancelAndBothSatellitesFlyFree) {
  const std::array<PlateAngles, 2> same{PlateAngles{1.0, 2.0}, PlateAngles{1.0, 2.0}};
  Model m = TestModel(5e-11, std::make_shared<FixedController>("fixed", same));
  m.x0_O[0].setZero();
  m.x0_O[1] = StateFromHcwConstants(RelConstants(), m.orbit.omega_rad_s);
  State s = InitialState(m);
  while (s.tick < m.n_ticks) Step(m, s);
  EXPECT_EQ(s.sat[0].x_O.norm(), 0.0);  // satellite 1 stays exactly at O
  const Vector6d exact = HcwFreeMotion(RelConstants(), m.orbit.omega_rad_s, m.TimeOf(s.tick));
  EXPECT_LT((s.sat[1].x_O - exact).norm(), 1e-9 * exact.norm());
}

// The controller keeps its own copy of the name it is given (it kept a view of it, which dangled
// when the name was a temporary; AddressSanitizer reported the read after free).
TEST(Sim, AFixedControllerOwnsItsName) {
  const std::array<PlateAngles, 2> same{PlateAngles{1.0, 2.0}, PlateAngles{1.0, 2.0}};
  std::unique_ptr<FixedController> controller;
  {
    const std::string name = "fixed, named in a string long enough for the heap";
    controller = std::make_unique<FixedController>(name, same);
  }
  const std::string reuse(64, 'y');  // likely to take the freed block
  EXPECT_EQ(controller->Name(), "fixed, named in a string long enough for the heap");
  EXPECT_EQ(reuse.size(), 64u);
}

TEST(Sim, ControlColumnsFollowTheForceModel) {
  Model m = TestModel(1e-11, Script());
  State s = InitialState(m);
  for (int k = 0; k < 700; ++k) Step(m, s);
  const StepRecord r = Step(m, s);
  EXPECT_NEAR((r.u * m.sat[0].k_mps2 - r.du_mps2).norm(), 0.0, 1e-20);
  m.force_model = ForceModel::kDragOnly;
  const StepRecord d = Step(m, s);
  const double a1 = AnglesOfNormal(d.n_O[0]).theta_rad, a2 = AnglesOfNormal(d.n_O[1]).theta_rad;
  EXPECT_NEAR(d.u.x(), std::sin(a2) - std::sin(a1), 1e-12);  // u = sin α2 − sin α1
  EXPECT_TRUE(std::isnan(d.u.y()));
}

TEST(Sim, ScriptedAttitudesInterpolateAndHold) {
  const auto script = std::static_pointer_cast<const ScriptedController>(Script());
  const PlateAngles initial{0.2, 0.3};
  EXPECT_DOUBLE_EQ(script->AnglesAt(0, 250, initial).theta_rad, kPi / 4);
  EXPECT_DOUBLE_EQ(script->AnglesAt(0, 1e6, initial).phi_rad, 1.0);
  EXPECT_DOUBLE_EQ(script->AnglesAt(1, -1, initial).phi_rad, kPi / 2);
  const ScriptedController none({});
  EXPECT_DOUBLE_EQ(none.AnglesAt(0, 10, initial).theta_rad, 0.2);
}

// Records everything a run produces, as text that reads back to the same doubles (it printed six
// significant digits, which two runs differing in the last bits would have passed).
class Recorder : public RunObserver {
 public:
  bool OnStep(const StepRecord& r) override {
    for (const auto& x : r.x_O) Write(x);
    Write(r.n_O[0]);
    Write(r.n_O[1]);
    Write(r.du_mps2);
    out << '\n';
    return true;
  }
  template <class V>
  void Write(const V& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) out << FormatNumber(v[i]) << ' ';
  }
  bool OnFrame(const Snapshot& s) override {
    out << "frame " << s.frame << ' ' << s.tick << '\n';
    ++frames;
    return true;
  }
  std::ostringstream out;
  int frames = 0;
};

TEST(Sim, RunsAreDeterministicAndFramesFallOnIntegerTicks) {
  const Model m = TestModel(3e-11, Script());
  Recorder a, b;
  const RunResult ra = aeroform::Run(m, a, true);
  aeroform::Run(m, b, true);
  EXPECT_EQ(ra.status, RunResult::Status::kComplete);
  EXPECT_EQ(a.out.str(), b.out.str());
  EXPECT_NE(a.out.str().find("e-"), std::string::npos);  // full precision: small values in exponent form
  // a change in the last bit of one input shows
  Model nudged = m;
  nudged.x0_O[1][0] = std::nextafter(m.x0_O[1][0], 1e9);
  Recorder c;
  aeroform::Run(nudged, c, true);
  EXPECT_NE(a.out.str(), c.out.str());
  EXPECT_EQ(a.frames, m.FrameCount());
  EXPECT_EQ(ra.ticks_done, m.n_ticks);
}

TEST(Sim, AStateCopiesItsLinearTwinDeepAndMovesItWhole) {
  State state;
  EXPECT_FALSE(state.linear_twin);
  State twin;
  twin.control_effort_s = 7.0;
  state.linear_twin.emplace(twin);
  ASSERT_TRUE(state.linear_twin);
  State copy = state;
  copy.linear_twin->control_effort_s = 9.0;  // the copy's twin is its own
  EXPECT_EQ(state.linear_twin->control_effort_s, 7.0);
  EXPECT_EQ(copy.linear_twin->control_effort_s, 9.0);
  copy = state;  // assigned over a twin
  EXPECT_EQ(copy.linear_twin->control_effort_s, 7.0);
  copy = State{};  // and over none
  EXPECT_FALSE(copy.linear_twin);
  const State moved = std::move(state);
  ASSERT_TRUE(moved.linear_twin);
  EXPECT_EQ(moved.linear_twin->control_effort_s, 7.0);
}

}  // namespace
}  // namespace aeroform
