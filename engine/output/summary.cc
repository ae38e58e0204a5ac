#include "engine/output/summary.h"

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace aeroform {
namespace {

nlohmann::ordered_json Array(const Vector6d& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (int i = 0; i < 6; ++i) a.push_back(v(i));
  return a;
}

}  // namespace

std::string SummaryJson(const Model& m, const RunResult& run, const SummaryInfo& info) {
  nlohmann::ordered_json j;
  j["status"] = info.status;
  if (!info.message.empty()) j["message"] = info.message;
  j["valid_frames"] = info.valid_frames;
  j["valid_until_s"] = info.valid_until_s;
  j["scene"] = {{"name", m.name}, {"kind", info.kind}, {"file", info.scene_file}};

  nlohmann::ordered_json settings;
  settings["model"] = "linear";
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
  return j.dump(2) + "\n";
}

}  // namespace aeroform
