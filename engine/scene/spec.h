#pragma once
// The scene spec: plain structs as parsed from a scene file, before compilation.
//
// Each struct's `Visit` is its one field list: it drives parsing, defaults (the member
// initialisers), the resolved scene and the schema table of docs/scenes.md.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/families.h"
#include "engine/scene/family_section.h"
#include "engine/scene/field_meta.h"

namespace aeroform {

inline constexpr std::string_view kKinds[] = {"run", "study"};
inline constexpr std::string_view kStudyTypes[] = {"sweep", "monte_carlo"};
inline constexpr std::string_view kSpacings[] = {"linear", "log"};
inline constexpr std::string_view kPhysicsModels[] = {"linear", "perturbed"};
inline constexpr std::string_view kIntegrators[] = {"auto", "adams", "runge_kutta"};
inline constexpr std::string_view kForceModels[] = {"plate", "drag_only"};
/// controller.type's plain values, beside the families' (engine/scene/families.h).
inline constexpr std::string_view kPlainControllerTypes[] = {"none", "fixed", "scripted"};
inline constexpr std::string_view kExternalControllerType = "external";
inline constexpr std::string_view kZoneModels[] = {"fixed", "covariance"};
inline constexpr std::string_view kCameras[] = {"oxz", "3d"};
/// The plots every scene may draw; families add their own (ControllerFamily::plots).
inline constexpr std::string_view kCommonPlots[] = {"control", "angles", "phi", "rates", "distance", "clearance",
                                                    "zone", "lateral", "error", "hodograph", "density", "altitude",
                                                    "linear_difference"};
inline constexpr std::string_view kDensityModels[] = {"constant", "exponential", "gost2004"};

/// Keys of which a scene may give at most one; an override of one replaces the others.
inline constexpr std::array<std::array<std::string_view, 3>, 3> kExclusiveKeys = {{
    {"physics.altitude_km", "physics.orbit_radius_km", "physics.flow_speed_mps"},
    {"initial.relative_state", "initial.relative_hcw_constants_m", ""},
    {"time.duration_s", "time.duration_orbits", ""},
}};

/// [physics]: the reference orbit (models.md §1).
struct PhysicsSpec {
  std::string model = "linear";
  double mu_m3_s2 = 3.986004418e14;
  double earth_radius_km = 6371.0;
  std::optional<double> altitude_km = 340.0;  // unset when a radius or speed is given
  std::optional<double> orbit_radius_km;
  std::optional<double> flow_speed_mps;
  double j2 = 1082.6e-6;
  double earth_radius_j2_km = 6378.0;
  double inclination_deg = 51.7;
  double raan_deg = 0.0;
  double argument_of_latitude_deg = 0.0;
  std::string integrator = "auto";
  double rtol = 1e-14;
  double atol_m = 1e-7;
  double atol_mps = 1e-10;

  template <class V>
  void Visit(V& v) {
    v.Field("model", model, {.doc = "truth: linear (HCW about O), or perturbed (inertial, J2, density model; §6)",
                             .choices = kPhysicsModels});
    v.Field("mu_m3_s2", mu_m3_s2, {.unit = "m^3/s^2", .doc = "gravitational parameter μ",
                                   .min = 0, .min_open = true});
    v.Field("earth_radius_km", earth_radius_km,
            {.unit = "km", .doc = "mean Earth radius R_E for the altitude", .min = 0,
             .min_open = true});
    v.Field("altitude_km", altitude_km,
            {.unit = "km", .doc = "altitude h of the circular orbit, r0 = R_E + h (perturbed: R_E,J2 + h) unless r0 or V is given",
             .min = 0, .min_open = true});
    v.Field("orbit_radius_km", orbit_radius_km,
            {.unit = "km", .doc = "r0 directly (instead of altitude_km)", .min = 0,
             .min_open = true});
    v.Field("flow_speed_mps", flow_speed_mps,
            {.unit = "m/s", .doc = "V directly, r0 = μ/V² (instead of altitude_km)", .min = 0,
             .min_open = true});
    v.Field("j2", j2, {.doc = "J2 (perturbed model)", .min = 0});
    v.Field("earth_radius_j2_km", earth_radius_j2_km,
            {.unit = "km", .doc = "equatorial radius in the J2 term", .min = 0, .min_open = true});
    v.Field("inclination_deg", inclination_deg,
            {.unit = "deg", .doc = "perturbed: inclination of satellite 1's circular orbit", .min = 0, .max = 180});
    v.Field("raan_deg", raan_deg,
            {.unit = "deg", .doc = "perturbed: its right ascension of the ascending node at the epoch",
             .min = -360, .max = 360});
    v.Field("argument_of_latitude_deg", argument_of_latitude_deg,
            {.unit = "deg", .doc = "perturbed: its argument of latitude at the epoch", .min = -360, .max = 360});
    v.Field("integrator", integrator,
            {.doc = "perturbed: adams (CVODE), runge_kutta (ARKODE, Verner 6(5)), or auto: runge_kutta under "
                    "the LQR with the air on, adams otherwise",
             .choices = kIntegrators});
    v.Field("rtol", rtol, {.doc = "perturbed: the integrator's relative tolerance", .min = 1e-15, .max = 1e-3});
    v.Field("atol_m", atol_m, {.unit = "m", .doc = "perturbed: its absolute tolerance of positions",
                               .min = 0, .min_open = true});
    v.Field("atol_mps", atol_mps, {.unit = "m/s", .doc = "perturbed: its absolute tolerance of velocities",
                                   .min = 0, .min_open = true});
  }
};

/// [aero]: the atmosphere and the plate surface (models.md §3).
struct AeroSpec {
  std::string force_model = "plate";
  bool enabled = true;
  double density_kg_m3 = 1e-11;
  double epsilon = 0.1;
  double eta = 0.1;

  template <class V>
  void Visit(V& v) {
    v.Field("force_model", force_model,
            {.doc = "plate: (K-6) with lift; drag_only: §3.1, u = sin α2 − sin α1",
             .choices = kForceModels});
    v.Field("enabled", enabled, {.doc = "perturbed: false leaves the truth to gravity alone"});
    v.Field("density_kg_m3", density_kg_m3,
            {.unit = "kg/m^3", .doc = "air density ρ (constant); perturbed: what the controller assumes", .min = 0});
    v.Field("epsilon", epsilon, {.doc = "ε of (K-6)", .min = 0, .max = 1});
    v.Field("eta", eta, {.doc = "η = ν/V of (K-6)", .min = 0});
  }
};

/// [atmosphere]: the density model and its inputs (models.md §7); the linear model flies in the
/// constant aero.density_kg_m3.
struct AtmosphereSpec {
  std::string model = "constant";
  std::string epoch = "2012-01-01T00:00:00Z";
  double f107 = 125.0;
  double f81 = 125.0;
  double kp = 2.0;
  bool kp_three_hour = false;
  bool corotating = false;
  double reference_height_km = 340.0;
  double scale_height_km = 50.0;

  template <class V>
  void Visit(V& v) {
    v.Field("model", model,
            {.doc = "constant (aero.density_kg_m3), exponential, gost2004 (GOST R 25645.166-2004)",
             .choices = kDensityModels});
    v.Field("epoch", epoch, {.unit = "UTC", .doc = "epoch of t = 0, ISO 8601"});
    v.Field("f107", f107, {.unit = "sfu", .doc = "F10.7 of the previous day", .min = 0, .min_open = true});
    v.Field("f81", f81, {.unit = "sfu", .doc = "81-day mean F10.7", .min = 0, .min_open = true});
    v.Field("kp", kp, {.doc = "geomagnetic index Kp (daily), or kpp (3-hour)", .min = 0, .max = 9});
    v.Field("kp_three_hour", kp_three_hour, {.doc = "kp is the 3-hour kpp"});
    v.Field("corotating", corotating, {.doc = "perturbed: the air turns with the Earth (default: at rest)"});
    v.Field("reference_height_km", reference_height_km,
            {.unit = "km", .doc = "exponential: height of aero.density_kg_m3", .min = 0});
    v.Field("scale_height_km", scale_height_km,
            {.unit = "km", .doc = "exponential: scale height H", .min = 0, .min_open = true});
  }
};

/// [satellites.satN]: one satellite (models.md §3, §5.2).
struct SatelliteSpec {
  double mass_kg = 26.0;
  double plate_area_m2 = 0.6;
  double body_area_m2 = 0.1;
  double body_drag_coefficient = 2.2;
  double theta0_deg = 0.0;
  double phi0_deg = 90.0;
  double max_angular_accel_deg_s2 = 1.0;
  std::optional<double> max_angular_rate_deg_s;

  template <class V>
  void Visit(V& v) {
    v.Field("mass_kg", mass_kg, {.unit = "kg", .doc = "mass m", .min = 0, .min_open = true});
    v.Field("plate_area_m2", plate_area_m2,
            {.unit = "m^2", .doc = "plate area S", .min = 0, .min_open = true});
    v.Field("body_area_m2", body_area_m2,
            {.unit = "m^2", .doc = "body cross section S0", .min = 0});
    v.Field("body_drag_coefficient", body_drag_coefficient,
            {.doc = "body C_D in ½ρV²C_D S0", .min = 0});
    v.Field("theta0_deg", theta0_deg,
            {.unit = "deg", .doc = "initial plate θ (0 edge-on, 90 face-on)", .min = 0, .max = 90});
    v.Field("phi0_deg", phi0_deg,
            {.unit = "deg", .doc = "initial plate φ", .min = 0, .max = 360, .max_open = true});
    v.Field("max_angular_accel_deg_s2", max_angular_accel_deg_s2,
            {.unit = "deg/s^2", .doc = "plate angular-acceleration limit a_max", .min = 0,
             .min_open = true});
    v.Field("max_angular_rate_deg_s", max_angular_rate_deg_s,
            {.unit = "deg/s", .doc = "plate angular-rate limit (none if absent)", .min = 0,
             .min_open = true});
  }
};

/// [satellites]
struct SatellitesSpec {
  SatelliteSpec sat1;
  SatelliteSpec sat2;

  template <class V>
  void Visit(V& v) {
    v.Section("sat1", sat1);
    v.Section("sat2", sat2);
  }
};

/// [initial]: initial conditions (models.md §2).
struct InitialSpec {
  std::optional<Vec6> relative_state;
  std::optional<Vec6> relative_hcw_constants_m;
  Vec6 sat1_state{};

  template <class V>
  void Visit(V& v) {
    v.Field("relative_state", relative_state,
            {.unit = "m, m/s", .doc = "r2 − r1 at t = 0 as [x, y, z, x', y', z'] (default zero)"});
    v.Field("relative_hcw_constants_m", relative_hcw_constants_m,
            {.unit = "m", .doc = "the same as HCW constants [c1..c6] (instead of relative_state)"});
    v.Field("sat1_state", sat1_state,
            {.unit = "m, m/s", .doc = "satellite 1 about O at t = 0, [x, y, z, x', y', z']"});
  }
};

/// [zone]: a forbidden zone around satellite 1 in the Oxz plane (models.md §4.1): a fixed radius,
/// or the radius from the navigation covariance.
struct ZoneSpec {
  std::string model = "fixed";
  std::optional<double> radius_m;
  double sigma_position_m = 0.01;
  double sigma_velocity_mps = 1e-4;
  double probability_epsilon = 1e-6;
  double horizon_orbits = 1.0;
  double violation_tolerance_m = 1e-3;

  template <class V>
  void Visit(V& v) {
    v.Field("model", model,
            {.doc = "fixed: radius_m (no zone when absent); covariance: R = max R(t) over the horizon (§4.1)",
             .choices = kZoneModels});
    v.Field("radius_m", radius_m,
            {.unit = "m", .doc = "fixed zone radius R", .min = 0, .min_open = true});
    v.Field("sigma_position_m", sigma_position_m,
            {.unit = "m", .doc = "covariance: position knowledge σ per axis at t = 0", .min = 0,
             .min_open = true});
    v.Field("sigma_velocity_mps", sigma_velocity_mps,
            {.unit = "m/s", .doc = "covariance: velocity knowledge σ per axis at t = 0", .min = 0,
             .min_open = true});
    v.Field("probability_epsilon", probability_epsilon,
            {.doc = "covariance: the error is outside the 6-D χ-ellipsoid with this probability",
             .min = 0, .max = 1, .min_open = true, .max_open = true});
    v.Field("horizon_orbits", horizon_orbits,
            {.unit = "T_orb", .doc = "covariance: R is the maximum of R(t) over [0, horizon]", .min = 0,
             .max = 100, .min_open = true});
    v.Field("violation_tolerance_m", violation_tolerance_m,
            {.unit = "m", .doc = "violated when the clearance is below minus this", .min = 0});
  }
};

/// [reference]: a free reference relative orbit, drawn, and tracked by the LQR (models.md §5.4).
struct ReferenceSpec {
  std::optional<Vec6> hcw_constants_m;

  template <class V>
  void Visit(V& v) {
    v.Field("hcw_constants_m", hcw_constants_m,
            {.unit = "m", .doc = "reference relative orbit as HCW constants [c1..c6] (none if absent)"});
  }
};

/// [time]: steps and duration (models.md §2).
struct TimeSpec {
  double step_s = 1.0;
  int64_t frame_interval_steps = 10;
  std::optional<double> duration_s;
  std::optional<double> duration_orbits;

  template <class V>
  void Visit(V& v) {
    v.Field("step_s", step_s,
            {.unit = "s", .doc = "control and physics step", .min = 0, .min_open = true});
    v.Field("frame_interval_steps", frame_interval_steps,
            {.doc = "a frame every this many steps (whole number ≥ 1)", .min = 1});
    v.Field("duration_s", duration_s,
            {.unit = "s", .doc = "run length (default one orbit)", .min = 0, .min_open = true});
    v.Field("duration_orbits", duration_orbits,
            {.unit = "T_orb", .doc = "run length in orbits (instead of duration_s)", .min = 0,
             .min_open = true});
  }
};

/// [controller.fixed]
struct FixedControllerSpec {
  double theta1_deg = 45.0;
  double phi1_deg = 90.0;
  double theta2_deg = 0.0;
  double phi2_deg = 90.0;

  template <class V>
  void Visit(V& v) {
    constexpr FieldMeta theta{.unit = "deg", .doc = "commanded θ", .min = 0, .max = 90};
    constexpr FieldMeta phi{.unit = "deg", .doc = "commanded φ", .min = 0, .max = 360,
                            .max_open = true};
    v.Field("theta1_deg", theta1_deg, theta);
    v.Field("phi1_deg", phi1_deg, phi);
    v.Field("theta2_deg", theta2_deg, theta);
    v.Field("phi2_deg", phi2_deg, phi);
  }
};

/// [controller.scripted]: lists of [t_s, theta_deg, phi_deg], linearly interpolated.
struct ScriptedControllerSpec {
  std::vector<KeyframeRow> sat1;
  std::vector<KeyframeRow> sat2;

  template <class V>
  void Visit(V& v) {
    v.Field("sat1", sat1,
            {.unit = "s, deg, deg", .doc = "satellite 1: [[t, θ, φ], ...], t increasing"});
    v.Field("sat2", sat2,
            {.unit = "s, deg, deg", .doc = "satellite 2: [[t, θ, φ], ...], t increasing"});
  }
};

/// [controller]: the plain controllers' sections, and each family's own (its folder's spec.h).
struct ControllerSpec {
  std::string type = "none";
  FixedControllerSpec fixed;
  ScriptedControllerSpec scripted;
  FamilySections families;

  /// A family's section, e.g. controller.Family<LqrControllerSpec>().
  template <class S>
  const S& Family() const {
    return families.Get<S>();
  }

  template <class V>
  void Visit(V& v) {
    v.Field("type", type, {.doc = ControllerTypesDoc(), .choices = ControllerTypes()});
    v.Section("fixed", fixed);
    v.Section("scripted", scripted);
    for (FamilySection& section : CompleteFamilySections(families)) v.Section(section.key(), section);
  }
};

/// [view]: how frames look.
struct ViewSpec {
  int64_t width_px = 1280;
  int64_t height_px = 720;
  std::string camera = "oxz";
  double camera_azimuth_deg = 35.0;
  double camera_elevation_deg = 25.0;
  std::vector<std::string> plots = {"control", "angles", "distance"};  // per controller when not given
  bool antialias = true;
  int64_t msaa_samples = 0;
  int64_t png_compression_level = 1;
  double video_fps = 30.0;

  template <class V>
  void Visit(V& v) {
    v.Field("width_px", width_px, {.unit = "px", .doc = "frame width", .min = 64, .max = 7680});
    v.Field("height_px", height_px, {.unit = "px", .doc = "frame height", .min = 64, .max = 4320});
    v.Field("camera", camera,
            {.doc = "formation view: oxz (x right, z up, as the publications) or 3d", .choices = kCameras});
    v.Field("camera_azimuth_deg", camera_azimuth_deg,
            {.unit = "deg", .doc = "3d: camera turned about z from the +y (orbit normal) side", .min = -360,
             .max = 360});
    v.Field("camera_elevation_deg", camera_elevation_deg,
            {.unit = "deg", .doc = "3d: camera above the x-y plane", .min = -89, .max = 89});
    v.Field("plots", plots,
            {.doc = "plot strip, left to right, 1 to 4 of the valid names (default: the controller's)",
             .choices = PlotNames()});
    v.Field("antialias", antialias,
            {.doc = "smooth edges: analytic coverage for lines, discs, text and polygon edges"});
    v.Field("msaa_samples", msaa_samples,
            {.doc = "multisampling on top (0 or 4; for 3-D meshes; slow in software GL)", .min = 0,
             .max = 4});
    v.Field("png_compression_level", png_compression_level,
            {.doc = "deflate level of the frame PNGs (1 is fast, 9 is small)", .min = 0, .max = 9});
    v.Field("video_fps", video_fps,
            {.unit = "1/s", .doc = "frames per second of --video (one frame each frame interval)", .min = 1, .max = 240});
  }
};

/// [run]: requirements checked after the run (exit code 1 when one fails).
struct RunSpec {
  bool require_no_zone_violation = false;
  bool simulate = true;
  bool linear_twin = true;
  bool write_oem = false;
  bool review_page = true;
  double plate_travel_after_s = 0.0;

  template <class V>
  void Visit(V& v) {
    v.Field("require_no_zone_violation", require_no_zone_violation,
            {.doc = "fail (exit 1) when the deputy entered the zone beyond its tolerance"});
    v.Field("linear_twin", linear_twin,
            {.doc = "perturbed: fly the scene on the linear model alongside, for comparison (J_ratio, linear_difference)"});
    v.Field("simulate", simulate,
            {.doc = "false: the design and its analysis only (no steps; one frame at t = 0)"});
    v.Field("plate_travel_after_s", plate_travel_after_s,
            {.unit = "s", .doc = "> 0: summary.json also gives the plates' travel and rate reversals after this "
                                 "time (e.g. once the error has converged)", .min = 0});
    v.Field("review_page", review_page,
            {.doc = "write review.html beside the frames of a rendered run: frames and telemetry on one cursor "
                    "(also aeroform review)"});
    v.Field("write_oem", write_oem,
            {.doc = "write sat1.oem and sat2.oem, CCSDS OEM 2.0 (KVN): inertial (TOD) under the perturbed "
                    "model, about O in RTN axes under the linear one (also --oem)"});
  }
};

/// [study]: a sweep of one key of a base scene (kind = "study"); writes study.csv and chart.png.
struct StudySpec {
  std::string type = "sweep";
  std::string base;
  std::string parameter;
  std::vector<std::string> also;
  std::vector<double> values;
  std::optional<double> from;
  std::optional<double> to;
  int64_t count = 0;
  std::string spacing = "linear";
  std::string parameter2;
  std::vector<double> values2;
  std::optional<double> from2;
  std::optional<double> to2;
  int64_t count2 = 0;
  std::string spacing2 = "linear";
  std::vector<std::string> collect;
  std::vector<std::string> chart;
  std::string feasible;
  std::string transition_label = "feasible from here";
  std::vector<std::string> limits;
  std::vector<std::string> set;
  std::string select;
  std::string select_unless;
  std::string tie_break;
  double tie_tolerance = 1e-3;
  int64_t samples = 0;
  int64_t seed = 1;
  std::string covariance = "zone";
  std::optional<Vec6> sigma;

  template <class V>
  void Visit(V& v) {
    v.Field("type", type, {.doc = "sweep: the points of one key, or a grid of two; monte_carlo: `samples` random "
                                   "initial errors of the base scene", .choices = kStudyTypes});
    v.Field("base", base, {.doc = "the base scene file, relative to this file; a study as base makes each point "
                                   "that study, its best_* keys the point's results"});
    v.Field("parameter", parameter, {.doc = "the swept key path of the base scene, e.g. physics.altitude_km"});
    v.Field("also", also, {.doc = "further keys set to the same value as `parameter` (e.g. σ_x and σ_z)"});
    v.Field("values", values, {.doc = "the points (or from, to, count)"});
    v.Field("from", from, {.doc = "first point of an evenly spaced range"});
    v.Field("to", to, {.doc = "last point of the range"});
    v.Field("count", count, {.doc = "number of points of the range, at least 2 (0: none)", .min = 0, .max = 100000});
    v.Field("spacing", spacing, {.doc = "linear, or log (evenly spaced in log10; from and to > 0)", .choices = kSpacings});
    v.Field("parameter2", parameter2, {.doc = "a second swept key: the points form a grid, parameter outermost"});
    v.Field("values2", values2, {.doc = "its points (or from2, to2, count2)"});
    v.Field("from2", from2, {.doc = "first point of the second range"});
    v.Field("to2", to2, {.doc = "last point of the second range"});
    v.Field("count2", count2, {.doc = "number of points of the second range (0: none)", .min = 0, .max = 100000});
    v.Field("spacing2", spacing2, {.doc = "linear or log, for the second range", .choices = kSpacings});
    v.Field("collect", collect, {.doc = "summary.json result keys to collect, in study.csv order"});
    v.Field("chart", chart, {.doc = "collected keys drawn in chart.png, one panel each (default: the numeric ones)"});
    v.Field("feasible", feasible,
            {.doc = "a collected true/false key: points where it is false are shaded in chart.png"});
    v.Field("transition_label", transition_label,
            {.doc = "the label of the line where `feasible` changes"});
    v.Field("limits", limits,
            {.doc = "limit lines (contours on a grid) in chart.png, \"KEY=VALUE\", e.g. \"delta_alpha_deg=90\""});
    v.Field("set", set, {.doc = "\"KEY=VALUE\" settings of the base scene for every point, e.g. \"time.duration_orbits=4\""});
    v.Field("select", select, {.doc = "a collected key to maximise over the points: summary.json gets best_*"});
    v.Field("select_unless", select_unless, {.doc = "a collected true/false key: points where it is true are not selected"});
    v.Field("tie_break", tie_break, {.doc = "a collected key maximised among points within tie_tolerance of the best"});
    v.Field("tie_tolerance", tie_tolerance, {.doc = "relative tolerance of a tie in `select`", .min = 0});
    v.Field("samples", samples, {.doc = "monte_carlo: number of samples", .min = 0, .max = 1000000});
    v.Field("seed", seed, {.doc = "monte_carlo: seed; sample j's error depends on (seed, j) only", .min = 0});
    v.Field("covariance", covariance, {.doc = StudyCovariancesDoc(), .choices = StudyCovariances()});
    v.Field("sigma", sigma, {.unit = "m, m/s", .doc = "monte_carlo, covariance = diagonal: σ of [x, y, z, x', y', z']"});
  }
};

/// A whole scene file.
struct SceneSpec {
  std::string name;  // default: the scene file's stem
  std::string kind = "run";
  PhysicsSpec physics;
  AeroSpec aero;
  AtmosphereSpec atmosphere;
  SatellitesSpec satellites;
  InitialSpec initial;
  ZoneSpec zone;
  ReferenceSpec reference;
  TimeSpec time;
  ControllerSpec controller;
  ViewSpec view;
  RunSpec run;
  StudySpec study;

  template <class V>
  void Visit(V& v) {
    v.Field("name", name, {.doc = "scene name (default: the file's stem)"});
    v.Field("kind", kind, {.doc = "run: a single run; study: many runs of a base scene ([study])", .choices = kKinds});
    v.Section("physics", physics);
    v.Section("aero", aero);
    v.Section("atmosphere", atmosphere);
    v.Section("satellites", satellites);
    v.Section("initial", initial);
    v.Section("zone", zone);
    v.Section("reference", reference);
    v.Section("time", time);
    v.Section("controller", controller);
    v.Section("view", view);
    v.Section("run", run);
    v.Section("study", study);
  }
};

}  // namespace aeroform
