#pragma once
// The time-optimal thrust manoeuvre as the model's feature (engine/core/feature.h): both schemes'
// solutions, the scales a frame shows and the results in summary.json.
#include <memory>

#include "engine/core/feature.h"
#include "engine/core/model.h"
#include "engine/thrust/controller.h"

namespace aeroform {

class ThrustFeature final : public Feature {
 public:
  explicit ThrustFeature(std::shared_ptr<const ThrustReport> manoeuvre) : manoeuvre_(std::move(manoeuvre)) {}
  std::string_view Name() const override { return "thrust"; }
  void AddToSnapshot(const Model& model, Snapshot& snapshot) const override;
  void AddResults(const Model& model, const RunResult& run, const SummaryInfo& info,
                  nlohmann::ordered_json& results) const override;

  const ThrustReport& manoeuvre() const { return *manoeuvre_; }

 private:
  std::shared_ptr<const ThrustReport> manoeuvre_;
};

/// The model's thrust manoeuvre, or null when it flies another controller.
inline const ThrustReport* ThrustOf(const Model& model) {
  const auto* feature = model.FeatureAs<ThrustFeature>();
  return feature ? &feature->manoeuvre() : nullptr;
}

}  // namespace aeroform
