#pragma once
// The time-optimal manoeuvre of [C] flown in the loop: the solved programme's thrust direction.
#include <memory>

#include "engine/core/controller.h"
#include "engine/thrust/min_time.h"

namespace aeroform {

/// Both schemes solved for a scene, and which one is flown.
struct ThrustReport {
  ThrustScales scales;
  ThrustState x0 = ThrustState::Zero();  // dimensionless boundary conditions
  ThrustSolutions solutions;
  bool sequential = false;  // the scheme flown
  bool dimensional = false; // the scene gave its state in metres: report seconds too
  /// The flown scheme's thrust direction (u_T, u_S, u_W) at t̄; zero after the manoeuvre.
  Eigen::Vector3d DirectionAt(double t) const;
  /// The flown scheme's duration, dimensionless.
  double Duration() const { return sequential ? solutions.t_sequential() : solutions.joint.t_f; }
};

class ThrustController final : public Controller {
 public:
  explicit ThrustController(std::shared_ptr<const ThrustReport> report) : report_(std::move(report)) {}
  std::string_view Name() const override { return report_->sequential ? "thrust_sequential" : "thrust_joint"; }
  ControlCommand Command(const Model& model, const State& state) const override;

 private:
  std::shared_ptr<const ThrustReport> report_;
};

}  // namespace aeroform
