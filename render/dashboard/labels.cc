#include "render/dashboard/labels.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <utility>

#include "render/draw/overlap.h"

namespace aeroform::dashboard {

using draw::Align;
using draw::Rect;
using draw::Vec2;

LabelSpot SpotToward(Vec2 at, Vec2 e, float gap) {
  return {at + e * gap, e.x() > 0.3f ? Align::kStart : e.x() < -0.3f ? Align::kEnd : Align::kCenter,
          e.y() < -0.3f ? Align::kEnd : e.y() > 0.3f ? Align::kStart : Align::kCenter};
}

std::vector<LabelSpot> SpotsAround(Vec2 at, float gap, Vec2 toward) {
  std::vector<LabelSpot> spots;
  std::vector<float> along;
  for (int k = 0; k < 8; ++k) {
    const float a = static_cast<float>(k) * static_cast<float>(M_PI) / 4.0f;
    const Vec2 e(std::cos(a), -std::sin(a));  // screen y is down: k = 2 is up
    spots.push_back(SpotToward(at, e, gap));
    along.push_back(toward.norm() > 0.0f ? -e.dot(toward.normalized()) : 0.0f);
  }
  std::vector<size_t> order(8);
  for (size_t i = 0; i < 8; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return along[a] < along[b]; });
  std::vector<LabelSpot> sorted;
  for (const size_t i : order) sorted.push_back(spots[i]);
  return sorted;
}

std::vector<LabelSpot> SpotsAround(Vec2 at, std::initializer_list<float> gaps, Vec2 toward) {
  std::vector<LabelSpot> spots;
  for (const float gap : gaps) {
    for (const LabelSpot& s : SpotsAround(at, gap, toward)) spots.push_back(s);
  }
  return spots;
}

namespace {

// The interval of t in [0, 1] where a + (b − a)·t lies in `box` (Liang–Barsky), if any.
std::optional<std::pair<float, float>> Within(const Vec2& a, const Vec2& b, const Rect& box) {
  float t0 = 0.0f, t1 = 1.0f;
  const Vec2 d = b - a;
  for (int axis = 0; axis < 2; ++axis) {
    const float lo = axis == 0 ? box.x : box.y, hi = lo + (axis == 0 ? box.w : box.h);
    if (d[axis] == 0.0f) {
      if (a[axis] < lo || a[axis] > hi) return std::nullopt;
      continue;
    }
    float u0 = (lo - a[axis]) / d[axis], u1 = (hi - a[axis]) / d[axis];
    if (u0 > u1) std::swap(u0, u1);
    t0 = std::max(t0, u0), t1 = std::min(t1, u1);
  }
  if (!(t0 <= t1)) return std::nullopt;
  return std::pair{t0, t1};
}

}  // namespace

LabelPlacer::LabelPlacer(draw::DrawList& list, const Rect& region, float cell_px, text::GlyphAtlas& atlas,
                         std::map<std::string, size_t>& memory)
    : list_(list),
      region_(region),
      cell_(cell_px),
      nx_(static_cast<int>(std::ceil(region.w / cell_px)) + 1),
      ny_(static_cast<int>(std::ceil(region.h / cell_px)) + 1),
      cells_(static_cast<size_t>(nx_) * static_cast<size_t>(ny_), kFree),
      atlas_(atlas),
      memory_(memory) {}

Rect LabelPlacer::BoxOf(const draw::Text& t) {
  const text::Metrics m = atlas_.Measure(t.font, std::max(1, static_cast<int>(std::lround(t.size_px))), t.utf8);
  return draw::TextBox(t, m.width, m.ascent, m.descent);
}

bool LabelPlacer::CellsOf(const Rect& r, int& x0, int& y0, int& x1, int& y1) const {
  const Rect in = draw::Intersection(r, region_);
  if (!(in.w >= 0.0f && in.h >= 0.0f)) return false;
  x0 = std::max(0, static_cast<int>(std::floor((in.x - region_.x) / cell_)));
  y0 = std::max(0, static_cast<int>(std::floor((in.y - region_.y) / cell_)));
  x1 = std::min(nx_ - 1, static_cast<int>(std::floor((in.x + in.w - region_.x) / cell_)));
  y1 = std::min(ny_ - 1, static_cast<int>(std::floor((in.y + in.h - region_.y) / cell_)));
  return true;
}

void LabelPlacer::MarkRect(const Rect& r, Mark mark, std::vector<uint8_t>& cells) {
  int x0, y0, x1, y1;
  if (!CellsOf(r, x0, y0, x1, y1)) return;
  for (int y = y0; y <= y1; ++y) {
    uint8_t* row = &cells[static_cast<size_t>(y) * static_cast<size_t>(nx_)];
    for (int x = x0; x <= x1; ++x) row[x] = std::max<uint8_t>(row[x], mark);
  }
}

void LabelPlacer::MarkItem(const draw::Item& item) {
  if (item.layer == draw::Layer::kBackdrop || item.layer == draw::Layer::kHalo) return;
  const Mark mark = item.layer == draw::Layer::kPath ? kPathCell : kTaken;
  // every mark is clipped to the item's clip, and covers at least what the item paints
  auto mark_clipped = [&](const Rect& r, Mark m) { MarkRect(draw::Intersection(r, item.clip), m); };
  if (const auto* t = std::get_if<draw::Text>(&item.shape)) {
    mark_clipped(BoxOf(*t), kTaken);
  } else if (const auto* f = std::get_if<draw::Fill>(&item.shape)) {
    mark_clipped(f->rect, kTaken);
  } else if (const auto* tri = std::get_if<draw::Triangles>(&item.shape)) {
    for (size_t i = 0; i + 2 < tri->corners.size(); i += 3) {
      const Vec2 &a = tri->corners[i], &b = tri->corners[i + 1], &c = tri->corners[i + 2];
      const float x0 = std::min({a.x(), b.x(), c.x()}), y0 = std::min({a.y(), b.y(), c.y()});
      const float x1 = std::max({a.x(), b.x(), c.x()}), y1 = std::max({a.y(), b.y(), c.y()});
      mark_clipped({x0, y0, x1 - x0, y1 - y0}, mark);
    }
  } else if (const auto* l = std::get_if<draw::Polyline>(&item.shape)) {
    const LineMarks how = LineMarksOf(*l, item.clip, mark);
    const std::vector<Vec2>& p = l->points;
    const size_t n = p.size();
    for (size_t i = 0; i + 1 < n; ++i) MarkSegment(how, p[i], p[i + 1], false, cells_);
    if (l->closed && n > 2) {
      MarkSegment(how, p[n - 1], p[0], false, cells_);
    } else if (n > 0) {
      MarkSegment(how, p[n - 1], p[n - 1], true, cells_);
    }
  } else if (const auto* d = std::get_if<draw::Disc>(&item.shape)) {
    // the cells whose nearest point is within the radius and whose farthest is outside the hole
    int x0, y0, x1, y1;
    if (!CellsOf(draw::Intersection({d->center.x() - d->radius_px, d->center.y() - d->radius_px, 2 * d->radius_px,
                                     2 * d->radius_px},
                                    item.clip),
                 x0, y0, x1, y1)) {
      return;
    }
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const float cx0 = region_.x + static_cast<float>(x) * cell_, cy0 = region_.y + static_cast<float>(y) * cell_;
        const float nx = std::clamp(d->center.x(), cx0, cx0 + cell_) - d->center.x();
        const float ny = std::clamp(d->center.y(), cy0, cy0 + cell_) - d->center.y();
        const float fx = std::max(std::abs(cx0 - d->center.x()), std::abs(cx0 + cell_ - d->center.x()));
        const float fy = std::max(std::abs(cy0 - d->center.y()), std::abs(cy0 + cell_ - d->center.y()));
        if (std::hypot(nx, ny) <= d->radius_px && std::hypot(fx, fy) >= d->inner_radius_px) {
          uint8_t& c = cells_[static_cast<size_t>(y) * static_cast<size_t>(nx_) + static_cast<size_t>(x)];
          c = std::max<uint8_t>(c, mark);
        }
      }
    }
  }
}

LabelPlacer::LineMarks LabelPlacer::LineMarksOf(const draw::Polyline& line, const Rect& clip, Mark mark) const {
  // samples half a cell apart, each grown by the half width and half a cell: no gap between them
  const float pad = 0.5f * line.width_px + 0.5f * cell_;
  // only the samples whose boxes can reach the cells: a zoomed view's segments may run for
  // kilometres of pixels outside it (a pixel more of margin for the rounding)
  return {pad, draw::Grown(draw::Intersection(clip, region_), pad + 1.0f), clip, mark};
}

void LabelPlacer::MarkSegment(const LineMarks& how, const Vec2& a, const Vec2& b, bool last,
                              std::vector<uint8_t>& cells) {
  const float pad = how.pad;
  auto mark_clipped = [&](const Vec2& p) {
    MarkRect(draw::Intersection({p.x() - pad, p.y() - pad, 2 * pad, 2 * pad}, how.clip), how.mark, cells);
  };
  if (last) return mark_clipped(a);
  // a non-finite state draws non-finite points (a failed run's last frame): nothing to cover, and
  // their count would be a NaN cast to int; a finite but huge segment is bounded the same way
  const float half_cells = (b - a).norm() / (0.5f * cell_);
  if (!std::isfinite(half_cells)) return;
  const int steps = std::max(1, static_cast<int>(std::min(std::ceil(half_cells), 1e6f)));
  const auto inside = Within(a, b, how.reach);
  if (!inside) return;
  const int k0 = std::max(0, static_cast<int>(std::floor(inside->first * static_cast<float>(steps))) - 1);
  const int k1 = std::min(steps, static_cast<int>(std::ceil(inside->second * static_cast<float>(steps))) + 2);
  for (int k = k0; k < k1; ++k) mark_clipped(a + (b - a) * (static_cast<float>(k) / static_cast<float>(steps)));
}

void LabelPlacer::MarkKept(const draw::Item& item, PathMarks& kept) {
  const auto* l = std::get_if<draw::Polyline>(&item.shape);
  if (!l || l->closed || l->points.empty() || item.layer == draw::Layer::kBackdrop ||
      item.layer == draw::Layer::kHalo) {
    return MarkItem(item);
  }
  const Mark mark = item.layer == draw::Layer::kPath ? kPathCell : kTaken;
  const size_t n = l->points.size(), m = kept.points_.size();
  const bool goes_on = kept.cells_.size() == cells_.size() && kept.clip_ == item.clip && kept.region_ == region_ &&
                       kept.width_px_ == l->width_px && kept.cell_px_ == cell_ && kept.mark_ == mark && m <= n &&
                       (m == 0 || std::memcmp(kept.points_.data(), l->points.data(), m * sizeof(Vec2)) == 0);
  if (!goes_on) {
    kept.points_.clear();
    kept.cells_.assign(cells_.size(), kFree);
    kept.clip_ = item.clip, kept.region_ = region_, kept.width_px_ = l->width_px, kept.cell_px_ = cell_;
    kept.mark_ = mark;
  }
  // the segments from the last point kept on; the cells are marked with a maximum, in any order
  const LineMarks how = LineMarksOf(*l, item.clip, mark);
  const std::vector<Vec2>& p = l->points;
  for (size_t i = std::max<size_t>(kept.points_.size(), 1) - 1; i + 1 < n; ++i) {
    MarkSegment(how, p[i], p[i + 1], false, kept.cells_);
    ++kept.segments_marked_;
  }
  kept.points_.insert(kept.points_.end(), l->points.begin() + static_cast<std::ptrdiff_t>(kept.points_.size()),
                      l->points.end());
  // through pointers held apart from the vectors: bytes may alias anything, their own data pointers too
  uint8_t* const to = cells_.data();
  const uint8_t* const from = kept.cells_.data();
  for (size_t c = 0, n_cells = cells_.size(); c < n_cells; ++c) to[c] = std::max(to[c], from[c]);
  MarkSegment(how, p[n - 1], p[n - 1], true, cells_);
}

void LabelPlacer::MarkFrom(size_t first, std::initializer_list<Kept> kept) {
  for (size_t i = first; i < list_.items.size(); ++i) {
    const auto k = std::find_if(kept.begin(), kept.end(), [i](const Kept& e) { return e.item == i; });
    if (k != kept.end()) {
      MarkKept(list_.items[i], *k->marks);
    } else {
      MarkItem(list_.items[i]);
    }
  }
}

LabelPlacer::Cost LabelPlacer::CostOf(const Rect& box) const {
  Cost c;
  c.outside = box.x < region_.x || box.y < region_.y || box.x + box.w > region_.x + region_.w ||
              box.y + box.h > region_.y + region_.h;
  int x0, y0, x1, y1;
  if (!CellsOf(box, x0, y0, x1, y1)) return c;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const uint8_t m = cells_[static_cast<size_t>(y) * static_cast<size_t>(nx_) + static_cast<size_t>(x)];
      c.taken += m == kTaken;
      c.paths += m == kPathCell;
    }
  }
  return c;
}

size_t LabelPlacer::Place(const std::string& key, draw::Text text, const std::vector<LabelSpot>& spots,
                          draw::Color halo) {
  std::vector<Cost> costs;
  std::vector<Rect> boxes;
  // measured once: the spots move the box, not its size
  const text::Metrics m = atlas_.Measure(text.font, std::max(1, static_cast<int>(std::lround(text.size_px))), text.utf8);
  for (const LabelSpot& s : spots) {
    text.pos = s.pos, text.halign = s.halign, text.valign = s.valign;
    boxes.push_back(draw::TextBox(text, m.width, m.ascent, m.descent));
    costs.push_back(CostOf(boxes.back()));
    costs.back().rank = static_cast<double>(costs.size() - 1);
  }
  size_t best = 0;
  for (size_t i = 1; i < spots.size(); ++i) {
    if (costs[i].Total() < costs[best].Total()) best = i;
  }
  // stay where it was while that is free of everything
  const auto last = memory_.find(key);
  if (last != memory_.end() && last->second < spots.size()) {
    const Cost& c = costs[last->second];
    if (!c.outside && c.taken == 0 && c.paths == 0) best = last->second;
  }
  memory_[key] = best;
  text.pos = spots[best].pos, text.halign = spots[best].halign, text.valign = spots[best].valign;
  if (costs[best].taken > 0 || costs[best].paths > 0) {
    list_.items.push_back({region_, draw::RectOf(draw::Grown(boxes[best], 2.0f), halo), draw::Layer::kHalo});
  }
  list_.items.push_back({region_, std::move(text)});
  MarkRect(draw::Grown(boxes[best], 1.0f), kTaken);
  return best;
}

}  // namespace aeroform::dashboard
