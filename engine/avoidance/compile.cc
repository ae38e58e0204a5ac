// Collision avoidance's compile step and its declaration (engine/scene/family.h).
#include "engine/avoidance/controller.h"
#include "engine/avoidance/feature.h"
#include "engine/avoidance/family.h"
#include "engine/scene/format.h"

namespace aeroform {

std::vector<std::string> AvoidancePlots(const SceneSpec&) { return {"control", "angles", "clearance"}; }

// Collision avoidance (§4): the plan, made once from the state known at t = 0, and its controller.
void CompileAvoidance(const SceneSpec& s, Model& m, Checker& check) {
  const std::string& type = s.controller.type;
  const OrbitParams& o = m.orbit;
  if (m.force_model != ForceModel::kDragOnly) {
    check.Error("controller.type", FormatTomlString(type) + " plans with the drag-only model of "
                                   "§3.1; set aero.force_model = \"drag_only\"");
  }
  if (m.zone_radius_m <= 0.0) {
    check.Error("controller.type", FormatTomlString(type) + " needs a forbidden zone: zone.model = "
                                   "\"covariance\", or \"fixed\" with zone.radius_m");
  }
  if (check.Empty()) {
    const RootChoice root_choice = s.controller.Family<AvoidControllerSpec>().root == "smallest" ? RootChoice::kSmallest
                                   : s.controller.Family<AvoidControllerSpec>().root == "outside" ? RootChoice::kOutside
                                                                          : RootChoice::kNewton;
    AvoidanceReport report = PlanAvoidance(o.omega_rad_s, o.period_s, m.b_x_mps2, m.zone_radius_m,
                                           m.x0_O[1] - m.x0_O[0],
                                           {s.controller.Family<AvoidControllerSpec>().lead_orbits, type == "avoid_optimal", root_choice});
    report.replan_interval_s = s.controller.Family<AvoidControllerSpec>().replan_interval_s;
    const auto plan = std::make_shared<const AvoidanceReport>(std::move(report));
    m.feature = std::make_shared<const AvoidanceFeature>(plan);
    const AvoidControllerSpec& a = s.controller.Family<AvoidControllerSpec>();
    m.controller = std::make_shared<AvoidanceController>(
        plan, ReplanSettings{a.replan_interval_s, a.replan_stop_before_s, root_choice});
  }
}

const ControllerFamily kAvoidanceFamily{
    .name = "avoidance",
    .types = kAvoidanceTypes,
    .types_doc = "avoid_linear (§4.3), avoid_optimal (§4.4)",
    .new_section = [] { return FamilySection::Of<AvoidControllerSpec>(kAvoidanceFamily.SectionKey()); },
    .compile = CompileAvoidance,
    .default_plots = AvoidancePlots,
    .section = "avoid",
};

}  // namespace aeroform
