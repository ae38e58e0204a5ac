#pragma once
// The time-optimal thrust manoeuvre as the model's feature (engine/core/feature.h): both schemes'
// solutions, the scales a frame shows and the results in summary.json.
#include <memory>

#include "engine/core/feature.h"
#include "engine/core/model.h"
#include "engine/thrust/controller.h"

namespace aeroform {

class ThrustFeature final : public ReportFeature<ThrustReport> {
 public:
  using ReportFeature::ReportFeature;
  std::string_view Name() const override { return "thrust"; }
  void AddToSnapshot(const Model& model, Snapshot& snapshot) const override;
  void AddResults(const Model& model, const RunResult& run, const SummaryInfo& info,
                  nlohmann::ordered_json& results) const override;
};

/// The model's thrust manoeuvre, or null when it flies another controller.
inline const ThrustReport* ThrustOf(const Model& model) { return model.ReportOf<ThrustFeature>(); }

}  // namespace aeroform
