#pragma once
// What a controller family draws of its own (render/<family>/view.cc), declared once and registered
// from its folder (cmake/families.cmake), so that the dashboard and the program name no family
// (docs/development.md, "Adding a controller"). A family's view is picked by Snapshot::family, the
// engine's Feature::Name().
#include <Eigen/Core>
#include <array>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/model.h"
#include "engine/core/sim.h"
#include "engine/io/result.h"
#include "render/dashboard/plots.h"
#include "render/draw/draw_list.h"
#include "render/text/text.h"

namespace aeroform::dashboard {

/// Adds a line to the Numbers panel: label, value, the value's colour.
using NumbersLine = std::function<void(const std::string& label, const std::string& value, draw::Color color)>;

/// The control's arrow at satellite 2 in the formation view.
struct ControlArrow {
  Eigen::Vector3d dir_O;  // unit
  float length_px;        // in 720-high pixels
  float width_px;
  draw::Color color;
  const char* label;  // a literal
};

/// A picture a completed run adds to its folder, drawn when the run renders.
struct RunChart {
  std::string file;
  int width_px = 1280, height_px = 720;
  std::function<draw::DrawList(text::GlyphAtlas&)> draw;
};

/// What a completed run adds to its folder: text files (name, contents) and charts.
struct RunExtras {
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<RunChart> charts;
};

/// What the run recorded every frame interval for the extras (model units of the control).
struct RunRecordings {
  const std::vector<Eigen::Vector3d>& demanded;
  const std::vector<Eigen::Vector3d>& realised;
};

/// A plot of the review page (render/review): telemetry columns over time under a title.
struct ReviewPlot {
  const char* name;  // as view.plots names it
  const char* title;
  std::array<const char*, 4> columns;  // null past the last
};

/// One family's parts; a part left null is the dashboard's common one.
struct FamilyView {
  std::string_view family;  // Feature::Name() of its engine part
  /// The close-up panel in place of the plates', drawn over the panel's fill in `box` (u: pixels
  /// per pixel of a 720-high frame).
  void (*close_up)(const Snapshot& s, const draw::Rect& box, float u, draw::DrawList& list) = nullptr;
  /// The Numbers panel's lines in place of the common ones.
  void (*numbers)(const Snapshot& s, const NumbersLine& line) = nullptr;
  /// The control arrow at satellite 2; nullopt: the common f₂ − f₁ arrow.
  std::optional<ControlArrow> (*control_arrow)(const Snapshot& s) = nullptr;
  /// The names of the values of each snapshot that its plots draw (Sample::family), and the
  /// function that gives them, one a name (NaN where it sets none).
  std::span<const std::string_view> sampled;
  void (*sample)(const Snapshot& s, std::span<double> values) = nullptr;
  /// Its charts of the plot strip, by the names view.plots takes, and the review page's of them.
  std::span<const NamedPlot> plots;
  std::span<const ReviewPlot> review_plots;
  /// What a completed run adds to its folder.
  RunExtras (*run_extras)(const Model& model, const RunRecordings& recorded) = nullptr;
};

/// Every family's view: the built-in ones (their folders' aeroform_view_family lines), then any a
/// program registered.
std::span<const FamilyView* const> FamilyViews();

/// Adds a program's own family view (kept by address: a static of the program's), before any frame
/// is drawn; fails when its family has a view already or a plot's name is taken.
Status RegisterFamilyView(const FamilyView& view);

/// The view of `family`, or null when it draws nothing of its own (also for an empty name).
const FamilyView* FamilyViewOf(std::string_view family);

}  // namespace aeroform::dashboard
