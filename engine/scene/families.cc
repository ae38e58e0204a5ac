// The family registry (engine/scene/families.h) and the scene's lists of names made from it.
#include "engine/scene/families.h"

#include <string>

#include "engine/scene/family.h"
#include "engine/scene/spec.h"

namespace aeroform {

// The built-in families, in the order their folders register them (generated from
// cmake/families.cmake's aeroform_engine_family lines).
std::span<const ControllerFamily* const> BuiltInControllerFamilies();

namespace {

// The registry and the lists made from it, remade at each registration.
struct Registry {
  std::vector<const ControllerFamily*> families;
  std::vector<std::string_view> types, plots, covariances;
  std::string types_doc, covariances_doc;

  Registry() {
    const auto built_in = BuiltInControllerFamilies();
    families.assign(built_in.begin(), built_in.end());
    Remake();
  }

  void Remake() {
    types.assign(std::begin(kPlainControllerTypes), std::end(kPlainControllerTypes));
    plots.assign(std::begin(kCommonPlots), std::end(kCommonPlots));
    covariances = {"zone"};
    types_doc = "none (plates hold their initial attitude), fixed, scripted";
    covariances_doc = "monte_carlo: the initial error's covariance: zone (zone.sigma_*)";
    for (const ControllerFamily* f : families) {
      types.insert(types.end(), f->types.begin(), f->types.end());
      plots.insert(plots.end(), f->plots.begin(), f->plots.end());
      types_doc += ", " + std::string(f->types_doc);
      if (f->study_covariance) {
        covariances.push_back(f->name);
        covariances_doc += ", " + std::string(f->study_covariance_doc);
      }
    }
    types.push_back(kExternalControllerType);
    types_doc += ", external (a Python function: aeroform.Simulation(scene, controller=f))";
    covariances.push_back("diagonal");
    covariances_doc += " or diagonal (`sigma`)";
  }
};

Registry& TheRegistry() {
  static Registry registry;
  return registry;
}

}  // namespace

std::span<const ControllerFamily* const> ControllerFamilies() { return TheRegistry().families; }

const ControllerFamily* FamilyOf(std::string_view type) {
  for (const ControllerFamily* family : ControllerFamilies()) {
    if (family->Flies(type)) return family;
  }
  return nullptr;
}

const ControllerFamily* FamilyNamed(std::string_view name) {
  for (const ControllerFamily* family : ControllerFamilies()) {
    if (family->name == name) return family;
  }
  return nullptr;
}

Status RegisterFamily(const ControllerFamily& family) {
  Registry& r = TheRegistry();
  const auto taken = [&](std::string_view what, std::string_view name) {
    return Status::Fail("the family \"" + std::string(family.name) + "\": its " + std::string(what) + " \"" +
                        std::string(name) + "\" is taken");
  };
  for (const ControllerFamily* f : r.families) {
    if (f->name == family.name) return taken("name", family.name);
    if (f->SectionKey() == family.SectionKey()) return taken("section", family.SectionKey());
  }
  for (const std::string_view type : family.types) {
    if (std::find(r.types.begin(), r.types.end(), type) != r.types.end()) return taken("controller.type", type);
  }
  for (const std::string_view plot : family.plots) {
    if (std::find(r.plots.begin(), r.plots.end(), plot) != r.plots.end()) return taken("plot", plot);
  }
  r.families.push_back(&family);
  r.Remake();
  return {};
}

std::span<const std::string_view> ControllerTypes() { return TheRegistry().types; }
std::string_view ControllerTypesDoc() { return TheRegistry().types_doc; }
std::span<const std::string_view> PlotNames() { return TheRegistry().plots; }
std::span<const std::string_view> StudyCovariances() { return TheRegistry().covariances; }
std::string_view StudyCovariancesDoc() { return TheRegistry().covariances_doc; }

std::span<FamilySection> CompleteFamilySections(FamilySections& sections) {
  std::vector<FamilySection>& all = sections.All();
  std::vector<FamilySection> ordered;
  ordered.reserve(ControllerFamilies().size());
  for (const ControllerFamily* f : ControllerFamilies()) {
    ordered.push_back(std::move(sections.At(f->SectionKey(), f->new_section)));
  }
  for (FamilySection& s : all) {
    if (s.key().empty()) continue;  // moved into `ordered`
    ordered.push_back(std::move(s));
  }
  all = std::move(ordered);
  return all;
}

}  // namespace aeroform
