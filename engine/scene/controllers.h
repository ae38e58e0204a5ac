#pragma once
// The controller families the scene compiler knows beyond the plain ones (none, fixed, scripted,
// external): each compiles its [controller.*] section into the model's controller and feature,
// from its own folder. Adding one: a folder and a line in controllers.cc (docs/development.md,
// "Adding a controller").
#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/model.h"
#include "engine/scene/checker.h"

namespace aeroform {

struct ControllerFamily {
  std::string_view name;
  std::span<const std::string_view> types;  // the controller.type values it flies
  void (*compile)(const SceneSpec& spec, Model& model, Checker& check);
  // view.plots when the scene gives none: the family's plot strip (names of kPlots)
  std::vector<std::string> (*default_plots)(const SceneSpec& spec);
  // a Monte Carlo study's initial-error covariance, when study.covariance names the family (null: none)
  Matrix6d (*study_covariance)(const SceneSpec& base, const Model& model) = nullptr;

  bool Flies(std::string_view type) const { return std::find(types.begin(), types.end(), type) != types.end(); }
};

/// Every registered family, in a fixed order.
std::span<const ControllerFamily> ControllerFamilies();

/// The family that flies controller.type `type`, or null (a plain controller).
const ControllerFamily* FamilyOf(std::string_view type);

/// The family called `name`, or null.
const ControllerFamily* FamilyNamed(std::string_view name);

// The families' compile steps, each defined in its folder's compile.cc.
void CompileAvoidance(const SceneSpec& spec, Model& model, Checker& check);
std::vector<std::string> AvoidancePlots(const SceneSpec& spec);
void CompileLqr(const SceneSpec& spec, Model& model, Checker& check);
std::vector<std::string> LqrPlots(const SceneSpec& spec);
Matrix6d LqrStudyCovariance(const SceneSpec& base, const Model& model);
void CompileThrust(const SceneSpec& spec, Model& model, Checker& check);
std::vector<std::string> ThrustPlots(const SceneSpec& spec);

}  // namespace aeroform
