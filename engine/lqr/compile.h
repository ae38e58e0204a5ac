#pragma once
// LQR formation control from a scene's [controller.lqr].
#include "engine/lqr/lqr_controller.h"
#include "engine/lqr/spec.h"

namespace aeroform {

/// The selection (§5.3) settings of a scene's [controller.lqr]: its σ of the initial error.
SelectionSettings SelectionSettingsOf(const LqrControllerSpec& lqr);

}  // namespace aeroform
