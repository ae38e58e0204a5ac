#include "render/dashboard/study_chart.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "render/chart/chart.h"
#include "render/dashboard/page.h"
#include "render/dashboard/theme.h"

namespace aeroform::dashboard {
namespace {

using draw::Color;
using theme::kText;
constexpr Color kSeries[] = {theme::kSat1, theme::kSat2, theme::kPlanned, theme::kReference};
constexpr Color kInfeasible = theme::kViolated;

size_t ColumnOf(const StudyTable& t, const std::string& key) {
  return static_cast<size_t>(std::find(t.columns.begin(), t.columns.end(), key) - t.columns.begin());
}

std::string Shortest(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The columns charted when the study names none: those with a number (or, with `flags`, a
// true/false value) in some row.
std::vector<std::string> DefaultKeys(const StudyTable& t, bool flags) {
  std::vector<std::string> keys;
  for (size_t c = 0; c < t.columns.size(); ++c) {
    const bool charted = std::any_of(t.rows.begin(), t.rows.end(), [&](const auto& row) {
      return row[c].kind == StudyValue::Kind::kNumber || (flags && row[c].kind == StudyValue::Kind::kBool);
    });
    if (charted) keys.push_back(t.columns[c]);
  }
  return keys;
}

// Panel k of n stacked below the page title, full width.
draw::Rect PanelArea(const StudyChartOptions& o, size_t k, size_t n) {
  const float u = static_cast<float>(o.height_px) / 720.0f;
  const float top = 48 * u, bottom = static_cast<float>(o.height_px) - 12 * u, gap = 10 * u;
  const float count = static_cast<float>(std::max<size_t>(1, n));
  const float h = (bottom - top - (count - 1.0f) * gap) / count;
  return {12 * u, top + static_cast<float>(k) * (h + gap), static_cast<float>(o.width_px) - 24 * u, h};
}

// A grid study: contours of the charted keys over the two parameters (log10 axes when log-spaced).
draw::DrawList GridChart(const StudyTable& t, const StudyChartOptions& o, text::GlyphAtlas& atlas) {
  draw::DrawList list =
      ChartPage(o.width_px, o.height_px, t.name + ": study of " + t.parameter + " and " + t.parameter2);
  const float u = static_cast<float>(o.height_px) / 720.0f;
  auto axis_value = [](double v, bool log) { return log ? std::log10(v) : v; };
  chart::Chart c;
  c.area = {12 * u, 48 * u, static_cast<float>(o.width_px) - 24 * u, static_cast<float>(o.height_px) - 60 * u};
  c.x_label = (o.log1 ? "log10 " : "") + t.parameter;
  c.title = (o.log2 ? "log10 " : "") + t.parameter2 + " (vertical)";
  c.x_min = axis_value(o.axis1.front(), o.log1);
  c.x_max = axis_value(o.axis1.back(), o.log1);
  c.y_min = axis_value(o.axis2.front(), o.log2);
  c.y_max = axis_value(o.axis2.back(), o.log2);
  c.font_px = 13.0f * u;
  std::vector<std::string> keys = o.keys;
  const size_t n1 = o.axis1.size(), n2 = o.axis2.size();
  for (size_t k = 0; k < keys.size(); ++k) {
    chart::Contour contour;
    for (double a : o.axis1) contour.xs.push_back(axis_value(a, o.log1));
    for (double b : o.axis2) contour.ys.push_back(axis_value(b, o.log2));
    contour.values.assign(n1 * n2, std::nan(""));
    const size_t col = ColumnOf(t, keys[k]);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t j = 0; j < t.rows.size() && j < n1 * n2; ++j) {
      const double v = t.rows[j][col].AsNumber();
      contour.values[(j % n2) * n1 + j / n2] = v;  // points run parameter2 fastest
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    for (const auto& [key, value] : o.limits) {
      if (key == keys[k]) contour.levels.push_back(value);
    }
    std::string label = keys[k];
    if (contour.levels.empty() && std::isfinite(lo) && hi > lo) {
      if (lo > 0.0 && hi / lo > 20.0) {
        // over decades: 1, 2, 5 × 10^k
        for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e) {
          for (double m : {1.0, 2.0, 5.0}) {
            const double level = m * std::pow(10.0, e);
            if (level > lo && level < hi) contour.levels.push_back(level);
          }
        }
      } else {
        for (double level : chart::NiceTicks(lo, hi, 8)) contour.levels.push_back(level);
      }
      label += " (levels " + Shortest(contour.levels.front()) + " … " + Shortest(contour.levels.back()) + ")";
    } else {
      for (double level : contour.levels) label += " = " + Shortest(level);
    }
    contour.color = kSeries[k % 4];
    contour.width_px = (contour.levels.size() <= 2 ? 2.2f : 1.2f) * u;
    c.contours.push_back(std::move(contour));
    c.series.push_back({label, kSeries[k % 4], {{std::nan(""), 0.0}}, 2.0f * u});
  }
  if (o.best) {
    const size_t j = *o.best;
    c.markers.push_back({{axis_value(t.x[j], o.log1), axis_value(t.x2[j], o.log2)}, kText, 5.0f * u});
    c.series.push_back({"selected", kText, {{std::nan(""), 0.0}}, 2.0f * u});
  }
  chart::Draw(c, atlas, list);
  return list;
}

// A Monte Carlo study: a histogram of each key over the samples, with its 5th, 50th and 95th
// percentiles; a true/false key as its two counts and the rate.
draw::DrawList MonteCarloChart(const StudyTable& t, const StudyChartOptions& o, text::GlyphAtlas& atlas) {
  draw::DrawList list =
      ChartPage(o.width_px, o.height_px, t.name + ": " + std::to_string(t.rows.size()) + " Monte Carlo samples");
  const float u = static_cast<float>(o.height_px) / 720.0f;
  const std::vector<std::string> keys = o.keys.empty() ? DefaultKeys(t, true) : o.keys;
  for (size_t k = 0; k < keys.size(); ++k) {
    const size_t col = ColumnOf(t, keys[k]);
    const ColumnStatistics stats = StatisticsOf(t, col);
    const bool flags = std::all_of(t.rows.begin(), t.rows.end(), [&](const auto& row) {
      return row[col].kind != StudyValue::Kind::kNumber;
    });
    chart::Chart c;
    c.area = PanelArea(o, k, keys.size());
    c.font_px = 13.0f * u;
    c.y_min = 0.0;
    c.x_label = keys[k];
    const Color color = kSeries[k % 4];
    chart::Series s{"", color, {}, 2.0f * u};
    if (stats.n == 0) {
      c.title = keys[k] + ": no values";
      c.series.push_back(std::move(s));
      chart::Draw(c, atlas, list);
      continue;
    }
    // bins: two for a flag, else about sqrt(n) over [min, max]
    const int bins = flags ? 2 : std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(stats.n)))), 5, 40);
    const double lo = flags ? -0.5 : stats.min, hi = flags ? 1.5 : (stats.max > stats.min ? stats.max : stats.min + 1.0);
    std::vector<int> counts(static_cast<size_t>(bins), 0);
    for (const auto& row : t.rows) {
      const double v = row[col].AsNumber();
      if (!std::isfinite(v)) continue;
      const int b = std::clamp(static_cast<int>((v - lo) / (hi - lo) * bins), 0, bins - 1);
      ++counts[static_cast<size_t>(b)];
    }
    const double w = (hi - lo) / bins;
    s.points.emplace_back(lo, 0.0);
    for (int b = 0; b < bins; ++b) {
      s.points.emplace_back(lo + b * w, counts[static_cast<size_t>(b)]);
      s.points.emplace_back(lo + (b + 1) * w, counts[static_cast<size_t>(b)]);
    }
    s.points.emplace_back(hi, 0.0);
    c.x_min = lo;
    c.x_max = hi;
    if (flags) {
      c.title = keys[k] + ": true in " + Shortest(100.0 * stats.mean) + " % of " + std::to_string(stats.n) +
                " samples (left false, right true)";
    } else {
      c.title = keys[k] + ": samples per bin; mean " + Shortest(stats.mean) + ", std " + Shortest(stats.std);
      for (const auto& [label, v] : {std::pair{"p5 ", stats.p05}, std::pair{"p50 ", stats.p50},
                                     std::pair{"p95 ", stats.p95}}) {
        c.v_lines.push_back({v, kText, label + Shortest(v)});
      }
    }
    c.series.push_back(std::move(s));
    chart::Draw(c, atlas, list);
  }
  return list;
}

}  // namespace

draw::DrawList StudyChart(const StudyTable& t, const StudyChartOptions& o, text::GlyphAtlas& atlas) {
  if (o.monte_carlo) return MonteCarloChart(t, o, atlas);
  if (!t.parameter2.empty()) return GridChart(t, o, atlas);
  draw::DrawList list = ChartPage(o.width_px, o.height_px, t.name + ": study of " + t.parameter);
  const float u = static_cast<float>(o.height_px) / 720.0f;
  const float width = static_cast<float>(o.width_px);

  const std::vector<std::string> keys = o.keys.empty() ? DefaultKeys(t, false) : o.keys;

  // a log-spaced sweep is drawn over log10 of its parameter, as the grid charts are
  const auto X = [&](double v) { return o.log1 ? std::log10(v) : v; };
  const auto mid = [&](double a, double b) { return o.log1 ? std::sqrt(a * b) : 0.5 * (a + b); };
  // infeasible points own the half-intervals to their neighbours
  std::vector<chart::XBand> bands;
  std::vector<chart::VLine> lines;
  if (!o.feasible.empty()) {
    const size_t c = ColumnOf(t, o.feasible);
    for (size_t j = 0; j < t.rows.size(); ++j) {
      const StudyValue& v = t.rows[j][c];
      if (v.kind != StudyValue::Kind::kBool || v.flag) continue;
      const double lo = j > 0 ? mid(t.x[j - 1], t.x[j]) : t.x[j];
      const double hi = j + 1 < t.x.size() ? mid(t.x[j], t.x[j + 1]) : t.x[j];
      bands.push_back({X(lo), X(hi), kInfeasible.WithAlpha(0.16f)});
    }
    for (const auto& [a, b] : FeasibilityTransitions(t, o.feasible)) {
      lines.push_back({X(mid(a, b)), kInfeasible, o.transition_label + " ≈ " + Shortest(mid(a, b))});
    }
  }

  const auto [x_lo, x_hi] = std::minmax_element(t.x.begin(), t.x.end());
  for (int k = 0; k < static_cast<int>(keys.size()); ++k) {
    chart::Chart c;
    c.area = PanelArea(o, static_cast<size_t>(k), keys.size());
    c.title = keys[static_cast<size_t>(k)];
    c.x_label = (o.log1 ? "log10 " : "") + t.parameter;
    c.x_min = X(*x_lo);
    c.x_max = *x_hi > *x_lo ? X(*x_hi) : X(*x_lo) + 1.0;
    c.font_px = 13.0f * u;
    c.x_bands = bands;
    c.v_lines = lines;
    const Color color = kSeries[static_cast<size_t>(k) % 4];
    chart::Series s{keys[static_cast<size_t>(k)], color, {}, 2.0f * u};
    const size_t col = ColumnOf(t, keys[static_cast<size_t>(k)]);
    for (size_t j = 0; j < t.rows.size(); ++j) {
      const double y = t.rows[j][col].AsNumber();
      s.points.emplace_back(X(t.x[j]), y);
      if (std::isfinite(y)) c.markers.push_back({{X(t.x[j]), y}, color, 3.5f * u});
    }
    s.label.clear();  // one series a panel: the title names it
    for (const auto& [key, value] : o.limits) {
      if (key != keys[static_cast<size_t>(k)]) continue;
      c.h_lines.push_back({value, kInfeasible, "limit " + Shortest(value)});
    }
    c.series.push_back(std::move(s));
    chart::Draw(c, atlas, list);
  }
  if (!bands.empty()) {
    list.items.push_back({list.Full(), draw::Text{{width - 16 * u, 14 * u},
                                                  "shaded: " + o.feasible + " = false", 13 * u, kInfeasible,
                                                  draw::Font::kSans, draw::Align::kEnd}});
  }
  return list;
}

}  // namespace aeroform::dashboard
