#pragma once
// `aeroform density`: the atmosphere model at a point and epoch, as JSON.
#include <optional>
#include <string>
#include <vector>

#include "engine/atmosphere/density.h"

namespace aeroform::cli {

// Options of `aeroform density`.
struct DensityOptions {
  std::optional<double> altitude_km;
  double lat_deg = 0.0, lon_deg = 0.0;
  std::vector<double> ecef_m, eci_m;
  std::string epoch = "2012-01-01T00:00:00Z";
  std::string model = "gost2004";
  DensitySettings settings;
  std::optional<double> kpp;
};

/// Evaluates the density and prints it as JSON; 2 for bad input.
int Density(DensityOptions options);

}  // namespace aeroform::cli
