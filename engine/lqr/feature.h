#pragma once
// LQR formation control as the model's feature (engine/core/feature.h): the design, its running
// cost and its results in summary.json.
#include <memory>

#include "engine/core/feature.h"
#include "engine/core/model.h"
#include "engine/lqr/lqr_controller.h"

namespace aeroform {

class LqrFeature final : public ReportFeature<LqrReport> {
 public:
  using ReportFeature::ReportFeature;
  std::string_view Name() const override { return "lqr"; }
  double StepCost(const Model& model, double t_s, const Vector6d& rel_O, const Eigen::Vector3d& du_mps2) const override;
  void AddResults(const Model& model, const RunResult& run, const SummaryInfo& info,
                  nlohmann::ordered_json& results) const override;
};

/// The model's LQR design, or null when it flies another controller.
inline const LqrReport* LqrOf(const Model& model) { return model.ReportOf<LqrFeature>(); }

}  // namespace aeroform
