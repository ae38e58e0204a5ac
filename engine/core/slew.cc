#include "engine/core/slew.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace aeroform {
namespace {

// Motion along the slew axis over one step: angle travelled, end speed, arrival.
struct AxisMotion {
  double travel_rad = 0.0;
  double speed_rad_s = 0.0;
  bool arrived = false;
};

// One phase of constant angular acceleration.
struct Phase {
  double accel_rad_s2;
  double duration_s;
};

// The time-optimal profile from speed s toward an angle delta ahead, ending at rest there
// (accelerate to min(peak, rate limit), cruise, decelerate), evaluated over dt. It ends each step
// where the stated law (largest speed that can still stop at the target) does, but may switch
// from accelerating to braking inside a step, which the law's trapezoid cannot; that is what makes
// a step command from rest arrive in exactly ceil(2 sqrt(delta/a)/dt) steps.
AxisMotion AlongAxis(double s, double delta, double a, double v_max, double dt) {
  Phase phases[3];
  int count = 0;
  double total_s = 0.0;
  const double stop_rad = s > 0.0 ? s * s / (2.0 * a) : 0.0;
  // rounding puts a braking plate a hair past its parabola; only a real overshoot brakes fully
  constexpr double kOvershootRad = 1e-9;
  if (stop_rad > delta + kOvershootRad) {
    // it cannot stop in time: brake for the whole step; the next step re-plans from beyond
    phases[count++] = {-a, dt};
    total_s = std::numeric_limits<double>::infinity();
  } else {
    const double v_peak = std::sqrt(0.5 * s * s + a * delta);
    const double v_top = std::min(v_peak, v_max);
    const double t1 = std::abs(v_top - s) / a;
    const double d1 = 0.5 * (s + v_top) * t1;
    const double t3 = v_top / a;
    const double d3 = 0.5 * v_top * t3;
    const double d2 = std::max(0.0, delta - d1 - d3);
    const double t2 = v_top > 0.0 ? d2 / v_top : 0.0;
    phases[count++] = {v_top >= s ? a : -a, t1};
    phases[count++] = {0.0, t2};
    phases[count++] = {-a, t3};
    total_s = t1 + t2 + t3;
  }
  if (total_s <= dt * (1.0 + 1e-12)) return {delta, 0.0, true};

  AxisMotion m{0.0, s, false};
  double left_s = dt;
  for (int i = 0; i < count && left_s > 0.0; ++i) {
    const double t = std::min(left_s, phases[i].duration_s);
    m.travel_rad += m.speed_rad_s * t + 0.5 * phases[i].accel_rad_s2 * t * t;
    m.speed_rad_s += phases[i].accel_rad_s2 * t;
    left_s -= t;
  }
  return m;
}

// Reduces w toward zero by at most `budget` (a change of angular velocity).
Eigen::Vector3d Brake(const Eigen::Vector3d& w, double budget) {
  const double norm = w.norm();
  return norm <= budget ? Eigen::Vector3d::Zero() : Eigen::Vector3d(w * (1.0 - budget / norm));
}

}  // namespace

SlewStepInfo SlewStep(const SlewLimits& limits, const Eigen::Vector3d& n_cmd_O, double dt,
                      PlateAttitude& att) {
  const Eigen::Vector3d n = att.n_O;
  const Eigen::Vector3d target = (n.dot(n_cmd_O) >= 0.0 ? n_cmd_O : Eigen::Vector3d(-n_cmd_O))
                                     .normalized();
  if (n == target && att.w_rad_s_O.isZero(0.0)) return {0.0, true};  // holding: nothing to do
  const Eigen::Vector3d cross = n.cross(target);
  const double delta = std::atan2(cross.norm(), n.dot(target));
  const double budget = limits.max_accel_rad_s2 * dt;

  SlewStepInfo info{delta, false};
  if (delta <= 1e-15) {
    // at the target: nothing to turn, only residual rate to remove
    att.n_O = target;
    att.w_rad_s_O = Brake(att.w_rad_s_O, budget);
    info.arrived = att.w_rad_s_O.isZero(0.0);
    return info;
  }

  // the axis n × target; for an opposite target the axis ⊥ n nearest the orbit normal (y)
  Eigen::Vector3d axis;
  if (cross.norm() > 1e-12) {
    axis = cross.normalized();
  } else {
    axis = Eigen::Vector3d::UnitY() - n.y() * n;
    if (axis.norm() < 1e-12) axis = Eigen::Vector3d::UnitX() - n.x() * n;
    axis.normalize();
  }

  const double s = att.w_rad_s_O.dot(axis);
  const Eigen::Vector3d w_perp = att.w_rad_s_O - s * axis;
  const AxisMotion m = AlongAxis(s, delta, limits.max_accel_rad_s2, limits.max_rate_rad_s, dt);
  const double ds = m.speed_rad_s - s;
  const Eigen::Vector3d w_perp_new = Brake(w_perp, std::sqrt(std::max(0.0, budget * budget - ds * ds)));

  if (m.arrived) {
    att.n_O = target;
  } else {
    // Rodrigues' rotation for an axis ⊥ n
    att.n_O = (std::cos(m.travel_rad) * n + std::sin(m.travel_rad) * axis.cross(n)).normalized();
  }
  att.w_rad_s_O = m.speed_rad_s * axis + w_perp_new;
  info.arrived = m.arrived && w_perp_new.isZero(0.0);
  return info;
}

}  // namespace aeroform
