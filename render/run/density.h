#pragma once
// The atmosphere model at a point and epoch, as `aeroform density` prints it and the Python
// module's density() returns it.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/atmosphere/density.h"
#include "engine/scene/scene.h"

namespace aeroform::run {

/// Where, when and with which model.
struct DensityQuery {
  std::optional<double> altitude_km;
  double lat_deg = 0.0, lon_deg = 0.0;
  std::vector<double> ecef_m, eci_m;
  std::string epoch = "2012-01-01T00:00:00Z";
  std::string model = "gost2004";
  DensitySettings settings;
  std::optional<double> kpp;
};

/// The density and what it was computed from, as a JSON object; bad input as diagnostics (the
/// program's option names in them). Throws IoError when GOST's tables cannot be read.
Result<nlohmann::ordered_json> DensityJson(DensityQuery query);

}  // namespace aeroform::run
