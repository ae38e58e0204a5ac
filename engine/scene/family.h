#pragma once
// A controller family's declaration: everything the scene compiler knows of a family beyond the
// plain controllers (none, fixed, scripted, external), in one record that the family's folder
// defines and registers (docs/development.md, "Adding a controller").
#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/model.h"
#include "engine/scene/checker.h"
#include "engine/scene/family_section.h"

namespace aeroform {

struct ControllerFamily {
  /// The family's one name: its folders', its section's ([controller.<name>]) unless `section`
  /// says otherwise, its Feature::Name() and its view's.
  std::string_view name;
  /// The controller.type values it flies, and how the schema describes them, e.g. "lqr (§5)".
  std::span<const std::string_view> types;
  std::string_view types_doc;
  /// Its [controller.*] section, default-valued (FamilySection::Of<Spec>).
  FamilySection (*new_section)();
  /// Compiles the section into the model's controller and feature, with diagnostics at keys.
  void (*compile)(const SceneSpec& spec, Model& model, Checker& check);
  /// view.plots when the scene gives none: the family's plot strip (names of PlotNames()).
  std::vector<std::string> (*default_plots)(const SceneSpec& spec);
  /// Plots of its own that view.plots may name (its view draws them).
  std::span<const std::string_view> plots = {};
  /// A Monte Carlo study's initial-error covariance, when study.covariance names the family (null: none).
  Matrix6d (*study_covariance)(const SceneSpec& base, const Model& model) = nullptr;
  /// Its schema words, e.g. "lqr (controller.lqr.sigma_*)".
  std::string_view study_covariance_doc = {};
  /// Whether its plates may move on every step (the perturbed model then integrates with
  /// Runge–Kutta, which restarts cheaply: docs/performance.md).
  bool plates_move_every_step = false;
  /// The section's key when it is not the name (e.g. "avoid").
  std::string_view section = {};

  std::string_view SectionKey() const { return section.empty() ? name : section; }
  bool Flies(std::string_view type) const { return std::find(types.begin(), types.end(), type) != types.end(); }
};

}  // namespace aeroform
