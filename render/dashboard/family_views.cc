// The family views' registry (family_view.h) and the plot strip's lookup over it.
#include <algorithm>
#include <string>
#include <vector>

#include "render/dashboard/family_view.h"

namespace aeroform::dashboard {

// The built-in views, in the order their folders register them (generated from
// cmake/families.cmake's aeroform_view_family lines).
std::span<const FamilyView* const> BuiltInFamilyViews();

namespace {

std::vector<const FamilyView*>& Views() {
  static std::vector<const FamilyView*> views = [] {
    const auto built_in = BuiltInFamilyViews();
    return std::vector<const FamilyView*>(built_in.begin(), built_in.end());
  }();
  return views;
}

}  // namespace

std::span<const FamilyView* const> FamilyViews() { return Views(); }

const FamilyView* FamilyViewOf(std::string_view family) {
  for (const FamilyView* view : Views()) {
    if (!family.empty() && view->family == family) return view;
  }
  return nullptr;
}

Status RegisterFamilyView(const FamilyView& view) {
  if (FamilyViewOf(view.family)) return Status::Fail("the family \"" + std::string(view.family) + "\" has a view already");
  for (const auto& [name, plot] : view.plots) {
    if (FindPlot(name)) return Status::Fail("the plot \"" + std::string(name) + "\" is drawn already");
  }
  Views().push_back(&view);
  return {};
}

PlotFunction FindPlot(std::string_view name) {
  for (const auto& [n, f] : PlotTable()) {
    if (n == name) return f;
  }
  // a family's chart draws (empty) in any scene that asks for it, as the common ones do
  for (const FamilyView* view : Views()) {
    for (const auto& [n, f] : view->plots) {
      if (n == name) return f;
    }
  }
  return nullptr;
}

}  // namespace aeroform::dashboard
