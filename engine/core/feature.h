#pragma once
// A controller family's compiled part (its plan or design) behind one interface, so that the core
// model, the loop and the summary writer call it without naming it (docs/development.md, "Adding
// a controller").
#include <Eigen/Core>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string_view>
#include <vector>

#include "engine/core/hcw.h"

namespace aeroform {

struct Model;
struct RunResult;
struct Snapshot;
struct StepRecord;
struct SummaryInfo;

class Feature {
 public:
  virtual ~Feature() = default;
  /// The family's name, e.g. "avoidance".
  virtual std::string_view Name() const = 0;
  /// The controller's own running cost over the step at t_s (the LQR's (eᵀQe + uᵀRu)·Δt) for the
  /// relative state rel_O and the realised force difference du_mps2; 0: it has none.
  virtual double StepCost(const Model&, double /*t_s*/, const Vector6d& /*rel_O*/,
                          const Eigen::Vector3d& /*du_mps2*/) const {
    return 0.0;
  }
  /// Adds what the plan has to show to a frame (paths, markers, scales).
  virtual void AddToSnapshot(const Model&, Snapshot&) const {}
  /// Telemetry columns of its own, after every run's (names with units, as those).
  virtual std::span<const std::string_view> TelemetryColumns() const { return {}; }
  /// Appends their values for one step, a number per column (NaN: none).
  virtual void AppendTelemetry(const Model&, const StepRecord&, std::vector<double>& /*out*/) const {}
  /// Adds its named results to summary.json's "results" (docs/manual.md, "Outputs").
  virtual void AddResults(const Model&, const RunResult&, const SummaryInfo&,
                          nlohmann::ordered_json& results) const = 0;
};

/// A feature whose compiled part is one report of type R (a plan, a design, a manoeuvre).
template <class R>
class ReportFeature : public Feature {
 public:
  explicit ReportFeature(std::shared_ptr<const R> report) : report_(std::move(report)) {}
  const R& report() const { return *report_; }

 protected:
  std::shared_ptr<const R> report_;
};

}  // namespace aeroform
