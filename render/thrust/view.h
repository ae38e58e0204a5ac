#pragma once
// A thrust manoeuvre's parts of the frame (render/dashboard/family_view.h): the engine's direction
// in the close-up and at satellite 2, its Numbers, and the charts of the secular variables (§8).
#include "render/dashboard/family_view.h"

namespace aeroform::dashboard {

extern const FamilyView kThrustView;

}  // namespace aeroform::dashboard
