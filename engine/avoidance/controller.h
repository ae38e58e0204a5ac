#pragma once
// Flying the avoidance plan (docs/models.md §4, docs/methods.md "Collision avoidance"): open loop as
// the thesis does, or re-planned in flight from the state reached, so that the push a
// slew-limited plate loses while it turns is made up by the plans after it.
#include <Eigen/Core>
#include <memory>
#include <optional>
#include <vector>

#include "engine/avoidance/avoidance.h"
#include "engine/core/controller.h"

namespace aeroform {

/// How the controller re-plans in flight.
struct ReplanSettings {
  double interval_s = 0.0;     // 0: fly the plan made at t = 0 (the thesis)
  double stop_before_s = 0.0;  // no re-plan closer than this to the planned end
  RootChoice root_choice = RootChoice::kNewton;
};

/// What re-planning keeps between steps: the law flown now, where it goes, and the plans it
/// replaced (for the frames).
class AvoidanceMemory final : public ControllerMemory {
 public:
  struct Earlier {
    std::shared_ptr<const std::vector<Eigen::Vector3d>> path_O;
    double replaced_at_s = 0.0;
  };
  static constexpr size_t kEarlierKept = 8;

  FlownLaw law;
  double planned_at_s = 0.0;
  std::shared_ptr<const std::vector<Eigen::Vector3d>> path_O;  // one orbit from planned_at_s
  std::optional<Eigen::Vector3d> tangency_point_O;
  std::vector<Earlier> earlier;  // newest first, at most kEarlierKept
  int replans = 0;               // re-plans that changed the law
  int failures = 0;              // re-plans that found no admissible law (the law was kept)
  double max_correction_u = 0.0; // the largest |u_new − u_old| at a re-plan's time
  std::vector<double> replan_times_s;  // when each of the `replans` was made

  void AddToSnapshot(const Model& model, double t_s, Snapshot& snapshot) const override;
};

/// Flies the plan with the drag-only model: u > 0 turns satellite 2 to α2 = arcsin u, u < 0
/// satellite 1 to α1 = arcsin(−u) (θ = α, φ = 90°); the other plate stays edge-on. Each step holds
/// the law's mean over it, so the steps carry the law's impulse. With a re-plan interval, every
/// interval from the start the law is planned again from the relative state reached: the linear
/// law re-solved for tangency (Newton from the law it replaces), the energy-optimal control to
/// the plan's tangency state at its end time.
class AvoidanceController final : public Controller {
 public:
  AvoidanceController(std::shared_ptr<const AvoidanceReport> plan, const ReplanSettings& replan)
      : plan_(std::move(plan)), law_(plan_->Law()), replan_(replan) {}
  std::string_view Name() const override { return plan_->fly_optimal ? "avoid_optimal" : "avoid_linear"; }
  ControlCommand Command(const Model& model, const State& state) const override;

  /// The re-planned memory at t_s from the relative state rel_O, after `last` (null: the plan
  /// made at t = 0 is flown).
  std::shared_ptr<const AvoidanceMemory> Replan(const Model& model, const AvoidanceMemory* last, double t_s,
                                                const Vector6d& rel_O) const;

 private:
  bool ReplanDue(const AvoidanceMemory* last, double t_s) const;

  std::shared_ptr<const AvoidanceReport> plan_;
  FlownLaw law_;  // the plan's
  ReplanSettings replan_;
};

}  // namespace aeroform
