// LQR formation control's compile step and its declaration (engine/scene/family.h).
#include "engine/lqr/compile.h"
#include "engine/lqr/feature.h"
#include "engine/perturbed/mean_model.h"
#include "engine/lqr/family.h"
#include "engine/scene/format.h"
#include "engine/scene/truth.h"

namespace aeroform {

std::vector<std::string> LqrPlots(const SceneSpec& s) {
  if (s.physics.model == "perturbed") {
    if (s.run.linear_twin) return {"density", "altitude", "linear_difference", "error"};
    return {"density", "altitude", "error"};
  }
  return {"control", "lateral", "hodograph", "error"};
}

SelectionSettings SelectionSettingsOf(const LqrControllerSpec& l) {
  SelectionSettings sel;
  sel.sigma_x_m = l.sigma_x_m;
  sel.sigma_y_m = l.sigma_y_m;
  sel.sigma_z_m = l.sigma_z_m;
  sel.sigma_vy_mps = l.sigma_vy_mps;
  sel.sigma_vz_mps = l.sigma_vz_mps;
  sel.sigma_scale = l.sigma_scale;
  return sel;
}

Matrix6d LqrStudyCovariance(const SceneSpec& s, const Model& m) {
  return SelectionCovariance(m.orbit.omega_rad_s, SelectionSettingsOf(s.controller.Family<LqrControllerSpec>()));
}

namespace {

// What "auto" keys on, for the design model and the allocation alike.
bool TruthHasJ2(const SceneSpec& s) { return s.physics.model == "perturbed" && s.physics.j2 != 0.0; }

}  // namespace

// The design model (docs/methods.md, "A design model with J2"): HCW, or its shape fitted to the
// truth's gravity along the reference orbit, which then becomes a free motion of that model.
RelativeModel DesignPlant(const SceneSpec& s, Model& m, Checker& check) {
  const std::string& choice = s.controller.Family<LqrControllerSpec>().design_model;
  const bool perturbed = s.physics.model == "perturbed";
  const RelativeModel hcw = RelativeModel::Hcw(m.orbit.omega_rad_s);
  if (choice == "j2_mean" && !perturbed) {
    check.Error("controller.lqr.design_model", "\"j2_mean\" fits the perturbed model's gravity; the linear model "
                                               "has no J2 (set physics.model = \"perturbed\", or use \"hcw\")");
  }
  if (choice == "hcw" || !perturbed || (choice == "auto" && !TruthHasJ2(s)) || !m.has_reference) return hcw;
  const Result<RelativeModel> fit =
      FitMeanRelativeModel(TruthGravityOf(s), Satellite1Start_I(s, m), StateFromHcwConstants(m.reference_c_m, m.orbit.omega_rad_s),
                           m.orbit.omega_rad_s, m.orbit.period_s, m.step_s);
  if (!fit.ok()) {
    check.SolverFailure("controller.lqr.design_model", "cannot fit the J2 design model: " + fit.Message());
    return hcw;
  }
  m.reference_model = *fit.value;
  return *fit.value;
}

namespace {

// allocation = "auto" (docs/methods.md, "Plate motion"): the lift across the track turns the plates
// 30 times less than the thesis rule, but under J2 the radial lift that nearest keeps holds the
// in-plane floor at half of cross_track's, so auto takes nearest there.
AllocationMode AllocationModeOf(const SceneSpec& s) {
  const std::string& name = s.controller.Family<LqrControllerSpec>().allocation;
  if (name == "auto") return TruthHasJ2(s) ? AllocationMode::kNearest : AllocationMode::kCrossTrack;
  for (const auto& [known, mode] : kAllocationModeNames) {
    if (name == known) return mode;
  }
  return AllocationMode::kThesis;  // the scene's check admits only kAllocationModes
}

// r_z unset: r_yz, except where the allocation drops ũ3; there the design is told that ũ3 is
// dear (100 r_yz, the knee of the r_z sweep in docs/methods.md), so that ũ1 alone takes the
// in-plane error.
double RadialWeight(const LqrControllerSpec& l, AllocationMode mode) {
  if (l.r_z) return *l.r_z;
  return mode == AllocationMode::kCrossTrack ? 100.0 * l.r_yz : l.r_yz;
}

}  // namespace

// LQR formation control (§5): the design and its controller.
void CompileLqr(const SceneSpec& s, Model& m, Checker& check) {
  const OrbitParams& o = m.orbit;
  if (m.force_model != ForceModel::kPlate) {
    check.Error("controller.type", "\"lqr\" allocates drag and lift (K-6); set aero.force_model = \"plate\"");
  }
  if (!m.has_reference) {
    check.Error("controller.type", "\"lqr\" tracks a reference relative orbit: give reference.hcw_constants_m");
  }
  const LqrControllerSpec& l = s.controller.Family<LqrControllerSpec>();
  const SelectionSettings sel = SelectionSettingsOf(l);
  const RelativeModel plant = DesignPlant(s, m, check);
  const AllocationMode mode = AllocationModeOf(s);
  const auto report = std::make_shared<const LqrReport>(DesignLqr(
      plant, o.omega_rad_s, {l.r_x, l.r_yz, RadialWeight(l, mode)}, l.q, m.surface, mode, m.sat[0].k_mps2, sel));
  if (!report->solution.ok) {
    check.SolverFailure("controller.lqr", "the Riccati equation has no stabilising solution to 1e-8 for these weights "
                                  "(relative residual " + FormatNumber(report->solution.residual) + ")");
  }
  m.feature = std::make_shared<const LqrFeature>(report);
  m.controller = std::make_shared<LqrController>(report, m.surface);
}

const ControllerFamily kLqrFamily{
    .name = "lqr",
    .types = kLqrTypes,
    .types_doc = "lqr (§5)",
    .new_section = [] { return FamilySection::Of<LqrControllerSpec>(kLqrFamily.SectionKey()); },
    .compile = CompileLqr,
    .default_plots = LqrPlots,
    .study_covariance = LqrStudyCovariance,
    .study_covariance_doc = "lqr (controller.lqr.sigma_*, x' = −2ω z correlated)",
    .plates_move_every_step = true,
};

}  // namespace aeroform
