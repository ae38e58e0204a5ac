#include "render/run/density.h"

#include <utility>

#include <nlohmann/json.hpp>

#include "engine/atmosphere/gost2004.h"
#include "engine/io/assets.h"
#include "engine/core/units.h"
#include "engine/io/files.h"

namespace aeroform::run {

namespace {

Result<nlohmann::ordered_json> Rejected(std::string message) { return Result<nlohmann::ordered_json>::Fail(std::move(message)); }

}  // namespace

Result<nlohmann::ordered_json> DensityJson(DensityQuery o) {
  const auto epoch = ParseEpoch(o.epoch);
  if (!epoch) {
    return Rejected("--epoch " + o.epoch + ": expected an ISO 8601 UTC date, e.g. 2012-01-01T00:00:00Z (years 1900-2100)");
  }
  DensityPoint point;
  if (o.altitude_km) {
    point.geodetic = {DegToRad(o.lat_deg), DegToRad(o.lon_deg), *o.altitude_km * 1000.0};
  } else if (!o.ecef_m.empty()) {
    point.kind = DensityPoint::Kind::kEcef;
    point.r_m = {o.ecef_m[0], o.ecef_m[1], o.ecef_m[2]};
  } else if (!o.eci_m.empty()) {
    point.kind = DensityPoint::Kind::kEci;
    point.r_m = {o.eci_m[0], o.eci_m[1], o.eci_m[2]};
  } else {
    return Rejected("give the point: --altitude-km (with --lat-deg, --lon-deg), --ecef-m X,Y,Z or --eci-m X,Y,Z");
  }
  if (o.kpp) {
    o.settings.weather.kp = *o.kpp;
    o.settings.weather.three_hour = true;
  }
  o.settings.model = o.model == "constant"      ? DensityModel::kConstant
                     : o.model == "exponential" ? DensityModel::kExponential
                                                : DensityModel::kGost2004;
  std::optional<Gost2004Tables> tables;
  if (o.settings.model == DensityModel::kGost2004) {
    try {
      tables = LoadGost2004(AssetsDir() + "/gost2004");
    } catch (const std::runtime_error& e) {
      throw IoError(e.what());
    }
  }
  const DensityAnswer a =
      EvaluateDensity(o.settings, tables ? &*tables : nullptr, point, *epoch);
  if (!a.result.ok()) return {std::nullopt, a.result.diagnostics};
  const DensityResult& r = *a.result.value;
  const bool gost = o.settings.model == DensityModel::kGost2004;
  nlohmann::ordered_json j;
  j["model"] = o.model;
  j["rho_kg_m3"] = r.rho_kg_m3;
  j["rho_night_kg_m3"] = r.rho_night_kg_m3;
  for (const auto& [key, value] : {std::pair{"K0", r.k0}, std::pair{"K1", r.k1}, std::pair{"K2", r.k2},
                                   std::pair{"K3", r.k3}, std::pair{"K4", r.k4}}) {
    j[key] = gost && r.height_km >= 120.0 ? nlohmann::ordered_json(value) : nlohmann::ordered_json();
  }
  j["F0"] = gost ? nlohmann::ordered_json(r.f0) : nlohmann::ordered_json();
  j["geodetic_height_km"] = a.geodetic.height_m / 1000.0;
  j["geodetic_lat_deg"] = RadToDeg(a.geodetic.lat_rad);
  j["geodetic_lon_deg"] = RadToDeg(a.geodetic.lon_rad);
  j["sun_ra_deg"] = RadToDeg(r.sun_ra_rad);
  j["sun_dec_deg"] = RadToDeg(r.sun_dec_rad);
  j["epoch"] = o.epoch;
  j["f107"] = o.settings.weather.f107;
  j["f81"] = o.settings.weather.f81;
  j[o.settings.weather.three_hour ? "kpp" : "kp"] = o.settings.weather.kp;
  return Result<nlohmann::ordered_json>::Of(std::move(j));
}

}  // namespace aeroform::run
