#pragma once
// An LQR run's parts of its outputs (render/dashboard/family_view.h): the admissible region of the
// allocation with the run's demands (thesis Fig. 11–13).
#include "render/dashboard/family_view.h"

namespace aeroform::dashboard {

extern const FamilyView kLqrView;

}  // namespace aeroform::dashboard
