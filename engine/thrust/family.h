#pragma once
// The time-optimal finite-thrust manoeuvres of [C] (§8): the family's declaration, registered from engine/thrust/CMakeLists.txt.
#include "engine/thrust/spec.h"
#include "engine/scene/family.h"

namespace aeroform {

extern const ControllerFamily kThrustFamily;

}  // namespace aeroform
