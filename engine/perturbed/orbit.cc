#include "engine/perturbed/orbit.h"

#include <Eigen/Geometry>
#include <cmath>

namespace aeroform {

Eigen::Vector3d GravityAccel_I(const GravityParams& g, const Eigen::Vector3d& r) {
  const double r2 = r.squaredNorm(), rn = std::sqrt(r2), r5 = r2 * r2 * rn;
  const double delta = 1.5 * g.j2 * g.mu_m3_s2 * g.radius_j2_m * g.radius_j2_m;
  const double zz = r.z() * r.z() / r2;
  Eigen::Vector3d a = -g.mu_m3_s2 / (r2 * rn) * r;
  a += delta / r5 * (5.0 * zz - 1.0) * r;
  a.z() -= 2.0 * delta / r5 * r.z();
  return a;
}

double OrbitEnergy(const GravityParams& g, const Vector6d& x) {
  const Eigen::Vector3d r = x.head<3>();
  const double rn = r.norm(), s = r.z() / rn;
  // U = −μ/r + (μ J2 R²/ r³)(3 sin²φ − 1)/2, whose gradient is the acceleration above
  const double j2_term = g.mu_m3_s2 * g.j2 * g.radius_j2_m * g.radius_j2_m / (rn * rn * rn) *
                         0.5 * (3.0 * s * s - 1.0);
  return 0.5 * x.tail<3>().squaredNorm() - g.mu_m3_s2 / rn + j2_term;
}

OrbitalFrame OrbitalFrameOf(const Vector6d& x1) {
  const Eigen::Vector3d r = x1.head<3>(), v = x1.tail<3>();
  const Eigen::Vector3d h = r.cross(v);
  const Eigen::Vector3d z = r.normalized(), y = h.normalized(), x = y.cross(z);
  OrbitalFrame f;
  f.g_OI.row(0) = x.transpose();
  f.g_OI.row(1) = y.transpose();
  f.g_OI.row(2) = z.transpose();
  f.omega_I_rad_s = h / r.squaredNorm();
  return f;
}

Vector6d RelativeOfInertial(const Vector6d& x1, const Vector6d& x2) {
  const OrbitalFrame f = OrbitalFrameOf(x1);
  const Eigen::Vector3d dr = x2.head<3>() - x1.head<3>(), dv = x2.tail<3>() - x1.tail<3>();
  Vector6d rel;
  rel << f.g_OI * dr, f.g_OI * (dv - f.omega_I_rad_s.cross(dr));
  return rel;
}

Vector6d InertialOfRelative(const Vector6d& x1, const Vector6d& rel) {
  const OrbitalFrame f = OrbitalFrameOf(x1);
  const Eigen::Vector3d dr = f.g_OI.transpose() * rel.head<3>();
  Vector6d x2;
  x2 << x1.head<3>() + dr, x1.tail<3>() + f.g_OI.transpose() * rel.tail<3>() + f.omega_I_rad_s.cross(dr);
  return x2;
}

Vector6d CircularOrbitState_I(double radius_m, double mu, double incl, double raan, double u) {
  // perifocal-like axes: the node line, then 90° along the orbit in its plane
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(raan, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(incl, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  const Eigen::Vector3d r_plane(std::cos(u), std::sin(u), 0.0), v_plane(-std::sin(u), std::cos(u), 0.0);
  Vector6d x;
  x << radius_m * (rot * r_plane), std::sqrt(mu / radius_m) * (rot * v_plane);
  return x;
}

double RaanOf(const Vector6d& x) {
  const Eigen::Vector3d h = x.head<3>().cross(x.tail<3>());
  return std::atan2(h.x(), -h.y());
}

}  // namespace aeroform
