#include "engine/lqr/feature.h"

#include <cmath>

#include "engine/output/results.h"

namespace aeroform {
namespace {

// The named results of LQR formation control (docs/methods.md, "Formation control with drag and lift").
void DesignResults(const Model& m, const LqrReport& l, const SummaryInfo& info, nlohmann::ordered_json& out) {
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
  // the design model: HCW at the orbit's rate, or fitted to the truth's J2 gravity
  out["design_model"] = m.reference_model ? "j2_mean" : "hcw";
  out["allocation"] = std::string(AllocationModeName(l.mode));  // what "auto" resolved to
  out["r_z"] = l.r_z;
  if (m.reference_model) {
    out["design_model_a_rad_s"] = l.plant.a_rad_s;
    out["design_model_b_1_s2"] = l.plant.b_1_s2;
    out["design_model_in_plane_rate_rad_s"] = l.plant.InPlaneRate_rad_s();
  }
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
  out["J_lqr"] = info.controller_cost;
  if (m.linear_twin) {
    out["J_lqr_linear"] = info.controller_cost_linear;
    out["J_ratio"] = info.controller_cost_linear > 0.0 ? nlohmann::ordered_json(info.controller_cost / info.controller_cost_linear)
                                                : nlohmann::ordered_json();
  }
}

}  // namespace

double LqrFeature::StepCost(const Model& model, double t_s, const Vector6d& rel_O, const Eigen::Vector3d& du_mps2) const {
  // the LQR's own cost (eᵀQe + uᵀRu)·Δt, e against the reference orbit, u the realised f2 − f1
  const Vector6d ref = model.ReferenceAt(t_s);
  const Eigen::Vector3d r(report_->r_x, report_->r_yz, report_->r_z);
  return (report_->q * (rel_O - ref).squaredNorm() + du_mps2.cwiseAbs2().dot(r)) * model.step_s;
}

void LqrFeature::AddResults(const Model& model, const RunResult&, const SummaryInfo& info,
                            nlohmann::ordered_json& results) const {
  DesignResults(model, *report_, info, results);
}

}  // namespace aeroform
