// Scene compilation: consistency checks and every derived constant, into a const Model.
#include <atomic>
#include <cmath>
#include <cstdio>

#include "engine/atmosphere/sun.h"
#include "engine/core/controller.h"
#include "engine/core/zone.h"
#include "engine/external/external_controller.h"
#include "engine/io/assets.h"
#include "engine/core/units.h"
#include "engine/perturbed/perturbed.h"
#include "engine/scene/checker.h"
#include "engine/scene/families.h"
#include "engine/scene/family.h"
#include "engine/scene/format.h"
#include "engine/scene/scene.h"
#include "engine/scene/truth.h"

namespace aeroform {

namespace {

PlateAngles AnglesDeg(double theta_deg, double phi_deg) {
  return {DegToRad(theta_deg), DegToRad(phi_deg)};
}

// The GOST tables, read once per process (studies compile many scenes).
std::shared_ptr<const Gost2004Tables> SharedGostTables() {
  static const auto tables = std::make_shared<const Gost2004Tables>(LoadGost2004(AssetsDir() + "/gost2004"));
  return tables;
}

// The truth model of §6 for a compiled (linear) model `m`: satellite 1 on its circular orbit,
// satellite 2 from the relative state; the linear model stays as the controller's and the twin's.
void CompilePerturbed(const SceneSpec& s, Model& m, Checker& check) {
  const PhysicsSpec& p = s.physics;
  if (m.x0_O[0] != Vector6d::Zero()) {
    check.Error("initial.sat1_state", "the perturbed model centres on satellite 1: give only the relative state");
  }
  if (p.flow_speed_mps) {
    check.Error("physics.flow_speed_mps", "the perturbed model takes the orbit's altitude_km or orbit_radius_km");
  }
  PerturbedSettings t;
  t.gravity = TruthGravityOf(s);
  t.aerodynamics = s.aero.enabled;
  t.corotating_atmosphere = s.atmosphere.corotating;
  const AtmosphereSpec& a = s.atmosphere;
  t.density.model = a.model == "gost2004"      ? DensityModel::kGost2004
                    : a.model == "exponential" ? DensityModel::kExponential
                                               : DensityModel::kConstant;
  t.density.constant_kg_m3 = s.aero.density_kg_m3;
  t.density.reference_height_km = a.reference_height_km;
  t.density.scale_height_km = a.scale_height_km;
  t.density.weather = {a.f107, a.f81, a.kp, a.kp_three_hour};
  if (t.density.model == DensityModel::kGost2004) {
    try {
      t.tables = SharedGostTables();
    } catch (const std::exception& e) {
      check.Error("atmosphere.model", std::string("cannot read the GOST tables: ") + e.what());
    }
  }
  t.epoch = ParseEpoch(a.epoch).value_or(Epoch{});
  // Adams loses its history at every restart, and the LQR's plates restart it at every tick
  // (scripted plates hold between keyframes, where Adams is the cheaper: docs/performance.md)
  const ControllerFamily* family = FamilyOf(s.controller.type);
  const bool plates_move = s.aero.enabled && (family ? family->plates_move_every_step
                                                     : s.controller.type == kExternalControllerType);
  t.method = p.integrator == "runge_kutta" || (p.integrator == "auto" && plates_move) ? OdeMethod::kRungeKutta
                                                                                       : OdeMethod::kAdams;
  t.rtol = p.rtol;
  t.atol_m = p.atol_m;
  t.atol_mps = p.atol_mps;
  t.x0_I[0] = Satellite1Start_I(s, m);
  t.x0_I[1] = InertialOfRelative(t.x0_I[0], m.x0_O[1] - m.x0_O[0]);
  if (!check.Empty()) return;
  if (s.run.linear_twin) m.linear_twin = std::make_shared<const Model>(m);
  m.dynamics = std::make_shared<const PerturbedDynamics>(std::move(t));
}

// The reference orbit of O (§1).
void CompileOrbit(const SceneSpec& s, Model& m, Checker& check) {
  OrbitParams& o = m.orbit;
  o.mu_m3_s2 = s.physics.mu_m3_s2;
  if (s.physics.orbit_radius_km) {
    o.r0_m = *s.physics.orbit_radius_km * kMPerKm;
  } else if (s.physics.flow_speed_mps) {
    o.r0_m = o.mu_m3_s2 / (*s.physics.flow_speed_mps * *s.physics.flow_speed_mps);
  } else {
    // the perturbed model starts satellite 1 at |R1| = R_E,J2 + h (§6)
    const double base_km = s.physics.model == "perturbed" ? s.physics.earth_radius_j2_km : s.physics.earth_radius_km;
    o.r0_m = (base_km + s.physics.altitude_km.value_or(340.0)) * kMPerKm;
  }
  const double earth_radius_m = s.physics.earth_radius_km * kMPerKm;
  if (o.r0_m <= earth_radius_m) {
    // the key that set the radius: on the altitude path only a small R_E,J2 can put it inside
    const std::string key = s.physics.orbit_radius_km  ? "physics.orbit_radius_km"
                            : s.physics.flow_speed_mps ? "physics.flow_speed_mps"
                                                       : "physics.earth_radius_j2_km";
    check.Error(key, "gives an orbit radius of " + FormatNumber(o.r0_m / kMPerKm) +
                         " km, inside the Earth (earth_radius_km = " +
                         FormatNumber(s.physics.earth_radius_km) + ")");
  }
  o.omega_rad_s = std::sqrt(o.mu_m3_s2 / (o.r0_m * o.r0_m * o.r0_m));
  o.period_s = 2.0 * kPi / o.omega_rad_s;
  o.flow_speed_mps = s.physics.flow_speed_mps.value_or(std::sqrt(o.mu_m3_s2 / o.r0_m));
}

// Aerodynamics and the satellites (§3, §5.2).
void CompileSatellites(const SceneSpec& s, Model& m) {
  const OrbitParams& o = m.orbit;
  m.force_model = s.aero.force_model == "drag_only" ? ForceModel::kDragOnly : ForceModel::kPlate;
  m.density_kg_m3 = s.aero.density_kg_m3;
  m.surface = {s.aero.epsilon, s.aero.eta};
  const double q_per_kg = m.density_kg_m3 * o.flow_speed_mps * o.flow_speed_mps;  // ρV²
  const SatelliteSpec* sat_specs[2] = {&s.satellites.sat1, &s.satellites.sat2};
  for (size_t i = 0; i < 2; ++i) {
    const SatelliteSpec& in = *sat_specs[i];
    SatelliteParams& out = m.sat[i];
    out.mass_kg = in.mass_kg;
    out.plate_area_m2 = in.plate_area_m2;
    out.body_area_m2 = in.body_area_m2;
    out.body_drag_coefficient = in.body_drag_coefficient;
    out.k_mps2 = q_per_kg * in.plate_area_m2 / in.mass_kg;
    out.body_accel_mps2 = 0.5 * q_per_kg * in.body_drag_coefficient * in.body_area_m2 / in.mass_kg;
    out.slew.max_accel_rad_s2 = DegToRad(in.max_angular_accel_deg_s2);
    if (in.max_angular_rate_deg_s) out.slew.max_rate_rad_s = DegToRad(*in.max_angular_rate_deg_s);
    out.plate0 = AnglesDeg(in.theta0_deg, in.phi0_deg);
  }
  m.b_x_mps2 = -m.sat[0].k_mps2 * (1.0 - m.surface.epsilon);
}

// The initial conditions (§2), the zone (§4.1) and the reference orbit.
void CompileStartAndZone(const SceneSpec& s, Model& m, Checker& check) {
  const OrbitParams& o = m.orbit;
  Vector6d rel = Vector6d::Zero();
  if (s.initial.relative_state) {
    rel = Eigen::Map<const Vector6d>(s.initial.relative_state->data());
  } else if (s.initial.relative_hcw_constants_m) {
    rel = StateFromHcwConstants(Eigen::Map<const Vector6d>(s.initial.relative_hcw_constants_m->data()),
                                o.omega_rad_s);
  }
  m.x0_O[0] = Eigen::Map<const Vector6d>(s.initial.sat1_state.data());
  m.x0_O[1] = m.x0_O[0] + rel;

  // zone (§4.1) and reference orbit
  m.zone_tolerance_m = s.zone.violation_tolerance_m;
  if (s.zone.model == "covariance") {
    if (s.zone.radius_m) {
      check.Error("zone.radius_m", "a covariance zone computes its radius; give zone.radius_m only "
                                   "with zone.model = \"fixed\"");
    }
    m.zone_chi = std::sqrt(ChiSquare6Quantile(s.zone.probability_epsilon));
    m.zone_p0 = InitialErrorCovariance(s.zone.sigma_position_m, s.zone.sigma_velocity_mps);
    const ZoneProfile profile =
        ZoneRadiusProfile(m.zone_p0, o.omega_rad_s, m.zone_chi, s.zone.horizon_orbits * o.period_s, 1.0);
    m.zone_radius_m = profile.max_radius_m;
    m.zone_radius_time_s = profile.max_time_s;
  } else {
    m.zone_radius_m = s.zone.radius_m.value_or(0.0);
  }
  if (s.reference.hcw_constants_m) {
    m.has_reference = true;
    m.reference_c_m = Eigen::Map<const Vector6d>(s.reference.hcw_constants_m->data());
  }
}

// Time (§2): a duration becomes ceil(duration / step) ticks.
void CompileTime(const SceneSpec& s, Model& m, Checker& check) {
  const OrbitParams& o = m.orbit;
  m.step_s = s.time.step_s;
  m.frame_interval_steps = s.time.frame_interval_steps;
  const double duration_s = s.time.duration_s ? *s.time.duration_s
                            : s.time.duration_orbits ? *s.time.duration_orbits * o.period_s
                                                     : o.period_s;
  const int64_t run_ticks =
      TicksOf(duration_s, m.step_s, s.time.duration_orbits ? "time.duration_orbits" : "time.duration_s", "the run", check);
  m.n_ticks = s.run.simulate ? run_ticks : 0;
  m.phi_step = HcwTransition(o.omega_rad_s, m.step_s);
  m.gamma_step = HcwForceInput(o.omega_rad_s, m.step_s);
}

// The scripted attitudes, checked whatever the controller type.
std::array<std::vector<Keyframe>, 2> CompileKeyframes(const SceneSpec& s, Checker& check) {
  std::array<std::vector<Keyframe>, 2> keyframes;
  const std::vector<KeyframeRow>* rows[2] = {&s.controller.scripted.sat1,
                                             &s.controller.scripted.sat2};
  for (size_t i = 0; i < 2; ++i) {
    const std::string key = "controller.scripted.sat" + std::to_string(i + 1);
    for (size_t j = 0; j < rows[i]->size(); ++j) {
      const KeyframeRow& r = (*rows[i])[j];
      const std::string row_key = key + "[" + std::to_string(j) + "]";
      if (r[0] < 0.0) check.Error(row_key, "time must be >= 0, got " + FormatNumber(r[0]));
      if (j > 0 && !(r[0] > (*rows[i])[j - 1][0])) {
        check.Error(row_key, "times must increase, got " + FormatNumber(r[0]) + " after " +
                                 FormatNumber((*rows[i])[j - 1][0]));
      }
      if (r[1] < 0.0 || r[1] > 90.0) {
        check.Error(row_key, "theta must be in [0, 90] deg, got " + FormatNumber(r[1]));
      }
      keyframes[i].push_back({r[0], AnglesDeg(r[1], r[2])});
    }
  }

  return keyframes;
}

// The atmosphere keys' checks against the physics model.
void CheckAtmosphere(const SceneSpec& s, Checker& check) {
  if (!ParseEpoch(s.atmosphere.epoch)) {
    check.Error("atmosphere.epoch", "expected an ISO 8601 UTC date, e.g. \"2012-01-01T00:00:00Z\" "
                                    "(years 1900-2100), got " + FormatTomlString(s.atmosphere.epoch));
  }
  if (s.physics.model == "linear" && s.atmosphere.model != "constant") {
    check.Error("atmosphere.model", "the linear model flies in the constant aero.density_kg_m3; " +
                                        FormatTomlString(s.atmosphere.model) +
                                        " needs the perturbed model");
  }
  if (s.physics.model == "linear" && !s.aero.enabled) {
    check.Error("aero.enabled", "only the perturbed model's truth can fly without aerodynamics; "
                                "set physics.model = \"perturbed\"");
  }
}

// The view keys the model's compiler checks.
void CheckView(const SceneSpec& s, Checker& check) {
  if (s.view.plots.empty() || s.view.plots.size() > 4) {
    check.Error("view.plots", "give 1 to 4 plots, got " + std::to_string(s.view.plots.size()));
  }
  if (s.view.msaa_samples != 0 && s.view.msaa_samples != 4) {
    check.Error("view.msaa_samples", "must be 0 or 4, got " + std::to_string(s.view.msaa_samples));
  }
}

}  // namespace

namespace {
std::atomic<int64_t> g_scenes_compiled{0};
}  // namespace

int64_t ScenesCompiled() { return g_scenes_compiled; }

Result<std::shared_ptr<const Model>> CompileScene(const ParsedScene& scene, const CompileOptions& options) {
  ++g_scenes_compiled;
  const SceneSpec& s = scene.spec;
  Checker check(scene);
  auto model = std::make_shared<Model>();
  Model& m = *model;
  m.name = s.name;
  check.Exclusive();
  CompileOrbit(s, m, check);
  CompileSatellites(s, m);
  CompileStartAndZone(s, m, check);
  CompileTime(s, m, check);
  const std::array<std::vector<Keyframe>, 2> keyframes = CompileKeyframes(s, check);

  // controller
  const std::string& type = s.controller.type;
  if (type == "none") {
    m.controller = std::make_shared<FixedController>(
        "none", std::array<PlateAngles, 2>{m.sat[0].plate0, m.sat[1].plate0});
  } else if (type == "fixed") {
    const FixedControllerSpec& f = s.controller.fixed;
    m.controller = std::make_shared<FixedController>(
        "fixed", std::array<PlateAngles, 2>{AnglesDeg(f.theta1_deg, f.phi1_deg),
                                            AnglesDeg(f.theta2_deg, f.phi2_deg)});
  } else if (type == "scripted") {
    m.controller = std::make_shared<ScriptedController>(keyframes);
  } else if (type == "external") {
    if (!options.external_law) {
      check.Error("controller.type", "\"external\" flies a controller written in Python "
                                     "(aeroform.Simulation(scene, controller=f)); here there is none to call");
    }
    m.controller = std::make_shared<ExternalController>();
  }
  if (const ControllerFamily* family = FamilyOf(type)) family->compile(s, m, check);
  m.require_no_zone_violation = s.run.require_no_zone_violation;
  m.plate_travel_after_s = s.run.plate_travel_after_s;

  CheckAtmosphere(s, check);
  if (s.physics.model == "perturbed") CompilePerturbed(s, m, check);
  CheckView(s, check);

  Result<std::shared_ptr<const Model>> result;
  result.diagnostics = check.Take();
  if (result.diagnostics.empty()) result.value = std::move(model);
  return result;
}

}  // namespace aeroform
