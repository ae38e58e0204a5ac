#pragma once
// Air density at a point and epoch from one of three models: what `aeroform density` answers and
// what the perturbed model will call.
#include <Eigen/Core>
#include <optional>
#include <string>

#include "engine/io/result.h"
#include "engine/atmosphere/geodesy.h"
#include "engine/atmosphere/gost2004.h"

namespace aeroform {

enum class DensityModel { kConstant, kExponential, kGost2004 };

/// Model and its parameters.
struct DensitySettings {
  DensityModel model = DensityModel::kGost2004;
  double constant_kg_m3 = 1e-11;        // constant model; also ρ at the reference height
  double reference_height_km = 340.0;   // exponential: ρ(h) = ρ_ref exp(−(h − h_ref)/H)
  double scale_height_km = 50.0;
  SpaceWeather weather;
};

/// Where: an Earth-fixed or inertial position, or a geodetic point.
struct DensityPoint {
  enum class Kind { kGeodetic, kEcef, kEci } kind = Kind::kGeodetic;
  Geodetic geodetic;           // kGeodetic (height in m)
  Eigen::Vector3d r_m = Eigen::Vector3d::Zero();  // kEcef or kEci
};

/// The density, or why it cannot be given (a height outside the model's range).
struct DensityAnswer {
  Result<DensityResult> result;  // or why the model does not reach the point
  Geodetic geodetic;             // the point used
};

/// Evaluates the model (tables needed only for kGost2004).
DensityAnswer EvaluateDensity(const DensitySettings& settings, const Gost2004Tables* tables,
                              const DensityPoint& point, const Epoch& epoch);
/// The same with the instant's angles computed once by the caller, for several points at one time.
DensityAnswer EvaluateDensity(const DensitySettings& settings, const Gost2004Tables* tables,
                              const DensityPoint& point, const InstantAngles& at);

}  // namespace aeroform
