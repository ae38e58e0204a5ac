#pragma once
// A design model with J2 for controllers on the linear model: the constant in-plane rates of
// RelativeModel that best fit, by least squares, how a deputy actually moves about satellite 1
// under gravity and J2 (docs/methods.md, "A design model with J2").
#include "engine/core/relative_model.h"
#include "engine/io/result.h"
#include "engine/perturbed/orbit.h"

namespace aeroform {

/// Satellite 1 from x1_I and a deputy from rel_O (frame O) flown under gravity alone for one
/// period_s, sampled every step_s: the a and b of x'' = −2a z', z'' = 2a x' + b z that fit the
/// sampled accelerations (central differences of the relative velocity) in the least-squares
/// sense. k stays ω²: the cross-track motion under J2 is driven by the node's differential drift,
/// which a constant stiffness does not hold. Fails with the integrator's message, or when the fit
/// is no ellipse.
Result<RelativeModel> FitMeanRelativeModel(const GravityParams& gravity, const Vector6d& x1_I, const Vector6d& rel_O,
                                  double omega_rad_s, double period_s, double step_s);

}  // namespace aeroform
