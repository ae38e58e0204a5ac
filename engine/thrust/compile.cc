// The thrust manoeuvre's compile step and its declaration (engine/scene/family.h).
#include "engine/core/units.h"
#include "engine/thrust/family.h"
#include "engine/scene/format.h"
#include "engine/thrust/feature.h"

namespace aeroform {

std::vector<std::string> ThrustPlots(const SceneSpec&) { return {"secular", "amplitudes", "thrust_angles", "distance"}; }

// A time-optimal thrust manoeuvre (§8): both schemes solved once, and its controller.
void CompileThrust(const SceneSpec& s, Model& m, Checker& check) {
  const std::string& type = s.controller.type;
  const OrbitParams& o = m.orbit;
  // §8: solve both schemes once; the scene's state (or boundary conditions) starts the manoeuvre
  const ThrustControllerSpec& t = s.controller.Family<ThrustControllerSpec>();
  auto report = std::make_shared<ThrustReport>();
  report->scales = {o.omega_rad_s, t.accel_mps2};
  report->sequential = type == "thrust_sequential";
  report->dimensional = t.boundary.empty();
  if (!t.boundary.empty() && t.boundary.size() != 4) {
    check.Error("controller.thrust.boundary", "expected [Δr_cp0, ΔL_cp0, l0, l_z0], got " +
                                                  std::to_string(t.boundary.size()) + " numbers");
  } else if (!t.boundary.empty() && (s.initial.relative_state || s.initial.relative_hcw_constants_m)) {
    check.Error("controller.thrust.boundary", "conflicts with the [initial] relative state; give only one of them");
  }
  if (s.physics.model != "linear") {
    check.Error("controller.type", FormatTomlString(type) + " flies the linear model of §8: physics.model = \"linear\"");
  }
  if (check.Empty()) {
    if (t.boundary.size() == 4) {
      report->x0 = ThrustStateOf(t.boundary[0], t.boundary[1], t.boundary[2], DegToRad(t.phase_deg),
                                 t.boundary[3], DegToRad(t.phase_z_deg));
      m.x0_O[1] = m.x0_O[0] + HcwStateOfThrustState(report->x0, report->scales);
    } else {
      report->x0 = ThrustStateOfHcwState(m.x0_O[1] - m.x0_O[0], report->scales);
    }
    report->solutions = SolveBothSchemes(report->x0);
    const ThrustSolutions& sol = report->solutions;
    for (const auto& [name, one] : {std::pair{"joint", &sol.joint}, std::pair{"longitudinal", &sol.longitudinal},
                                    std::pair{"lateral", &sol.lateral}}) {
      if (!one->ok) check.SolverFailure("controller.type", std::string("the ") + name + " minimum-time problem: " + one->message);
    }
    m.feature = std::make_shared<const ThrustFeature>(report);
    if (s.run.simulate && !s.time.duration_s && !s.time.duration_orbits) {
      // the manoeuvre and a tenth of it coasting at the target, within the step limit
      m.n_ticks = TicksOf(1.1 * report->Duration() / o.omega_rad_s, m.step_s, "time.step_s", "the manoeuvre", check);
    }
    m.controller = std::make_shared<ThrustController>(report);
  }
}

const ControllerFamily kThrustFamily{
    .name = "thrust",
    .types = kThrustTypes,
    .types_doc = "thrust_joint or thrust_sequential (§8)",
    .new_section = [] { return FamilySection::Of<ThrustControllerSpec>(kThrustFamily.SectionKey()); },
    .compile = CompileThrust,
    .default_plots = ThrustPlots,
    .plots = kThrustPlots,
};

}  // namespace aeroform
