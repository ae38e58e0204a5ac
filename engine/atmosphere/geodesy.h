#pragma once
// WGS-84 geodesy and the Earth's rotation for the density model.
//
// Frames: I (Earth-centred inertial, equator and equinox of date), E (Earth-fixed, Greenwich).
#include <Eigen/Core>

namespace aeroform {

/// The Earth's rotation rate ω_E (as in GOST R 25645.166-2004), rad/s.
inline constexpr double kEarthRate_rad_s = 7.292115e-5;

/// Geodetic latitude, longitude (rad) and height above the WGS-84 ellipsoid (m).
struct Geodetic {
  double lat_rad = 0.0;
  double lon_rad = 0.0;
  double height_m = 0.0;
};

/// Geodetic coordinates of an Earth-fixed position (m); exact to well below a millimetre.
Geodetic GeodeticOfEcef(const Eigen::Vector3d& r_E_m);

/// Earth-fixed position of geodetic coordinates.
Eigen::Vector3d EcefOfGeodetic(const Geodetic& g);

/// Earth-fixed components of an inertial position, the Earth turned by the sidereal angle.
Eigen::Vector3d EcefOfEci(const Eigen::Vector3d& r_I_m, double gmst_rad);
/// The same with the angle's cosine and sine, for several positions at one instant.
Eigen::Vector3d EcefOfEci(const Eigen::Vector3d& r_I_m, double cos_gmst, double sin_gmst);

}  // namespace aeroform
