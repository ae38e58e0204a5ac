#pragma once
// LQR formation control with drag and lift (§5): the family's declaration, registered from engine/lqr/CMakeLists.txt.
#include "engine/lqr/spec.h"
#include "engine/scene/family.h"

namespace aeroform {

extern const ControllerFamily kLqrFamily;

}  // namespace aeroform
