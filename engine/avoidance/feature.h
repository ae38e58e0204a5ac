#pragma once
// Collision avoidance as the model's feature (engine/core/feature.h): the plan made at t = 0, what
// a frame shows of it and its results in summary.json.
#include <memory>

#include "engine/avoidance/avoidance.h"
#include "engine/core/feature.h"
#include "engine/core/model.h"

namespace aeroform {

class AvoidanceFeature final : public Feature {
 public:
  explicit AvoidanceFeature(std::shared_ptr<const AvoidanceReport> plan) : plan_(std::move(plan)) {}
  std::string_view Name() const override { return "avoidance"; }
  void AddToSnapshot(const Model& model, Snapshot& snapshot) const override;
  void AddResults(const Model& model, const RunResult& run, const SummaryInfo& info,
                  nlohmann::ordered_json& results) const override;

  const AvoidanceReport& plan() const { return *plan_; }

 private:
  std::shared_ptr<const AvoidanceReport> plan_;
};

/// The model's avoidance plan, or null when it flies another controller.
inline const AvoidanceReport* AvoidanceOf(const Model& model) {
  const auto* feature = model.FeatureAs<AvoidanceFeature>();
  return feature ? &feature->plan() : nullptr;
}

}  // namespace aeroform
