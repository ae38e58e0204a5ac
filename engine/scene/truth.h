#pragma once
// What the perturbed truth model starts from (docs/methods.md, "The perturbed model"), for the
// truth itself and for controllers whose design looks at it.
#include "engine/core/model.h"
#include "engine/perturbed/orbit.h"
#include "engine/scene/spec.h"

namespace aeroform {

/// Gravity with J2 of [physics].
GravityParams TruthGravityOf(const SceneSpec& spec);

/// Satellite 1's inertial state at t = 0: the circular orbit of the compiled model `model`.
Vector6d Satellite1Start_I(const SceneSpec& spec, const Model& model);

}  // namespace aeroform
