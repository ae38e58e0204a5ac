#pragma once
// `aeroform density`: the atmosphere model at a point and epoch, as JSON.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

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

/// The answer of `aeroform density`: the JSON object, or why there is none and the exit code.
struct DensityReport {
  int code = 0;           // kExitOk, kExitBadInput or kExitIo
  std::string error;      // when code != 0, the message after "aeroform density: "
  nlohmann::ordered_json json;
};

/// Evaluates the density at the options' point and epoch (the Python module's density() too).
DensityReport EvaluateDensityReport(DensityOptions options);

/// Evaluates the density and prints it as JSON; 2 for bad input.
int Density(DensityOptions options);

}  // namespace aeroform::cli
