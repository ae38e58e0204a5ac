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
  // fixed-point iteration on the latitude; converges to 1e-15 rad in a few steps at LEO heights
  double lat = std::atan2(r.z(), p * (1.0 - kE2));
  // the height in a form that stays well conditioned at every latitude
  auto height_at = [&](double phi) {
    const double s = std::sin(phi);
    return p * std::cos(phi) + r.z() * s - kA * std::sqrt(1.0 - kE2 * s * s);
  };
  for (int i = 0; i < 10; ++i) {
    const double s = std::sin(lat);
    const double n = kA / std::sqrt(1.0 - kE2 * s * s);
    const double next = std::atan2(r.z(), p * (1.0 - kE2 * n / (n + height_at(lat))));
    const bool done = std::abs(next - lat) < 1e-15;
    lat = next;
    if (done) break;
  }
  g.lat_rad = lat;
  g.height_m = height_at(lat);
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
