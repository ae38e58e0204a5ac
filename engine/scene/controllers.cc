#include "engine/scene/controllers.h"

namespace aeroform {
namespace {

constexpr std::string_view kAvoidanceTypes[] = {"avoid_linear", "avoid_optimal"};
constexpr std::string_view kLqrTypes[] = {"lqr"};
constexpr std::string_view kThrustTypes[] = {"thrust_joint", "thrust_sequential"};

// one line per family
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
