#include "render/chart/chart.h"

#include "render/draw/overlap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>


namespace aeroform::chart {
namespace {

const draw::Color kPanel = draw::Hex(0x161b26);
const draw::Color kGrid = draw::Hex(0x283040);
const draw::Color kAxis = draw::Hex(0x5b6780);
const draw::Color kText = draw::Hex(0xe6e9ef);
const draw::Color kMuted = draw::Hex(0x9aa3b5);

std::string TickText(double v, double step) {
  char buf[32];
  if (std::abs(v) < 1e-12 * std::max(1.0, step)) v = 0.0;
  if (std::abs(v) >= 1e5 || (std::abs(v) < 1e-3 && v != 0.0)) {
    std::snprintf(buf, sizeof buf, "%.1e", v);
  } else {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  }
  return buf;
}

// A label and the backing under it (its text's box and a margin), clipped to `clip`: what a line
// of the plot may pass beneath.
void LabelOnBacking(draw::Text t, const draw::Rect& clip, text::GlyphAtlas& atlas, std::vector<draw::Item>& out) {
  const text::Metrics m = atlas.Measure(t.font, static_cast<int>(std::lround(t.size_px)), t.utf8);
  const draw::Rect box = draw::TextBox(t, m.width, m.ascent, m.descent);
  const float pad = 0.15f * t.size_px;
  out.push_back({clip, draw::RectOf({box.x - pad, box.y - pad, box.w + 2 * pad, box.h + 2 * pad}, kPanel.WithAlpha(0.88f)),
                 draw::Layer::kHalo});
  out.push_back({clip, std::move(t)});
}

// Dashed vertical lines, and their labels at the bottom of the plot; the labels of lines close
// together go up a row each, so that none covers another. The labels go in `labels`, drawn after the
// plot's lines (each on a backing, so that a line may pass beneath it).
template <class ToX>
void VLines(const std::vector<VLine>& lines, const draw::Rect& plot, float f, const ToX& X, text::GlyphAtlas& atlas,
            const std::vector<draw::Rect>& avoid, draw::DrawList& list, std::vector<draw::Item>& labels) {
  std::vector<std::vector<std::pair<float, float>>> rows;  // the x spans taken in each row
  for (const VLine& v : lines) {
    const float x = X(v.x);
    draw::Polyline line{{{x, plot.y}, {x, plot.y + plot.h}}, 1.5f, v.color};
    line.dash_on_px = 0.5f * f;
    line.dash_off_px = 0.35f * f;
    list.items.push_back({plot, line, draw::Layer::kPath});
    const bool right = x < plot.x + 0.6f * plot.w;
    const float width = atlas.Measure(draw::Font::kSans, static_cast<int>(std::lround(f)), v.label).width;
    const float x0 = right ? x + 0.4f * f : x - 0.4f * f - width, x1 = x0 + width;
    // a line with its descent, a row up for each label or marker in the way
    const auto y_of = [&](size_t row) { return plot.y + plot.h - 0.4f * f - 1.35f * f * static_cast<float>(row); };
    size_t row = 0;
    for (;; ++row) {
      const bool labels_free = row >= rows.size() || std::none_of(rows[row].begin(), rows[row].end(), [&](const std::pair<float, float>& span) {
        return x0 < span.second + 0.5f * f && span.first < x1 + 0.5f * f;
      });
      const float y = y_of(row);
      const bool markers_free = std::none_of(avoid.begin(), avoid.end(), [&](const draw::Rect& r) {
        return x0 < r.x + r.w && r.x < x1 && y - 1.2f * f < r.y + r.h && r.y < y + 0.3f * f;
      });
      if ((labels_free && markers_free) || y_of(row + 1) < plot.y + 1.2f * f) break;
    }
    if (row >= rows.size()) rows.resize(row + 1);
    rows[row].emplace_back(x0, x1);
    LabelOnBacking(draw::Text{{right ? x0 : x1, y_of(row)}, v.label, f, v.color, draw::Font::kSans,
                              right ? draw::Align::kStart : draw::Align::kEnd, draw::Align::kEnd},
                   plot, atlas, labels);
  }
}

}  // namespace

double NiceStep(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {1.0, 2.0, 5.0}) {
    if (m * p >= x) return m * p;
  }
  return 10.0 * p;
}

std::vector<double> NiceTicks(double lo, double hi, int max_ticks) {
  std::vector<double> ticks;
  if (!(hi > lo) || max_ticks < 1) return ticks;
  const double step = NiceStep((hi - lo) / max_ticks);
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) ticks.push_back(t);
  return ticks;
}

std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> ContourSegments(const Contour& c, double level) {
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> out;
  const size_t nx = c.xs.size(), ny = c.ys.size();
  if (nx < 2 || ny < 2 || c.values.size() != nx * ny) return out;
  const auto v = [&](size_t i, size_t j) { return c.values[j * nx + i]; };
  for (size_t j = 0; j + 1 < ny; ++j) {
    for (size_t i = 0; i + 1 < nx; ++i) {
      // corners counter-clockwise from (i, j); crossings on the edges between them
      const Eigen::Vector2d p[4] = {{c.xs[i], c.ys[j]}, {c.xs[i + 1], c.ys[j]}, {c.xs[i + 1], c.ys[j + 1]},
                                    {c.xs[i], c.ys[j + 1]}};
      const double f[4] = {v(i, j) - level, v(i + 1, j) - level, v(i + 1, j + 1) - level, v(i, j + 1) - level};
      std::vector<Eigen::Vector2d> cross;
      for (int e = 0; e < 4; ++e) {
        const int k = (e + 1) % 4;
        if ((f[e] < 0) != (f[k] < 0)) cross.push_back(p[e] + (p[k] - p[e]) * (f[e] / (f[e] - f[k])));
      }
      if (cross.size() == 2) {
        out.emplace_back(cross[0], cross[1]);
      } else if (cross.size() == 4) {
        // a saddle: pair the crossings by the cell centre's side
        const double centre = 0.25 * (f[0] + f[1] + f[2] + f[3]);
        const bool joined = (centre < 0) == (f[0] < 0);
        out.emplace_back(cross[0], cross[joined ? 3 : 1]);
        out.emplace_back(cross[2], cross[joined ? 1 : 3]);
      }
    }
  }
  return out;
}

namespace {

// The y ticks of a plot of height `plot_h_px` over [y_lo, y_hi], and their spacing.
std::pair<std::vector<double>, double> YTicks(const Chart& c, double y_lo, double y_hi, float plot_h_px) {
  std::vector<double> yt = NiceTicks(y_lo, y_hi, std::max(2, static_cast<int>(plot_h_px / (2.2f * c.font_px))));
  const double step = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  return {std::move(yt), step};
}

// The plot rectangle, its left margin wide enough for the widest y label (a label ends 0.4 f
// left of the plot and keeps 0.3 f from the chart's edge): a chart draws within its area.
draw::Rect PlotAreaFor(const Chart& c, double y_lo, double y_hi, text::GlyphAtlas& atlas) {
  const float f = c.font_px;
  const float bottom = 2.9f * f, top = 1.9f * f, right = 0.8f * f;
  const float h = c.area.h - top - bottom;
  float left = 4.6f * f;
  const auto [yt, step] = YTicks(c, y_lo, y_hi, h);
  for (const double t : yt) {
    const float w = atlas.Measure(draw::Font::kSans, static_cast<int>(std::lround(f)), TickText(t, step)).width;
    left = std::max(left, w + 0.7f * f);
  }
  return {c.area.x + left, c.area.y + top, c.area.w - left - right, h};
}

}  // namespace

draw::Rect PlotArea(const Chart& c, text::GlyphAtlas& atlas) {
  const auto [y_lo, y_hi] = YRangeOf(c);
  return PlotAreaFor(c, y_lo, y_hi, atlas);
}

namespace {

// Data to pixels in a chart's plot area.
struct Mapping {
  draw::Rect full, plot;
  double x_min, x_max, y_lo, y_hi;
  float X(double x) const { return plot.x + static_cast<float>((x - x_min) / (x_max - x_min)) * plot.w; }
  float Y(double y) const { return plot.y + plot.h - static_cast<float>((y - y_lo) / (y_hi - y_lo)) * plot.h; }
};

}  // namespace

std::pair<double, double> YRangeOf(const Chart& c) {
  double y_lo = c.y_min.value_or(std::numeric_limits<double>::infinity());
  double y_hi = c.y_max.value_or(-std::numeric_limits<double>::infinity());
  if (!c.y_min || !c.y_max) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Series& s : c.series) {
      for (const auto& p : s.points) {
        if (std::isfinite(p.y())) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
      }
    }
    for (const Band& b : c.bands) lo = std::min({lo, b.y0, b.y1}), hi = std::max({hi, b.y0, b.y1});
    for (const HLine& l : c.h_lines) lo = std::min(lo, l.y), hi = std::max(hi, l.y);
    if (!std::isfinite(lo)) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
      // constant data: a range around it (±1 about zero, ±half of it otherwise)
      const double half = std::abs(hi) > 1e-12 ? 0.5 * std::abs(hi) : 1.0;
      lo -= half, hi += half;
    }
    const double pad = 0.08 * (hi - lo);
    if (!c.y_min) y_lo = lo - pad;
    if (!c.y_max) y_hi = hi + pad;
  }
  return {y_lo, y_hi};
}

namespace {

// The stretches beyond [y_lo, y_hi] (OffRangeOf, for a range known already).
std::vector<OffRange> OffRangeIn(const Chart& c, double y_lo, double y_hi) {
  std::vector<OffRange> out;
  for (size_t i = 0; i < c.series.size(); ++i) {
    std::optional<OffRange> run;
    for (const auto& p : c.series[i].points) {
      const bool finite = std::isfinite(p.x()) && std::isfinite(p.y());
      const bool above = finite && p.y() > y_hi, below = finite && p.y() < y_lo;
      if (run && (!finite || (run->above ? !above : !below))) out.push_back(*run), run.reset();
      if (!above && !below) continue;
      if (!run) run = OffRange{i, above, p};
      if (above ? p.y() > run->extreme.y() : p.y() < run->extreme.y()) run->extreme = p;
    }
    if (run) out.push_back(*run);
  }
  return out;
}

}  // namespace

std::vector<OffRange> OffRangeOf(const Chart& c) {
  const auto [y_lo, y_hi] = YRangeOf(c);
  return OffRangeIn(c, y_lo, y_hi);
}

namespace {

// A series' line as polylines inside the y range [y_lo, y_hi], handed over a point at a time
// (`add`) and a polyline at a time (`end`): cut where it crosses an edge (the crossing
// interpolated), NaN breaking it.
template <class Add, class End>
void ClippedRuns(const std::vector<Eigen::Vector2d>& points, double y_lo, double y_hi, const Add& add, const End& end) {
  const auto inside = [&](const Eigen::Vector2d& p) { return p.y() >= y_lo && p.y() <= y_hi; };
  const auto cut = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b, double y) {
    const double t = (y - a.y()) / (b.y() - a.y());
    return Eigen::Vector2d(a.x() + t * (b.x() - a.x()), y);
  };
  const Eigen::Vector2d* last = nullptr;
  for (const auto& p : points) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      end();
      last = nullptr;
      continue;
    }
    if (last && !(inside(*last) && inside(p))) {
      // the part of last → p inside the range, if any
      Eigen::Vector2d a = *last, b = p;
      if (a.y() > y_hi) a = b.y() < y_hi ? cut(a, b, y_hi) : a;
      if (a.y() < y_lo) a = b.y() > y_lo ? cut(a, b, y_lo) : a;
      if (b.y() > y_hi) b = a.y() < y_hi ? cut(a, b, y_hi) : b;
      if (b.y() < y_lo) b = a.y() > y_lo ? cut(a, b, y_lo) : b;
      if (inside(a) && inside(b)) {
        if (!inside(*last)) end(), add(a);
        add(b);
      }
      if (!inside(p)) end();
    } else if (inside(p)) {
      add(p);
    }
    last = &p;
  }
  end();
}

// The marks of the stretches beyond the y range: an arrowhead on the edge at each, pointing out,
// and beside the furthest of each edge its value.
void OffRangeMarks(const Chart& c, const Mapping& m, text::GlyphAtlas& atlas, draw::DrawList& list) {
  const float f = c.font_px;
  const std::vector<OffRange> off = OffRangeIn(c, m.y_lo, m.y_hi);
  const OffRange* furthest[2] = {nullptr, nullptr};  // above, below
  for (const OffRange& r : off) {
    const float in = r.above ? 0.55f * f : -0.55f * f, half = 0.4f * f;
    const float x = std::clamp(m.X(r.extreme.x()), m.plot.x + half, m.plot.x + m.plot.w - half);
    const float edge = r.above ? m.plot.y : m.plot.y + m.plot.h;
    list.items.push_back({m.plot, draw::Triangles{{{x, edge}, {x - half, edge + in}, {x + half, edge + in}},
                                                  c.series[r.series].color}});
    const OffRange*& best = furthest[r.above ? 0 : 1];
    if (!best || (r.above ? r.extreme.y() > best->extreme.y() : r.extreme.y() < best->extreme.y())) best = &r;
  }
  for (const OffRange* r : furthest) {
    if (!r) continue;
    const float x = m.X(r->extreme.x());
    const bool left_half = x < m.plot.x + 0.5f * m.plot.w;
    char value[32];
    std::snprintf(value, sizeof value, "%s %.3g", r->above ? "↑" : "↓", r->extreme.y());
    // below (above) the arrowheads' row, on a backing: a line may pass beneath it
    const float y = r->above ? m.plot.y + 0.75f * f : m.plot.y + m.plot.h - 0.75f * f;
    LabelOnBacking(draw::Text{{left_half ? x + 0.5f * f : x - 0.5f * f, y}, value, f, c.series[r->series].color,
                              draw::Font::kSans, left_half ? draw::Align::kStart : draw::Align::kEnd,
                              r->above ? draw::Align::kStart : draw::Align::kEnd},
                   m.plot, atlas, list.items);
  }
}

// The grid, the ticks and their labels, the frame, the x label and the title.
void Axes(const Chart& c, const Mapping& m, text::GlyphAtlas& atlas, draw::DrawList& list) {
  const draw::Rect& plot = m.plot;
  const draw::Rect& full = m.full;
  const float f = c.font_px;
  const std::vector<double> xt = NiceTicks(c.x_min, c.x_max, std::max(2, static_cast<int>(plot.w / (6 * f))));
  const auto [yt, ystep] = YTicks(c, m.y_lo, m.y_hi, plot.h);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0;
  const int size = static_cast<int>(std::lround(f));
  // a label centred on its tick, but kept inside the chart's panel at either end
  struct TickLabel {
    float x, half_w;
    std::string text;
  };
  std::vector<TickLabel> x_labels;
  for (double t : xt) {
    std::string label = TickText(t, xstep);
    const float half = 0.5f * atlas.Measure(draw::Font::kSans, size, label).width;
    x_labels.push_back({std::clamp(m.X(t), c.area.x + half + 2.0f, c.area.x + c.area.w - half - 2.0f), half, std::move(label)});
  }
  // an axis label as wide as to reach under a tick's label goes lower, clear of it
  const float axis_half = 0.5f * atlas.Measure(draw::Font::kSans, size, c.x_label).width;
  const bool crowded = !c.x_label.empty() && std::any_of(x_labels.begin(), x_labels.end(), [&](const TickLabel& l) {
    return std::abs(l.x - (plot.x + 0.5f * plot.w)) < l.half_w + axis_half + 0.3f * f;
  });
  for (size_t i = 0; i < xt.size(); ++i) {
    const float x = m.X(xt[i]);
    list.items.push_back({plot, draw::Polyline{{{x, plot.y}, {x, plot.y + plot.h}}, 1.0f, kGrid}, draw::Layer::kBackdrop});
    // below the lowest y label, which is centred on the plot's bottom edge
    list.items.push_back({full, draw::Text{{x_labels[i].x, plot.y + plot.h + 0.5f * f},
                                           x_labels[i].text, f, kMuted, draw::Font::kSans, draw::Align::kCenter,
                                           draw::Align::kStart}});
  }
  for (double t : yt) {
    const float y = m.Y(t);
    list.items.push_back({plot, draw::Polyline{{{plot.x, y}, {plot.x + plot.w, y}}, 1.0f, kGrid}, draw::Layer::kBackdrop});
    // (none where it would reach into the title's row)
    if (y - 0.6f * f < c.area.y + 1.7f * f) continue;
    list.items.push_back({full, draw::Text{{plot.x - 0.4f * f, y}, TickText(t, ystep), f, kMuted,
                                           draw::Font::kSans, draw::Align::kEnd, draw::Align::kCenter}});
  }
  draw::Polyline frame{{{plot.x, plot.y}, {plot.x + plot.w, plot.y}, {plot.x + plot.w, plot.y + plot.h},
                        {plot.x, plot.y + plot.h}},
                       1.0f, kAxis};
  frame.closed = true;
  list.items.push_back({full, frame, draw::Layer::kBackdrop});
  list.items.push_back({full, draw::Text{{plot.x + 0.5f * plot.w, c.area.y + c.area.h - (crowded ? 0.12f : 0.25f) * f}, c.x_label, f,
                                         kMuted, draw::Font::kSans, draw::Align::kCenter, draw::Align::kEnd}});
  list.items.push_back({full, draw::Text{{c.area.x + 0.6f * f, c.area.y + 0.45f * f}, c.title, f, kText,
                                         draw::Font::kSansBold}});

}

// Bands, reference lines, the series, contours, markers and the cursor.
void Marks(const Chart& c, const Mapping& m, text::GlyphAtlas& atlas, draw::DrawList& list,
           std::vector<draw::GrowingSimplifier>* growing) {
  const draw::Rect& plot = m.plot;
  const float f = c.font_px;
  for (const Band& b : c.bands) {
    const float y0 = std::clamp(m.Y(b.y1), plot.y, plot.y + plot.h), y1 = std::clamp(m.Y(b.y0), plot.y, plot.y + plot.h);
    list.items.push_back({plot, draw::RectOf({plot.x, y0, plot.w, y1 - y0}, b.color), draw::Layer::kBackdrop});
  }
  for (const XBand& b : c.x_bands) {
    const float x0 = std::clamp(m.X(b.x0), plot.x, plot.x + plot.w), x1 = std::clamp(m.X(b.x1), plot.x, plot.x + plot.w);
    list.items.push_back({plot, draw::RectOf({x0, plot.y, x1 - x0, plot.h}, b.color), draw::Layer::kBackdrop});
  }
  std::vector<draw::Item> labels;  // the lines' labels, over every line of the plot
  std::vector<draw::Rect> marker_boxes;
  for (const Marker& marker : c.markers) {
    const float r = marker.radius_px + 0.2f * f;
    marker_boxes.push_back({m.X(marker.at.x()) - r, m.Y(marker.at.y()) - r, 2 * r, 2 * r});
  }
  VLines(c.v_lines, plot, f, [&](double x) { return m.X(x); }, atlas, marker_boxes, list, labels);
  for (const HLine& l : c.h_lines) {
    const float y = m.Y(l.y);
    draw::Polyline line{{{plot.x, y}, {plot.x + plot.w, y}}, 1.5f, l.color};
    line.dash_on_px = 0.5f * f;
    line.dash_off_px = 0.35f * f;
    list.items.push_back({plot, line, draw::Layer::kPath});
    const bool below = y - plot.y < 1.6f * f;  // no room above the line
    LabelOnBacking(draw::Text{{plot.x + plot.w - 0.4f * f, below ? y + 0.3f * f : y - 0.2f * f}, l.label, f, l.color,
                              draw::Font::kSans, draw::Align::kEnd, below ? draw::Align::kStart : draw::Align::kEnd},
                   plot, atlas, labels);
  }
  size_t lines = 0;  // the chart's lines so far: the k-th goes on from (*growing)[k]
  for (const Series& s : c.series) {
    draw::Polyline line{{}, s.width_px, s.color};
    line.dash_on_px = s.dash_on_px;
    line.dash_off_px = s.dash_off_px;
    line.points.reserve(s.points.size());
    auto flush = [&] {
      // a series of thousands of samples a few hundred pixels wide: what the pixels can show of it
      if (line.points.size() >= 2) {
        if (growing && growing->size() <= lines) growing->resize(lines + 1);
        list.items.push_back({plot,
                              growing ? (*growing)[lines].Simplified(line, c.simplify_px)
                                      : draw::Simplified(line, c.simplify_px),
                              draw::Layer::kPath});
        ++lines;
      }
      line.points.clear();
    };
    ClippedRuns(s.points, m.y_lo, m.y_hi, [&](const Eigen::Vector2d& p) { line.points.push_back({m.X(p.x()), m.Y(p.y())}); },
                flush);
  }
  for (const Contour& k : c.contours) {
    for (const double level : k.levels) {
      for (const auto& [a, b] : ContourSegments(k, level)) {
        list.items.push_back({plot, draw::Polyline{{{m.X(a.x()), m.Y(a.y())}, {m.X(b.x()), m.Y(b.y())}}, k.width_px, k.color}, draw::Layer::kPath});
      }
    }
  }
  for (const Marker& marker : c.markers) {
    list.items.push_back({plot, draw::Disc{{m.X(marker.at.x()), m.Y(marker.at.y())}, marker.radius_px, 0.0f, marker.color}});
  }
  list.items.insert(list.items.end(), labels.begin(), labels.end());
  if (c.cursor_x) {
    const float x = m.X(*c.cursor_x);
    list.items.push_back({plot, draw::Polyline{{{x, plot.y}, {x, plot.y + plot.h}}, 1.5f, kText.WithAlpha(0.6f)}, draw::Layer::kPath});
  }
  OffRangeMarks(c, m, atlas, list);  // over the cursor: its value stays legible

}

// The legend: right-aligned on the title row, or else in rows inside the plot's top right, as many
// as its width needs, on a backing.
void Legend(const Chart& c, const draw::Rect& full, const draw::Rect& plot, text::GlyphAtlas& atlas, draw::DrawList& list) {
  const float f = c.font_px;
  const int size = static_cast<int>(std::lround(f));
  std::vector<std::pair<const Series*, float>> entries;  // right to left, with their widths
  float legend_w = 0;
  for (auto it = c.series.rbegin(); it != c.series.rend(); ++it) {
    if (it->label.empty()) continue;
    entries.emplace_back(&*it, atlas.Measure(draw::Font::kSans, size, it->label).width + 2.8f * f);
    legend_w += entries.back().second;
  }
  const float title_w = atlas.Measure(draw::Font::kSansBold, size, c.title).width;
  const bool on_title_row = title_w + legend_w + 2.0f * f <= c.area.w;
  std::vector<std::vector<std::pair<const Series*, float>>> rows(1);
  float row_w = 0;
  for (const auto& e : entries) {
    if (!on_title_row && !rows.back().empty() && row_w + e.second > plot.w - 0.8f * f) rows.emplace_back(), row_w = 0;
    rows.back().push_back(e);
    row_w += e.second;
  }
  for (size_t r = 0; r < rows.size() && !entries.empty(); ++r) {
    float lx = on_title_row ? c.area.x + c.area.w - 0.6f * f : plot.x + plot.w - 0.4f * f;
    const float ly = on_title_row ? c.area.y + 0.45f * f : plot.y + 0.35f * f + 1.5f * f * static_cast<float>(r);
    if (!on_title_row) {
      float w = 0;
      for (const auto& e : rows[r]) w += e.second;
      list.items.push_back({plot, draw::RectOf({lx - w - 0.2f * f, ly - 0.2f * f, w + 0.4f * f, 1.5f * f},
                                               kPanel.WithAlpha(0.88f)),
                            draw::Layer::kHalo});
    }
    for (const auto& [series, width] : rows[r]) {
      list.items.push_back({full, draw::Text{{lx, ly}, series->label, f, kMuted, draw::Font::kSans,
                                             draw::Align::kEnd, draw::Align::kStart}});
      lx -= width - 2.4f * f;
      draw::Polyline swatch{{{lx - 1.6f * f, ly + 0.6f * f}, {lx, ly + 0.6f * f}}, 2.0f, series->color};
      swatch.dash_on_px = series->dash_on_px;
      swatch.dash_off_px = series->dash_off_px;
      list.items.push_back({full, swatch});
      lx -= 2.4f * f;
    }
  }
}

}  // namespace

void Draw(const Chart& c, text::GlyphAtlas& atlas, draw::DrawList& list, std::vector<draw::GrowingSimplifier>* growing) {
  const auto [y_lo, y_hi] = YRangeOf(c);
  const Mapping m{list.Full(), PlotAreaFor(c, y_lo, y_hi, atlas), c.x_min, c.x_max, y_lo, y_hi};
  const size_t first = list.items.size();
  list.items.push_back({m.full, draw::Fill{c.area, kPanel}});
  Axes(c, m, atlas, list);
  Marks(c, m, atlas, list, growing);
  Legend(c, m.full, m.plot, atlas, list);
  // a chart decides its own pixels: a renderer may keep them while its series grow
  list.regions.push_back({c.area, first, list.items.size()});
}

}  // namespace aeroform::chart
