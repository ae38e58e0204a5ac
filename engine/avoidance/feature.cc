#include "engine/avoidance/feature.h"

#include <cmath>
#include <string>

#include "engine/avoidance/controller.h"
#include "engine/core/sim.h"
#include "engine/core/units.h"
#include "engine/output/results.h"

namespace aeroform {
namespace {

// What re-planning in flight did (docs/methods.md, "Re-planning in flight").
void ReplanResults(const State& final_state, nlohmann::ordered_json& out) {
  const auto* memory = dynamic_cast<const AvoidanceMemory*>(final_state.controller_memory.get());
  out["replans"] = memory ? memory->replans : 0;
  out["replan_failures"] = memory ? memory->failures : 0;
  out["replan_max_correction_u"] = memory ? memory->max_correction_u : 0.0;
  out["replan_times_s"] = memory ? memory->replan_times_s : std::vector<double>{};
  out["replanned_end_time_s"] = memory ? nlohmann::ordered_json(memory->law.end_s) : nlohmann::ordered_json();
}

// The named results of collision avoidance (docs/methods.md, "Collision avoidance"), null where they do not apply.
void PlanResults(const Model& m, const AvoidanceReport& a, const SummaryInfo& info, nlohmann::ordered_json& out) {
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
  out["tangency_state"] = flies ? JsonArray(a.tangency_state_O) : nlohmann::ordered_json();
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

}  // namespace

void AvoidanceFeature::AddToSnapshot(const Model&, Snapshot& snapshot) const {
  const AvoidanceReport& a = *report_;
  if (a.flies()) snapshot.planned_path = a.planned_path_O;
  if (a.entry_point_O) snapshot.SetMarker("entry", *a.entry_point_O);
  if (!a.flies()) return;
  if (a.start_point_O) snapshot.SetMarker("start", *a.start_point_O);
  if (a.tangency_point_O) snapshot.SetMarker("tangency", *a.tangency_point_O);
}

void AvoidanceFeature::AddResults(const Model& model, const RunResult& run, const SummaryInfo& info,
                                  nlohmann::ordered_json& results) const {
  PlanResults(model, *report_, info, results);
  if (report_->replan_interval_s > 0.0) ReplanResults(run.final_state, results);
  // the realised control, slew-limited, beside the plan's Q
  results["Q_simulated"] = 0.0 - run.final_state.control_effort_s;
}

}  // namespace aeroform
