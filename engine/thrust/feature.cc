#include "engine/thrust/feature.h"

#include <string>

#include "engine/core/sim.h"
#include "engine/output/results.h"

namespace aeroform {
namespace {

// The time-optimal manoeuvre's results (§8): both schemes' times, costates and checks.
void ManoeuvreResults(const ThrustReport& r, const RunResult& run, nlohmann::ordered_json& out) {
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

}  // namespace

void ThrustFeature::AddToSnapshot(const Model& model, Snapshot& snapshot) const {
  snapshot.family_state = std::make_shared<const ThrustShown>(
      report_->scales.LengthM(), report_->scales.accel_mps2, SecularVariables(snapshot.rel_O, model.orbit.omega_rad_s));
}

void ThrustFeature::AddResults(const Model&, const RunResult& run, const SummaryInfo&,
                               nlohmann::ordered_json& results) const {
  ManoeuvreResults(*report_, run, results);
}

}  // namespace aeroform
