#pragma once
// The time-optimal thrust manoeuvre as the model's feature (engine/core/feature.h): both schemes'
// solutions, the scales a frame shows and the results in summary.json.
#include <memory>

#include "engine/core/feature.h"
#include "engine/core/model.h"
#include "engine/core/sim.h"
#include "engine/thrust/controller.h"

namespace aeroform {

/// What a frame of a thrust manoeuvre shows of it (Snapshot::family_state).
struct ThrustShown final : FamilyShown {
  ThrustShown(double scale, double accel, const Vector6d& secular = Vector6d::Zero())
      : scale_m(scale), accel_mps2(accel), secular_m(secular) {}
  double scale_m = 0.0;     // K = 2a/λ²
  double accel_mps2 = 0.0;  // the engine's acceleration a
  Vector6d secular_m = Vector6d::Zero();  // (Δr_cp, ΔL_cp, l_x, l_y, x_z, y_z) of rel_O (§8)
};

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
