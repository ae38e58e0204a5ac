#pragma once
// Collision avoidance by differential drag (§4): the family's declaration, registered from engine/avoidance/CMakeLists.txt.
#include "engine/avoidance/spec.h"
#include "engine/scene/family.h"

namespace aeroform {

extern const ControllerFamily kAvoidanceFamily;

}  // namespace aeroform
