// The LQR closed loop: the linear loop decays at the rate of its eigenvalues; the full loop with
// plates (allocation, slew limits, lift) converges onto the reference; the slew limit holds.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/sim.h"
#include "engine/lqr/feature.h"
#include "engine/output/telemetry.h"
#include "engine/scene/scene.h"

namespace aeroform {
namespace {

std::shared_ptr<const Model> Reconfiguration(std::vector<std::string> overrides = {}) {
  const auto parsed = LoadScene(AEROFORM_SOURCE_DIR "/scenes/k2_lqr_reconfiguration.toml", overrides);
  EXPECT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
  const auto model = CompileScene(*parsed.value);
  EXPECT_TRUE(model.ok()) << FormatAll(model.diagnostics);
  return *model.value;
}

TEST(ClosedLoop, LinearLoopDecaysAtTheRateOfItsSlowestEigenvalue) {
  // the loop's own discretisation (Φ, Γ over a held step) with u = −K e and no allocation
  const auto model = Reconfiguration();
  const LqrSolution& s = LqrOf(*model)->solution;
  Vector6d e;
  e << 0, 0, 0, 0, 1.0 * model->orbit.omega_rad_s, 0;  // an out-of-plane error only: the slow mode
  const int steps_per_orbit = static_cast<int>(model->orbit.period_s);
  double first = 0.0;
  for (int k = 0; k < 30 * steps_per_orbit; ++k) {
    if (k == 10 * steps_per_orbit) first = HcwConstantsFromState(e, model->orbit.omega_rad_s).tail<2>().norm();
    e = model->phi_step * e + model->gamma_step * (-s.k * e);
  }
  const double last = HcwConstantsFromState(e, model->orbit.omega_rad_s).tail<2>().norm();
  const double measured = -std::log(last / first) / (20.0 * steps_per_orbit * model->step_s);
  EXPECT_NEAR(measured, s.stability_degree, 0.03 * s.stability_degree);
}

TEST(ClosedLoop, PlatesSteerTheDeputyOntoTheReference) {
  const auto model = Reconfiguration();
  TelemetryRecorder recorder(*model, nullptr);
  const RunResult run = aeroform::Run(*model, recorder, false);
  ASSERT_EQ(run.status, RunResult::Status::kComplete);
  const auto& c = recorder.orbit_error_constants();
  ASSERT_EQ(c.size(), 8u);
  // initial error: in-plane amplitude 100 m, out-of-plane 10 m
  EXPECT_LT(std::hypot(c.back()(1), c.back()(2)), 1.0);
  EXPECT_LT(std::hypot(c.back()(4), c.back()(5)), 1.0);
  for (int k = 1; k < 4; ++k) EXPECT_LT(std::hypot(c[k](1), c[k](2)), std::hypot(c[k - 1](1), c[k - 1](2)));
}

// Slew rates in consecutive steps differ by at most a_max·Δt.
class SlewCheck final : public RunObserver {
 public:
  explicit SlewCheck(double limit) : limit_(limit) {}
  bool OnStep(const StepRecord& r) override {
    for (size_t i = 0; i < 2; ++i) {
      worst_ = std::max(worst_, std::abs(r.slew_rate_rad_s[i] - last_[i]) - limit_);
      last_[i] = r.slew_rate_rad_s[i];
    }
    return true;
  }
  double worst_ = -1.0;

 private:
  double limit_;
  std::array<double, 2> last_{};
};

TEST(ClosedLoop, SlewLimitHolds) {
  const auto model = Reconfiguration({"time.duration_orbits=1"});
  SlewCheck check(model->sat[0].slew.max_accel_rad_s2 * model->step_s);
  aeroform::Run(*model, check, false);
  EXPECT_LE(check.worst_, 1e-12);
}

}  // namespace
}  // namespace aeroform
