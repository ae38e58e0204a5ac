#pragma once
// `aeroform density`: the atmosphere model at a point and epoch, as JSON (render/run/density.h).
#include "render/run/density.h"

namespace aeroform::cli {

/// Evaluates the density and prints it as JSON; 2 for bad input, 3 when the tables cannot be read.
int Density(const run::DensityQuery& query);

}  // namespace aeroform::cli
