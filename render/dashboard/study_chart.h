#pragma once
// chart.png of a study: one panel per charted key against the swept value, infeasible points
// shaded and feasibility transitions marked.
#include <optional>
#include <string>
#include <vector>

#include "engine/study/study.h"
#include "render/draw/draw_list.h"
#include "render/text/text.h"

namespace aeroform::dashboard {

/// What to draw of a study table.
struct StudyChartOptions {
  int width_px = 1280;
  int height_px = 720;
  std::vector<std::string> keys;  // panels, top to bottom (empty: every numeric column)
  std::string feasible;           // a true/false column, or empty
  std::string transition_label;
  std::vector<std::pair<std::string, double>> limits;  // horizontal lines (contours on a grid): key, value
  // a grid (two parameters): its axes, whether they are log-spaced, and the selected point
  std::vector<double> axis1, axis2;
  bool log1 = false, log2 = false;
  std::optional<size_t> best;
  bool monte_carlo = false;       // histograms of the keys over the samples
};

/// The draw list of chart.png.
draw::DrawList StudyChart(const StudyTable& table, const StudyChartOptions& options, text::GlyphAtlas& atlas);

}  // namespace aeroform::dashboard
