#include "engine/scene/controllers.h"

namespace aeroform {
namespace {

// one line per family (its types are in its spec.h)
constexpr ControllerFamily kFamilies[] = {
    {"avoidance", kAvoidanceTypes, CompileAvoidance, AvoidancePlots},  // engine/avoidance
    {"lqr", kLqrTypes, CompileLqr, LqrPlots, LqrStudyCovariance},      // engine/formation
    {"thrust", kThrustTypes, CompileThrust, ThrustPlots},              // engine/thrust
};

}  // namespace

std::span<const ControllerFamily> ControllerFamilies() { return kFamilies; }

const ControllerFamily* FamilyOf(std::string_view type) {
  for (const ControllerFamily& family : kFamilies) {
    if (family.Flies(type)) return &family;
  }
  return nullptr;
}

const ControllerFamily* FamilyNamed(std::string_view name) {
  for (const ControllerFamily& family : kFamilies) {
    if (family.name == name) return &family;
  }
  return nullptr;
}

}  // namespace aeroform
