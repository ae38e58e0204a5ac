#include "engine/core/plate.h"

#include <algorithm>
#include <cmath>

#include "engine/core/units.h"

namespace aeroform {

Eigen::Vector3d PlateNormal(const PlateAngles& a) {
  const double ct = std::cos(a.theta_rad);
  return {std::sin(a.theta_rad), ct * std::cos(a.phi_rad), ct * std::sin(a.phi_rad)};
}

PlateAngles AnglesOfNormal(const Eigen::Vector3d& n_O) {
  // the flow-facing side; e_v = +x in frame O
  const Eigen::Vector3d n = (n_O.x() < 0.0 ? -n_O : n_O).normalized();
  PlateAngles a;
  a.theta_rad = std::atan2(n.x(), std::hypot(n.y(), n.z()));
  double phi = std::atan2(n.z(), n.y());
  // edge-on, φ and φ + π are the same plate: report the one in [0, π)
  if (std::abs(n.x()) < 1e-12 && (phi < 0.0 || phi >= kPi)) phi += phi < 0.0 ? kPi : -kPi;
  if (phi < 0.0) phi += 2.0 * kPi;
  if (phi >= 2.0 * kPi) phi = 0.0;
  a.phi_rad = phi;
  return a;
}

double PlateP(double theta, const PlateSurface& s) {
  const double st = std::sin(theta);
  return -2.0 * s.epsilon * st * st * st + s.eta * (s.epsilon - 1.0) * st * st +
         (s.epsilon - 1.0) * st;
}

double PlateG(double theta, const PlateSurface& s) {
  const double st = std::sin(theta);
  return -std::cos(theta) * st * (s.eta - s.epsilon * s.eta + 2.0 * s.epsilon * st);
}

Eigen::Vector3d PlateForce(const Eigen::Vector3d& n_any, const Eigen::Vector3d& e_v, double k,
                           const PlateSurface& s) {
  const Eigen::Vector3d n = e_v.dot(n_any) < 0.0 ? Eigen::Vector3d(-n_any) : n_any;
  const double c = e_v.dot(n);
  return -k * ((1.0 - s.epsilon) * c * e_v + 2.0 * s.epsilon * c * c * n +
               (1.0 - s.epsilon) * s.eta * c * n);
}

Eigen::Vector3d PlateDragOnlyForce(const Eigen::Vector3d& n, const Eigen::Vector3d& e_v, double k,
                                   const PlateSurface& s) {
  const double c = std::abs(e_v.dot(n));
  return -k * (1.0 - s.epsilon) * c * e_v;
}

}  // namespace aeroform
