#pragma once
// Plate attitude dynamics under an angular-acceleration limit (models.md §5.2).
#include <Eigen/Core>
#include <limits>

namespace aeroform {

/// Limits of the attitude control system turning one plate.
struct SlewLimits {
  double max_accel_rad_s2 = 0.0;                                     // a_max
  double max_rate_rad_s = std::numeric_limits<double>::infinity();   // none by default
};

/// Actual attitude of a plate: its unit normal and angular velocity, both in frame O.
struct PlateAttitude {
  Eigen::Vector3d n_O = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d w_rad_s_O = Eigen::Vector3d::Zero();
};

/// What one slew step did.
struct SlewStepInfo {
  double delta_rad = 0.0;  // angle to the (nearer) target before the step
  bool arrived = false;    // the plate is at the target, at rest
};

/// Advances `attitude` by one step of dt_s toward the commanded normal n_cmd_O (either side of
/// the two-sided plate: the nearer one is the target). The speed toward the target follows the
/// time-optimal rest-to-rest profile, re-planned every step, so the plate can always stop at the
/// target and the angular velocity never changes by more than max_accel·dt in a step. Never fails.
SlewStepInfo SlewStep(const SlewLimits& limits, const Eigen::Vector3d& n_cmd_O, double dt_s,
                      PlateAttitude& attitude);

}  // namespace aeroform
