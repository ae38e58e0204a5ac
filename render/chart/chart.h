#pragma once
// Charts as draw-list items: axes, ticks, labels, legend, lines, markers, shaded bands, a cursor.
// The dashboard's plot strip uses them; study outputs will use them for chart.png.
#include <Eigen/Core>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include "render/draw/draw_list.h"
#include "render/draw/simplify.h"
#include "render/text/text.h"

namespace aeroform::chart {

/// A line through data points; NaN points break it.
struct Series {
  std::string label;
  draw::Color color;
  std::vector<Eigen::Vector2d> points;
  float width_px = 1.5f;
  float dash_on_px = 0.0f, dash_off_px = 0.0f;
};

/// A horizontal band of y values, shaded.
struct Band {
  double y0 = 0.0, y1 = 0.0;
  draw::Color color;
};

/// A vertical band of x values, shaded over the plot's height.
struct XBand {
  double x0 = 0.0, x1 = 0.0;
  draw::Color color;
};

/// A vertical line at x with a label beside its top.
struct VLine {
  double x = 0.0;
  draw::Color color;
  std::string label;
};

/// A horizontal line at y with a label above its right end; the y range includes it.
struct HLine {
  double y = 0.0;
  draw::Color color;
  std::string label;
};

/// A point marker.
struct Marker {
  Eigen::Vector2d at;
  draw::Color color;
  float radius_px = 3.5f;
};

/// Contour lines of a function sampled on a grid (row-major: values[j·xs.size() + i] at xs[i], ys[j]).
struct Contour {
  std::vector<double> xs, ys;
  std::vector<double> values;
  std::vector<double> levels;
  draw::Color color;
  float width_px = 1.2f;
};

/// The segments of the level-`level` line of `c` (marching squares, linear interpolation).
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ContourSegments(const Contour& c, double level);

/// One chart in a rectangle of the frame.
struct Chart {
  draw::Rect area;              // everything, labels included
  std::string title;            // top left: what is plotted, with its unit
  std::string x_label;          // below the axis, with its unit
  double x_min = 0.0, x_max = 1.0;
  std::optional<double> y_min, y_max;  // from the data (with a margin) when absent
  std::vector<Series> series;
  std::vector<Band> bands;
  std::vector<XBand> x_bands;
  std::vector<VLine> v_lines;
  std::vector<HLine> h_lines;
  std::vector<Marker> markers;
  std::vector<Contour> contours;
  std::optional<double> cursor_x;  // a vertical line, e.g. "now"
  float font_px = 12.0f;
  // solid series are drawn simplified to within this (render/draw/simplify.h); 0: every sample
  float simplify_px = draw::kSimplifyTolerancePx;
};

/// A stretch of a series beyond the chart's y range: where it is furthest out.
struct OffRange {
  size_t series = 0;   // its index in Chart::series
  bool above = false;  // beyond the top (else the bottom)
  Eigen::Vector2d extreme;  // its point furthest out
};

/// The y range a chart draws: its own bounds where given, the data's (with a margin) otherwise.
std::pair<double, double> YRangeOf(const Chart& chart);

/// Every stretch of a series beyond the y range, in series order then x order. Draw clips the
/// lines at the range and marks each stretch on the edge it leaves by (a small arrowhead), with
/// the value furthest out beside the furthest of each edge.
std::vector<OffRange> OffRangeOf(const Chart& chart);

/// The smallest 1, 2 or 5 × 10^k that is at least x (> 0).
double NiceStep(double x);

/// 1-2-5 ticks covering [lo, hi], at most about `max_ticks`.
std::vector<double> NiceTicks(double lo, double hi, int max_ticks);

/// The plot rectangle (inside the labels) of a chart: its left margin as wide as its y labels.
draw::Rect PlotArea(const Chart& chart, text::GlyphAtlas& atlas);

/// Appends the chart's items to `list`. With `growing`, the chart's lines are simplified by its
/// walkers, one a line in order (as many are added as needed): a chart drawn again with samples
/// appended walks only the new ones (draw::GrowingSimplifier); the items are the same.
void Draw(const Chart& chart, text::GlyphAtlas& atlas, draw::DrawList& list,
          std::vector<draw::GrowingSimplifier>* growing = nullptr);

}  // namespace aeroform::chart
