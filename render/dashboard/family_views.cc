#include "render/dashboard/family_view.h"
#include "render/formation/view.h"
#include "render/thrust/view.h"

namespace aeroform::dashboard {
namespace {

// one line per family that draws something of its own
constexpr const FamilyView* kViews[] = {
    &kLqrView,     // render/formation
    &kThrustView,  // render/thrust
};

}  // namespace

std::span<const FamilyView* const> FamilyViews() { return kViews; }

const FamilyView* FamilyViewOf(std::string_view family) {
  for (const FamilyView* view : kViews) {
    if (!family.empty() && view->family == family) return view;
  }
  return nullptr;
}

}  // namespace aeroform::dashboard
