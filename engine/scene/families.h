#pragma once
// The registry of controller families: the built-in ones, which CMake lists from their folders
// (cmake/families.cmake), and any a program adds before it reads a scene (a test's own family).
// The scene's lists of names (controller.type, view.plots, study.covariance) are made from it.
#include <span>
#include <string_view>
#include <vector>

#include "engine/io/result.h"

namespace aeroform {

struct ControllerFamily;
class FamilySection;
class FamilySections;

/// Every family, built-in ones first, in registration order.
std::span<const ControllerFamily* const> ControllerFamilies();

/// The family that flies controller.type `type`, or null (a plain controller).
const ControllerFamily* FamilyOf(std::string_view type);

/// The family called `name`, or null.
const ControllerFamily* FamilyNamed(std::string_view name);

/// Adds a program's own family (kept by address: a static of the program's). Before any scene is
/// read, on one thread; fails when its name, section or a type is taken.
Status RegisterFamily(const ControllerFamily& family);

/// controller.type's values: none, fixed, scripted, each family's, external.
std::span<const std::string_view> ControllerTypes();
/// Their schema line.
std::string_view ControllerTypesDoc();
/// view.plots' values: the common plots, then each family's own.
std::span<const std::string_view> PlotNames();
/// study.covariance's values: zone, each family's that has one, diagonal.
std::span<const std::string_view> StudyCovariances();
/// Their schema line.
std::string_view StudyCovariancesDoc();

/// The scene's family sections, one for every family in registration order (each made with its
/// defaults where the scene has none).
std::span<FamilySection> CompleteFamilySections(FamilySections& sections);

}  // namespace aeroform
