#include "engine/output/summary.h"

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>

#include "engine/core/feature.h"
#include "engine/core/units.h"
#include "engine/output/results.h"

namespace aeroform {
namespace {

// The perturbed model's results (§6): both satellites' inertial states, what the truth saw.
void TruthResults(const Model& m, const RunResult& run, const SummaryInfo& info, nlohmann::ordered_json& out) {
  const State start = InitialState(m);
  for (size_t i = 0; i < 2; ++i) {
    const std::string sat = "sat" + std::to_string(i + 1);
    out[sat + "_initial_eci"] = JsonArray(start.truth->x_I[i]);
    out[sat + "_final_eci"] = JsonArray(run.final_state.truth->x_I[i]);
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
  info.controller_cost = recorder.controller_cost();
  info.controller_cost_linear = recorder.controller_cost_linear();
  info.truth = recorder.truth();
  info.plates = recorder.plate_motion();
}

nlohmann::ordered_json SummaryValue(const Model& m, const RunResult& run, const SummaryInfo& info) {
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
  results["final_relative_state"] = JsonArray(rel);
  results["final_relative_hcw_constants_m"] = JsonArray(HcwConstantsFromState(rel, m.orbit.omega_rad_s));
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
  if (m.feature) m.feature->AddResults(m, run, info, results);
  if (m.dynamics) TruthResults(m, run, info, results);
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
  return j;
}

std::string SummaryJson(const Model& model, const RunResult& run, const SummaryInfo& info) {
  return SummaryValue(model, run, info).dump(2) + "\n";
}

}  // namespace aeroform
