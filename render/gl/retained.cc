#include "render/gl/retained.h"

#include <algorithm>
#include <variant>

namespace aeroform::gl {
namespace {

PixelRect Union(const PixelRect& a, const PixelRect& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

// Rectangles that overlap or touch become their union, so that no pixel is drawn twice and the
// redraw stays a few batches. (Overlaps would draw right: each rectangle starts from the fill.)
std::vector<PixelRect> Merged(std::vector<PixelRect> rects) {
  constexpr size_t kMost = 8;
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t i = 0; i < rects.size() && !merged; ++i) {
      for (size_t j = i + 1; j < rects.size() && !merged; ++j) {
        const PixelRect& a = rects[i];
        const PixelRect& b = rects[j];
        if (a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1) {
          rects[i] = Union(a, b);
          rects.erase(rects.begin() + static_cast<std::ptrdiff_t>(j));
          merged = true;
        }
      }
    }
  }
  if (rects.size() > kMost) {
    PixelRect all;
    for (const PixelRect& r : rects) all = Union(all, r);
    rects = {all};
  }
  return rects;
}

}  // namespace

bool Extends(const draw::Polyline& before, const draw::Polyline& after) {
  const size_t n = before.points.size();
  if (before.closed || after.closed || after.points.size() < n) return false;
  if (before.width_px != after.width_px || before.color != after.color ||
      before.dash_on_px != after.dash_on_px || before.dash_off_px != after.dash_off_px) {
    return false;
  }
  const bool colors = !after.point_colors.empty();
  if (colors != !before.point_colors.empty()) return false;
  if (colors && (before.point_colors.size() != n || after.point_colors.size() != after.points.size() ||
                 !std::equal(before.point_colors.begin(), before.point_colors.end(), after.point_colors.begin()))) {
    return false;
  }
  return std::equal(before.points.begin(), before.points.end(), after.points.begin());
}

std::optional<std::vector<PixelRect>> Damage(const std::vector<draw::Item>& before,
                                             std::span<const draw::Item> after,
                                             const PixelRect& region, const TouchedFn& touched) {
  if (before.size() != after.size()) return std::nullopt;
  std::vector<PixelRect> rects;
  auto add = [&](const PixelRect& r) {
    const PixelRect in = Intersection(r, region);
    if (!in.empty()) rects.push_back(in);
  };
  for (size_t i = 0; i < after.size(); ++i) {
    const draw::Item& b = before[i];
    const draw::Item& a = after[i];
    if (a == b) continue;
    const auto* lb = std::get_if<draw::Polyline>(&b.shape);
    const auto* la = std::get_if<draw::Polyline>(&a.shape);
    if (lb && la && a.clip == b.clip && a.layer == b.layer && Extends(*lb, *la)) {
      // the segments from the last point before on; their square caps reach back over it
      const auto from = static_cast<std::ptrdiff_t>(std::max<size_t>(lb->points.size(), 1) - 1);
      draw::Polyline tail{{la->points.begin() + from, la->points.end()}, la->width_px, la->color, {},
                          la->dash_on_px, la->dash_off_px, la->closed};
      if (!la->point_colors.empty()) tail.point_colors.assign(la->point_colors.begin() + from, la->point_colors.end());
      add(touched({a.clip, std::move(tail), a.layer}));
      continue;
    }
    add(touched(b));
    add(touched(a));
  }
  rects = Merged(std::move(rects));
  long long area = 0;
  for (const PixelRect& r : rects) area += r.area();
  if (2 * area > region.area()) return std::nullopt;  // not worth the bookkeeping
  return rects;
}

bool Retainable(const draw::DrawList& list, const draw::Region& r, const PixelRect& region) {
  if (region.empty() || r.first_item >= r.end_item || r.end_item > list.items.size()) return false;
  const draw::Item& first = list.items[r.first_item];
  const auto* fill = std::get_if<draw::Fill>(&first.shape);
  if (!fill) return false;
  const PixelRect painted = FillPixels(fill->rect, first.clip);
  if (Intersection(painted, region).area() != region.area()) return false;
  for (size_t i = r.first_item; i < r.end_item; ++i) {
    if (std::holds_alternative<draw::Mesh>(list.items[i].shape)) return false;
  }
  return true;
}

}  // namespace aeroform::gl
