#include "engine/output/summary.h"

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>

#include "engine/avoidance/avoidance.h"
#include "engine/avoidance/controller.h"
#include "engine/core/units.h"
#include "engine/formation/lqr_controller.h"
#include "engine/thrust/controller.h"

namespace aeroform {
namespace {

nlohmann::ordered_json Array(const Vector6d& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < 6; ++i) a.push_back(v(i));
  return a;
}

// What re-planning in flight did (docs/methods.md, "Re-planning in flight").
void ReplanResults(const State& final_state, nlohmann::ordered_json& out) {
  const auto* memory = dynamic_cast<const AvoidanceMemory*>(final_state.controller_memory.get());
  out["replans"] = memory ? memory->replans : 0;
  out["replan_failures"] = memory ? memory->failures : 0;
  out["replan_max_correction_u"] = memory ? memory->max_correction_u : 0.0;
  out["replanned_end_time_s"] = memory ? nlohmann::ordered_json(memory->law.end_s) : nlohmann::ordered_json();
}

std::optional<double> When(bool ok, double v) { return ok ? std::optional<double>(v) : std::nullopt; }

nlohmann::ordered_json OrNull(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json();
}

// The named results of collision avoidance (docs/methods.md, "Collision avoidance"), null where they do not apply.
void AvoidanceResults(const Model& m, const SummaryInfo& info, nlohmann::ordered_json& out) {
  const AvoidanceReport& a = *m.avoidance;
  const double period = m.orbit.period_s;
  const bool entered = a.prediction.entered;
  const LinearLawPlan* lin = a.linear ? &*a.linear : nullptr;
  const bool flies = a.flies();
  out["zone_radius_m"] = a.zone_radius_m;
  out["entered"] = entered;
  out["entry_time_s"] = OrNull(When(entered, a.prediction.entry_time_s));
  out["closest_approach_m"] = a.prediction.closest_approach_m;
  out["closest_approach_time_s"] = a.prediction.closest_approach_time_s;
  out["lead_orbits"] = a.lead_orbits;
  out["start_time_s"] = OrNull(When(entered, a.start_time_s));
  out["start_time_clamped_to_zero"] = a.lead_clamped;
  out["realisable"] = lin ? nlohmann::ordered_json(lin->realisable) : nlohmann::ordered_json();
  out["solver"] = lin ? nlohmann::ordered_json(lin->solver) : nlohmann::ordered_json();
  out["u0"] = OrNull(When(flies, lin ? lin->u0 : 0.0));
  out["smallest_admissible_abs_u0"] = OrNull(lin ? lin->smallest_abs_u0 : std::nullopt);
  out["required_abs_u0"] = OrNull(lin && !lin->realisable ? lin->required_abs_u0 : std::nullopt);
  out["delta_alpha_deg"] = OrNull(When(flies, flies ? RadToDeg(std::asin(std::abs(lin->u0))) : 0.0));
  out["turning_satellite"] =
      flies ? nlohmann::ordered_json(lin->u0 < 0.0 ? 1 : 2) : nlohmann::ordered_json();
  const double t_T = flies ? lin->tangency_time_s : 0.0;
  for (const auto& [key, value] :
       {std::pair{"tangency_time_s", t_T}, std::pair{"maneuver_duration_s", t_T - a.start_time_s},
        std::pair{"tangency_after_entry_s", t_T - a.prediction.entry_time_s}}) {
    out[key] = OrNull(When(flies, value));
    const std::string k(key);
    if (k != "tangency_time_s") out[k.substr(0, k.size() - 2) + "_orbits"] = OrNull(When(flies, value / period));
  }
  out["tangency_state"] = flies ? Array(a.tangency_state_O) : nlohmann::ordered_json();
  const std::optional<double> q_lin = When(flies, flies ? lin->q : 0.0);
  const std::optional<double> q_free = When(flies, flies ? -a.optimal_free_t->control.cost_s : 0.0);
  const std::optional<double> q_fixed = When(flies, flies ? -a.optimal_fixed_t->cost_s : 0.0);
  for (const auto& [key, q] : {std::pair{"Q_linear", q_lin}, std::pair{"Q_optimal_free_T", q_free},
                               std::pair{"Q_optimal_fixed_T", q_fixed}}) {
    out[key] = OrNull(q);
    out[std::string(key) + "_orbits"] = OrNull(q ? std::optional<double>(*q / period) : std::nullopt);
  }
  out["optimal_T_s"] =
      OrNull(When(flies, flies ? a.start_time_s + a.optimal_free_t->control.tau_s : 0.0));
  out["optimal_T_constrained"] =
      flies ? nlohmann::ordered_json(a.optimal_free_t->constrained) : nlohmann::ordered_json();
  out["planned_min_distance_m"] = OrNull(When(flies, a.planned_min_distance_m));
  out["planned_min_distance_time_s"] = OrNull(When(flies, a.planned_min_distance_time_s));
  out["planned_reenters_zone"] = flies ? nlohmann::ordered_json(a.planned_reenters_zone) : nlohmann::ordered_json();
  out["flown_law"] = flies ? (a.fly_optimal ? "optimal_free_T" : "linear") : "none";
  out["zone_violated"] = info.zone_violated;
}

// The named results of LQR formation control (docs/methods.md, "Formation control with drag and lift").
void LqrResults(const Model& m, const SummaryInfo& info, nlohmann::ordered_json& out) {
  const LqrReport& l = *m.lqr;
  nlohmann::ordered_json k = nlohmann::ordered_json::array();
  for (int i = 0; i < 3; ++i) {
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int j = 0; j < 6; ++j) row.push_back(l.solution.k(i, j));
    k.push_back(row);
  }
  out["K"] = k;
  nlohmann::ordered_json eig = nlohmann::ordered_json::array();
  for (const auto& e : l.solution.closed_loop_eigenvalues) eig.push_back({e.real(), e.imag()});
  out["closed_loop_eigenvalues"] = eig;
  out["stability_degree"] = l.solution.stability_degree;
  out["riccati_relative_residual"] = l.solution.residual;
  out["stability_degree_inplane"] = l.saturation.stability_degree_inplane;
  out["stability_degree_outofplane"] = l.saturation.stability_degree_outofplane;
  out["saturation_ratio_u1"] = l.saturation.ratio_u1;
  out["saturation_ratio_lateral"] = l.saturation.ratio_lateral;
  out["saturates"] = l.saturation.saturates;
  out["limit_u1"] = l.limit_u1;
  out["limit_lateral"] = l.limit_lateral;
  nlohmann::ordered_json in_plane = nlohmann::ordered_json::array(), out_of_plane = in_plane, drift = in_plane;
  for (const Vector6d& c : info.orbit_error_constants) {
    in_plane.push_back(std::hypot(c(1), c(2)));
    out_of_plane.push_back(std::hypot(c(4), c(5)));
    drift.push_back(c(0));
  }
  out["error_amplitude_inplane_m"] = in_plane;
  out["error_amplitude_outofplane_m"] = out_of_plane;
  out["error_drift_c1_m"] = drift;
  // the last whole orbit's amplitudes as numbers, for studies to collect
  out["final_error_amplitude_inplane_m"] = in_plane.empty() ? nlohmann::ordered_json() : in_plane.back();
  out["final_error_amplitude_outofplane_m"] = out_of_plane.empty() ? nlohmann::ordered_json() : out_of_plane.back();
  out["unrealised_fraction"] = info.unrealised_fraction;
  out["J"] = info.j_mps2;
  out["J_lqr"] = info.lqr_cost;
  if (m.linear_twin) {
    out["J_lqr_linear"] = info.lqr_cost_linear;
    out["J_ratio"] = info.lqr_cost_linear > 0.0 ? nlohmann::ordered_json(info.lqr_cost / info.lqr_cost_linear)
                                                : nlohmann::ordered_json();
  }
}

// The time-optimal manoeuvre's results (§8): both schemes' times, costates and checks.
void ThrustResults(const Model& m, const RunResult& run, nlohmann::ordered_json& out) {
  const ThrustReport& r = *m.thrust;
  const ThrustSolutions& s = r.solutions;
  const double lambda = r.scales.lambda_rad_s;
  const std::pair<const char*, double> times[] = {{"t_joint", s.joint.t_f}, {"t_long", s.longitudinal.t_f},
                                                  {"t_lat", s.lateral.t_f}, {"t_sequential", s.t_sequential()}};
  for (const auto& [key, t] : times) out[key] = t;
  if (r.dimensional) {
    for (const auto& [key, t] : times) out[std::string(key) + "_s"] = t / lambda;
  }
  const auto costates = [](const ThrustState& p) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();
    for (int i = 0; i < 6; ++i) a.push_back(p(i));
    return a;
  };
  out["initial_costates"] = costates(s.joint.psi0);
  out["initial_costates_long"] = costates(s.longitudinal.psi0);
  out["initial_costates_lat"] = costates(s.lateral.psi0);
  // the flown scheme's smooth arcs (the lateral stage's switches are flips by definition)
  const double rate = r.sequential ? s.longitudinal.max_turn_rate_deg : s.joint.max_turn_rate_deg;
  out["max_thrust_turn_rate_deg_per_unit"] = rate;
  if (r.dimensional) out["max_thrust_turn_rate_deg_s"] = rate * lambda;
  out["flown_scheme"] = r.sequential ? "sequential" : "joint";
  out["length_unit_K_m"] = r.scales.LengthM();
  out["boundary_conditions"] = costates(r.x0);
  nlohmann::ordered_json checks;
  for (const auto& [name, one] : {std::pair{"joint", &s.joint}, std::pair{"longitudinal", &s.longitudinal},
                                  std::pair{"lateral", &s.lateral}}) {
    checks[name] = {{"final_residual", one->final_residual},
                    {"max_abs_hamiltonian", one->max_abs_hamiltonian},
                    {"max_thrust_law_error", one->max_thrust_law_error},
                    {"t_f_last_step", one->t_f_last_step}};
  }
  out["optimality_checks"] = checks;
  // the loop flies the programme with the thrust held over each step
  out["final_miss_m"] = (run.final_state.sat[1].x_O - run.final_state.sat[0].x_O).head<3>().norm();
}

// The perturbed model's results (§6): both satellites' inertial states, what the truth saw.
void TruthResults(const Model& m, const RunResult& run, const SummaryInfo& info, nlohmann::ordered_json& out) {
  const State start = InitialState(m);
  for (size_t i = 0; i < 2; ++i) {
    const std::string sat = "sat" + std::to_string(i + 1);
    out[sat + "_initial_eci"] = Array(start.truth->x_I[i]);
    out[sat + "_final_eci"] = Array(run.final_state.truth->x_I[i]);
  }
  const TruthStatistics& t = info.truth;
  const bool any = run.ticks_done > 0;
  out["sat1_height_min_m"] = OrNull(When(any, t.height1_min_m));
  out["sat1_height_max_m"] = OrNull(When(any, t.height1_max_m));
  out["sat1_density_min_kg_m3"] = OrNull(When(any, t.density1_min_kg_m3));
  out["sat1_density_max_kg_m3"] = OrNull(When(any, t.density1_max_kg_m3));
  out["sat1_density_mean_kg_m3"] = OrNull(When(any, t.density1_mean_kg_m3));
  out["assumed_density_kg_m3"] = m.density_kg_m3;
  out["linear_difference_max_m"] = t.linear_difference_max_m;
  out["linear_difference_max_time_s"] = t.linear_difference_max_time_s;
  out["linear_difference_final_m"] = t.linear_difference_final_m;
}

}  // namespace

void AddRunStatistics(const TelemetryRecorder& recorder, SummaryInfo& info) {
  info.min_distance_m = recorder.min_distance_m();
  info.min_distance_time_s = recorder.min_distance_time_s();
  info.zone_violated = recorder.zone_violated();
  info.unrealised_fraction = recorder.unrealised_fraction();
  info.j_mps2 = recorder.j_mps2();
  info.orbit_error_constants = recorder.orbit_error_constants();
  info.lqr_cost = recorder.lqr_cost();
  info.lqr_cost_linear = recorder.lqr_cost_linear();
  info.truth = recorder.truth();
  info.plates = recorder.plate_motion();
}

std::string SummaryJson(const Model& m, const RunResult& run, const SummaryInfo& info) {
  nlohmann::ordered_json j;
  j["status"] = info.status;
  if (!info.message.empty()) j["message"] = info.message;
  j["valid_frames"] = info.valid_frames;
  j["valid_until_s"] = info.valid_until_s;
  j["scene"] = {{"name", m.name}, {"kind", info.kind}, {"file", info.scene_file}};

  nlohmann::ordered_json settings;
  settings["model"] = m.dynamics ? std::string(m.dynamics->Name()) : "linear";
  settings["force_model"] = m.force_model == ForceModel::kPlate ? "plate" : "drag_only";
  settings["controller"] = std::string(m.controller->Name());
  settings["orbit_radius_m"] = m.orbit.r0_m;
  settings["orbital_rate_rad_s"] = m.orbit.omega_rad_s;
  settings["orbital_period_s"] = m.orbit.period_s;
  settings["flow_speed_mps"] = m.orbit.flow_speed_mps;
  settings["density_kg_m3"] = m.density_kg_m3;
  settings["k_mps2"] = {m.sat[0].k_mps2, m.sat[1].k_mps2};
  settings["B_x_mps2"] = m.b_x_mps2;
  settings["step_s"] = m.step_s;
  settings["frame_interval_steps"] = m.frame_interval_steps;
  settings["steps"] = m.n_ticks;
  settings["duration_s"] = m.TimeOf(m.n_ticks);
  settings["duration_orbits"] = m.TimeOf(m.n_ticks) / m.orbit.period_s;
  j["settings"] = settings;

  const Vector6d rel = run.final_state.sat[1].x_O - run.final_state.sat[0].x_O;
  nlohmann::ordered_json results;
  results["steps_done"] = run.ticks_done;
  results["final_time_s"] = m.TimeOf(run.ticks_done);
  results["final_relative_state"] = Array(rel);
  results["final_relative_hcw_constants_m"] = Array(HcwConstantsFromState(rel, m.orbit.omega_rad_s));
  results["min_distance_m"] = info.min_distance_m;
  results["min_distance_time_s"] = info.min_distance_time_s;
  results["control_effort_s"] = run.final_state.control_effort_s;
  // how far the plates turned and how often they reversed (chatter shows here)
  const PlateMotion& p = info.plates;
  results["plate_travel_deg"] = {RadToDeg(p.travel_rad[0]), RadToDeg(p.travel_rad[1])};
  results["plate_rate_reversals"] = {p.reversals[0], p.reversals[1]};
  // the larger of the two, as numbers a study can collect and chart
  results["plate_travel_max_deg"] = RadToDeg(std::max(p.travel_rad[0], p.travel_rad[1]));
  results["plate_rate_reversals_max"] = std::max(p.reversals[0], p.reversals[1]);
  if (m.plate_travel_after_s > 0.0) {
    results["plate_travel_after_s"] = m.plate_travel_after_s;
    results["plate_travel_after_deg"] = {RadToDeg(p.travel_after_rad[0]), RadToDeg(p.travel_after_rad[1])};
    results["plate_rate_reversals_after"] = {p.reversals_after[0], p.reversals_after[1]};
  }
  if (m.zone_radius_m > 0.0) {
    results["zone_radius_m"] = m.zone_radius_m;
    if (m.zone_chi > 0.0) results["zone_radius_max_time_s"] = m.zone_radius_time_s;
    results["zone_violated"] = info.zone_violated;
  }
  if (m.lqr) LqrResults(m, info, results);
  if (m.dynamics) TruthResults(m, run, info, results);
  if (m.thrust) ThrustResults(m, run, results);
  if (m.avoidance) {
    AvoidanceResults(m, info, results);
    if (m.avoidance->replan_interval_s > 0.0) ReplanResults(run.final_state, results);
    // the realised control, slew-limited, beside the plan's Q
    results["Q_simulated"] = 0.0 - run.final_state.control_effort_s;
  }
  j["results"] = results;

  const double total_s = info.wall_s > 0 ? info.wall_s : info.simulation_s;
  j["timings"] = {{"simulation_s", info.simulation_s},
                  {"rendering_s", info.rendering_s},
                  {"encoding_cpu_s", info.encoding_s},
                  {"wall_s", total_s},
                  {"simulated_s_per_wall_s",
                   info.simulation_s > 0 ? m.TimeOf(run.ticks_done) / info.simulation_s : 0.0},
                  {"frames_per_s",
                   total_s > 0 ? static_cast<double>(info.valid_frames) / total_s : 0.0}};
  j["versions"] = {{"aeroform", info.version},
                   {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." +
                                 std::to_string(EIGEN_MAJOR_VERSION) + "." +
                                 std::to_string(EIGEN_MINOR_VERSION)}};
  if (!info.gl_backend.empty()) {
    j["versions"]["gl_backend"] = info.gl_backend;
    j["versions"]["gl_renderer"] = info.gl_renderer;
  }
  return j.dump(2) + "\n";
}

}  // namespace aeroform
