#include "engine/thrust/controller.h"

#include "engine/core/plate.h"
#include "engine/core/sim.h"

namespace aeroform {

Eigen::Vector3d ThrustReport::DirectionAt(double t) const {
  const ThrustSolutions& s = solutions;
  if (t < 0.0) return Eigen::Vector3d::Zero();
  if (!sequential) return t < s.joint.t_f ? ThrustControlAt(ThrustStage::kJoint, s.joint.psi0, t) : Eigen::Vector3d::Zero();
  if (t < s.longitudinal.t_f) return ThrustControlAt(ThrustStage::kLongitudinal, s.longitudinal.psi0, t);
  const double t_lat = t - s.longitudinal.t_f;
  return t_lat < s.lateral.t_f ? ThrustControlAt(ThrustStage::kLateral, s.lateral.psi0, t_lat) : Eigen::Vector3d::Zero();
}

ControlCommand ThrustController::Command(const Model& model, const State& state) const {
  ControlCommand cmd;
  // the plates stay as they are; the engine gives the mean thrust over the step (16 samples: a
  // switch or the end of the manoeuvre inside a step counts by the share of the step)
  for (size_t i = 0; i < 2; ++i) cmd.n_cmd_O[i] = PlateNormal(model.sat[i].plate0);
  const ThrustScales& sc = report_->scales;
  const double t0 = model.TimeOf(state.tick);
  constexpr int kSamples = 16;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int k = 0; k < kSamples; ++k) {
    const double t = t0 + (k + 0.5) / kSamples * model.step_s;
    mean += ThrustDirection_O(report_->DirectionAt(sc.lambda_rad_s * t)) / kSamples;
  }
  // satellite 2's engine; the control is its demanded direction itself
  cmd.own_accel_O_mps2[1] = sc.accel_mps2 * mean;
  cmd.u_dem = ThrustDirection_O(report_->DirectionAt(sc.lambda_rad_s * (t0 + 0.5 * model.step_s)));
  cmd.u_own = cmd.u_dem;
  cmd.du_dem_mps2 = *cmd.own_accel_O_mps2[1];
  return cmd;
}

}  // namespace aeroform
