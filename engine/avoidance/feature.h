#pragma once
// Collision avoidance as the model's feature (engine/core/feature.h): the plan made at t = 0, what
// a frame shows of it and its results in summary.json.
#include <memory>

#include "engine/avoidance/avoidance.h"
#include "engine/core/feature.h"
#include "engine/core/model.h"

namespace aeroform {

class AvoidanceFeature final : public ReportFeature<AvoidanceReport> {
 public:
  using ReportFeature::ReportFeature;
  std::string_view Name() const override { return "avoidance"; }
  void AddToSnapshot(const Model& model, Snapshot& snapshot) const override;
  void AddResults(const Model& model, const RunResult& run, const SummaryInfo& info,
                  nlohmann::ordered_json& results) const override;
};

/// The model's avoidance plan, or null when it flies another controller.
inline const AvoidanceReport* AvoidanceOf(const Model& model) { return model.ReportOf<AvoidanceFeature>(); }

}  // namespace aeroform
