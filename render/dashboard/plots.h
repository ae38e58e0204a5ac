#pragma once
// The plot strip's charts, by the names view.plots takes (PlotNames of engine/scene/families.h): one
// function per chart in a table, so that a name without a chart cannot draw another's.
#include <Eigen/Core>
#include <array>
#include <limits>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/sim.h"
#include "render/chart/chart.h"

namespace aeroform::dashboard {

/// What the dashboard keeps of each snapshot for its plots and trails.
struct Sample {
  double t_s;
  Eigen::Vector3d rel_O_m;
  Eigen::Vector3d u, u_cmd, u_dem;
  double theta1_deg, theta2_deg, theta1_cmd_deg, theta2_cmd_deg, phi1_deg, phi2_deg;
  double rate1_deg_s, rate2_deg_s;  // the plates' slew rates
  double distance_m, zone_radius_m, zone_radius_t_m, error_m;
  Eigen::Vector3d n1_O, n2_O;  // plate normals
  double density1_kg_m3, height1_m, linear_difference_m;  // the perturbed model (NaN otherwise)
  // what the controller family's plots draw, one value a name of its view's `sampled` (family_view.h)
  std::vector<double> family;
  /// Its value `i`: NaN where the family set none (or the scene flies another).
  double Family(size_t i) const { return i < family.size() ? family[i] : std::numeric_limits<double>::quiet_NaN(); }
};

/// What a chart of the strip draws from: the frame's snapshot, the history up to it, and its slot.
struct PlotInput {
  const Snapshot& s;
  const std::vector<Sample>& history;
  draw::Rect area;  // the chart's slot in the strip
  float u;          // pixels per pixel of a 720-high frame

  /// A chart in the slot with the title, over the run's time with the cursor at now.
  chart::Chart Make(std::string title) const;
  /// One series of the history up to now (dashes on/off in 720-high pixels; 0: solid).
  chart::Series SeriesOf(const char* label, draw::Color color, double (*value)(const Sample&), float on = 0,
                         float off = 0) const;
  /// The run's end time, at least 1 s.
  double TimeEnd() const { return std::max(s.duration_s, 1.0); }
};

using PlotFunction = chart::Chart (*)(const PlotInput&);
using NamedPlot = std::pair<std::string_view, PlotFunction>;

/// The common charts of the strip, by name, in kCommonPlots order (engine/scene/spec.h).
std::span<const NamedPlot> PlotTable();

/// The chart called `name`, common or a family's (family_view.h; defined with the families' table), or null.
PlotFunction FindPlot(std::string_view name);

}  // namespace aeroform::dashboard
