#include "engine/atmosphere/density.h"

#include <cmath>
#include <cstdio>

namespace aeroform {

DensityAnswer EvaluateDensity(const DensitySettings& s, const Gost2004Tables* tables,
                              const DensityPoint& point, const Epoch& epoch) {
  return EvaluateDensity(s, tables, point, InstantAnglesOf(epoch));
}

DensityAnswer EvaluateDensity(const DensitySettings& s, const Gost2004Tables* tables,
                              const DensityPoint& point, const InstantAngles& at) {
  DensityAnswer a;
  Eigen::Vector3d r_E;
  switch (point.kind) {
    case DensityPoint::Kind::kGeodetic:
      a.geodetic = point.geodetic;
      r_E = EcefOfGeodetic(point.geodetic);
      break;
    case DensityPoint::Kind::kEcef:
      r_E = point.r_m;
      a.geodetic = GeodeticOfEcef(r_E);
      break;
    case DensityPoint::Kind::kEci:
      r_E = EcefOfEci(point.r_m, at.cos_gmst, at.sin_gmst);
      a.geodetic = GeodeticOfEcef(r_E);
      break;
  }
  const double h_km = a.geodetic.height_m / 1000.0;
  char buf[160];
  if (!(h_km >= 0.0)) {
    std::snprintf(buf, sizeof buf, "the point is %.3f km below the ellipsoid", -h_km);
    a.result = Result<DensityResult>::Fail(buf);
    return a;
  }
  const SunDirection& sun = at.sun;
  DensityResult r;
  r.height_km = h_km;
  r.sun_ra_rad = sun.ra_rad;
  r.sun_dec_rad = sun.dec_rad;
  switch (s.model) {
    case DensityModel::kConstant:
      r.rho_kg_m3 = r.rho_night_kg_m3 = s.constant_kg_m3;
      break;
    case DensityModel::kExponential:
      r.rho_kg_m3 = r.rho_night_kg_m3 =
          s.constant_kg_m3 * std::exp(-(h_km - s.reference_height_km) / s.scale_height_km);
      break;
    case DensityModel::kGost2004:
      if (h_km > kGost2004MaxHeightKm) {
        std::snprintf(buf, sizeof buf, "the GOST model is defined up to 1500 km; the point is at %.3f km",
                      h_km);
        a.result = Result<DensityResult>::Fail(buf);
        return a;
      }
      r = Gost2004Density(*tables, s.weather, h_km, r_E, at);
      break;
  }
  a.result = Result<DensityResult>::Of(r);
  return a;
}

}  // namespace aeroform
