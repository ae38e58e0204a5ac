#include "engine/avoidance/controller.h"

#include <algorithm>
#include <cmath>

#include "engine/core/model.h"
#include "engine/core/plate.h"
#include "engine/core/sim.h"
#include "engine/core/units.h"

namespace aeroform {

void AvoidanceMemory::AddToSnapshot(const Model&, double t_s, Snapshot& snapshot) const {
  if (path_O) snapshot.planned_path = *path_O;
  if (tangency_point_O) snapshot.SetMarker("tangency", *tangency_point_O);
  for (const Earlier& e : earlier) snapshot.earlier_plans.push_back({*e.path_O, t_s - e.replaced_at_s});
}

bool AvoidanceController::ReplanDue(const AvoidanceMemory* last, double t_s) const {
  const FlownLaw& law = last ? last->law : law_;
  if (!(replan_.interval_s > 0.0) || !law.flies) return false;
  const double since = last ? last->planned_at_s : law_.start_s;
  return t_s >= since + replan_.interval_s && law.end_s - t_s >= replan_.stop_before_s;
}

std::shared_ptr<const AvoidanceMemory> AvoidanceController::Replan(const Model& model, const AvoidanceMemory* last,
                                                                   double t_s, const Vector6d& rel_O) const {
  const double w = model.orbit.omega_rad_s, b_x = model.b_x_mps2;
  const FlownLaw& old = last ? last->law : law_;
  auto next = std::make_shared<AvoidanceMemory>();
  if (last) {
    *next = *last;
  } else {
    next->law = law_;
    next->path_O = std::make_shared<const std::vector<Eigen::Vector3d>>(plan_->planned_path_O);
    next->tangency_point_O = plan_->tangency_point_O;
  }
  next->planned_at_s = t_s;

  // the problem from now: t0 = 0 is the present
  AvoidanceProblem p;
  p.omega_rad_s = w;
  p.period_s = model.orbit.period_s;
  p.b_x_mps2 = b_x;
  p.zone_radius_m = plan_->zone_radius_m;
  p.rel0_O = rel_O;
  p.t0_s = 0.0;
  p.entry_time_s = old.end_s - t_s;
  p.window_s = model.orbit.period_s;
  const Vector4d s_now = InPlaneOf(rel_O);

  FlownLaw law;
  law.start_s = t_s;
  Vector4d s_end;
  if (plan_->fly_optimal) {
    // the same end state at the same time, by the least ∫u² from here
    s_end = plan_->linear->s_T;
    const OptimalControl oc = MinimumEnergyControl(p, s_now, s_end, old.end_s - t_s);
    law.flies = oc.admissible;
    law.end_s = old.end_s;
    law.optimal = oc;
  } else {
    const LinearLawPlan lin = PlanLinearLaw(p, replan_.root_choice, NewtonStart{old.U(w, b_x, t_s), old.end_s - t_s});
    law.flies = lin.realisable;
    law.end_s = t_s + lin.tangency_time_s;
    law.u0 = lin.u0;
    s_end = lin.s_T;
  }
  if (!law.flies) {
    ++next->failures;
    return next;
  }

  const Vector6d c = HcwConstantsFromState(rel_O, w);
  const auto y_m = [&](double sigma) { return HcwFreeMotion(c, w, sigma)(1); };
  next->earlier.insert(next->earlier.begin(), {next->path_O, t_s});
  if (next->earlier.size() > AvoidanceMemory::kEarlierKept) next->earlier.resize(AvoidanceMemory::kEarlierKept);
  next->path_O = std::make_shared<const std::vector<Eigen::Vector3d>>(SamplePlan(p, s_now, law, s_end, y_m, 240, 1).path_O);
  next->tangency_point_O = Eigen::Vector3d(s_end(0), y_m(law.end_s - t_s), s_end(2));
  next->max_correction_u = std::max(next->max_correction_u, std::abs(law.U(w, b_x, t_s) - old.U(w, b_x, t_s)));
  ++next->replans;
  next->replan_times_s.push_back(t_s);
  next->law = std::move(law);
  return next;
}

ControlCommand AvoidanceController::Command(const Model& model, const State& state) const {
  const double t_s = model.TimeOf(state.tick);
  const auto* last = dynamic_cast<const AvoidanceMemory*>(state.controller_memory.get());
  std::shared_ptr<const AvoidanceMemory> next;
  if (ReplanDue(last, t_s)) next = Replan(model, last, t_s, state.sat[1].x_O - state.sat[0].x_O);
  const FlownLaw& law = next ? next->law : last ? last->law : law_;
  const double u = std::clamp(law.MeanU(model.orbit.omega_rad_s, model.b_x_mps2, t_s, model.step_s), -1.0, 1.0);
  const double alpha_rad = std::asin(std::abs(u));
  ControlCommand c;
  const PlateAngles edge_on{0.0, kPi / 2.0}, turned{alpha_rad, kPi / 2.0};
  c.n_cmd_O[0] = PlateNormal(u < 0.0 ? turned : edge_on);
  c.n_cmd_O[1] = PlateNormal(u > 0.0 ? turned : edge_on);
  c.u_dem = {u, kNaN, kNaN};
  c.du_dem_mps2 = {model.b_x_mps2 * u, 0.0, 0.0};
  c.memory = std::move(next);
  return c;
}

}  // namespace aeroform
