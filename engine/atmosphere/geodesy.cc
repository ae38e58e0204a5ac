#include "engine/atmosphere/geodesy.h"

#include <cmath>

namespace aeroform {
namespace {

constexpr double kA = 6378137.0;                // WGS-84 semi-major axis, m
constexpr double kF = 1.0 / 298.257223563;      // flattening
constexpr double kE2 = kF * (2.0 - kF);         // first eccentricity squared

}  // namespace

Geodetic GeodeticOfEcef(const Eigen::Vector3d& r) {
  Geodetic g;
  g.lon_rad = std::atan2(r.y(), r.x());
  const double p = std::hypot(r.x(), r.y());
  // The fixed-point iteration tan φ' = z / (p (1 − e² N/(N + h))) on the latitude's sine and
  // cosine, so that a step costs square roots and no trigonometry (the density's hottest call in a
  // perturbed run). It converges to 1e-15 rad in a few steps at LEO heights.
  double s = 0.0, c = 0.0;
  auto point_along = [&](double z, double x) {
    const double d = std::sqrt(z * z + x * x);  // no overflow: |r| is below 1e150 m
    s = z / d, c = x / d;
  };
  // the height in a form that stays well conditioned at every latitude
  auto height = [&] { return p * c + r.z() * s - kA * std::sqrt(1.0 - kE2 * s * s); };
  point_along(r.z(), p * (1.0 - kE2));
  for (int i = 0; i < 10; ++i) {
    const double n = kA / std::sqrt(1.0 - kE2 * s * s), n_plus_h = n + height();
    // within ~40 km of the centre the step would turn the latitude past ±90°: keep the estimate
    // (such a point is only ever reported as being below the ellipsoid)
    if (!(n_plus_h > kE2 * n)) break;
    const double s0 = s, c0 = c;
    point_along(r.z(), p * (1.0 - kE2 * n / n_plus_h));
    if (std::abs(s * c0 - c * s0) < 1e-15) break;  // the sine of the step
  }
  g.lat_rad = std::atan2(s, c);
  g.height_m = height();
  return g;
}

Eigen::Vector3d EcefOfGeodetic(const Geodetic& g) {
  const double s = std::sin(g.lat_rad), c = std::cos(g.lat_rad);
  const double n = kA / std::sqrt(1.0 - kE2 * s * s);
  return {(n + g.height_m) * c * std::cos(g.lon_rad), (n + g.height_m) * c * std::sin(g.lon_rad),
          (n * (1.0 - kE2) + g.height_m) * s};
}

Eigen::Vector3d EcefOfEci(const Eigen::Vector3d& r, double gmst) {
  return EcefOfEci(r, std::cos(gmst), std::sin(gmst));
}

Eigen::Vector3d EcefOfEci(const Eigen::Vector3d& r, double c, double s) {
  return {c * r.x() + s * r.y(), -s * r.x() + c * r.y(), r.z()};
}

}  // namespace aeroform
