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

size_t SharedPoints(const draw::Polyline& before, const draw::Polyline& after) {
  if (before.closed || after.closed || before.width_px != after.width_px || before.color != after.color ||
      before.dash_on_px != after.dash_on_px || before.dash_off_px != after.dash_off_px || before.once != after.once) {
    return 0;
  }
  const bool colors = !after.point_colors.empty();
  if (colors != !before.point_colors.empty()) return 0;
  if (colors && (before.point_colors.size() != before.points.size() ||
                 after.point_colors.size() != after.points.size())) {
    return 0;
  }
  const size_t most = std::min(before.points.size(), after.points.size());
  size_t k = 0;
  while (k < most && before.points[k] == after.points[k] && (!colors || before.point_colors[k] == after.point_colors[k])) {
    ++k;
  }
  return k;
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
    const size_t shared = lb && la && a.clip == b.clip && a.layer == b.layer ? SharedPoints(*lb, *la) : 0;
    if (shared > 0) {
      // the segments from the last point shared on, before and after; their caps reach back over it
      auto tail = [&](const draw::Item& item, const draw::Polyline& l) {
        if (l.points.size() <= shared) return;
        const auto from = static_cast<std::ptrdiff_t>(shared - 1);
        draw::Polyline t{{l.points.begin() + from, l.points.end()}, l.width_px, l.color, {},
                         l.dash_on_px, l.dash_off_px, l.closed, l.once};
        if (!l.point_colors.empty()) t.point_colors.assign(l.point_colors.begin() + from, l.point_colors.end());
        add(touched({item.clip, std::move(t), item.layer}));
      };
      tail(b, *lb);
      tail(a, *la);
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
