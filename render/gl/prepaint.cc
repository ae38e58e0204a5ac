#include "render/gl/prepaint.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace aeroform::gl {

bool Overlap(const PixelRect& a, const PixelRect& b) { return !Intersection(a, b).empty(); }

PixelRect Intersection(const PixelRect& a, const PixelRect& b) {
  return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

namespace {

// A pixel coordinate as an int, within ±2^30 (a state gone non-finite draws at any coordinate;
// NaN becomes −2^30).
int Whole(double v) { return v > -1073741824.0 ? static_cast<int>(std::min(v, 1073741824.0)) : -1073741824; }

}  // namespace

PixelRect ScissorPixels(const draw::Rect& r) {
  // the ends summed in float, as GL's scissor always was
  return {Whole(std::floor(r.x)), Whole(std::floor(r.y)), Whole(std::ceil(r.x + r.w)), Whole(std::ceil(r.y + r.h))};
}

PixelRect FillPixels(const draw::Rect& r, const draw::Rect& c) {
  const float x0 = std::max(c.x, r.x), y0 = std::max(c.y, r.y);
  const float x1 = std::min(c.x + c.w, r.x + r.w), y1 = std::min(c.y + c.h, r.y + r.h);
  if (!(x1 > x0 && y1 > y0)) return {};
  return ScissorPixels({x0, y0, x1 - x0, y1 - y0});
}

std::vector<PixelRect> Uncovered(const std::vector<PixelRect>& covered, int width, int height) {
  const PixelRect frame{0, 0, width, height};
  std::vector<PixelRect> in;
  std::vector<int> ys = {0, height};
  for (const PixelRect& r : covered) {
    const PixelRect c = Intersection(r, frame);
    if (c.empty()) continue;
    in.push_back(c);
    ys.insert(ys.end(), {c.y0, c.y1});
  }
  std::sort(ys.begin(), ys.end());
  ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
  std::vector<PixelRect> out;
  std::map<std::pair<int, int>, size_t> open;  // a gap's columns → the rectangle it extends downwards
  for (size_t b = 0; b + 1 < ys.size(); ++b) {
    const int ya = ys[b], yb = ys[b + 1];
    // the covered columns of this band of rows, then the gaps between them
    std::vector<std::pair<int, int>> spans;
    for (const PixelRect& r : in) {
      if (r.y0 <= ya && r.y1 >= yb) spans.emplace_back(r.x0, r.x1);
    }
    std::sort(spans.begin(), spans.end());
    int x = 0;
    auto gap = [&](int x0, int x1) {
      const auto it = open.find({x0, x1});
      if (it != open.end() && out[it->second].y1 == ya) {
        out[it->second].y1 = yb;
      } else {
        open[{x0, x1}] = out.size();
        out.push_back({x0, ya, x1, yb});
      }
    };
    for (const auto& [x0, x1] : spans) {
      if (x0 > x) gap(x, x0);
      x = std::max(x, x1);
    }
    if (x < width) gap(x, width);
  }
  return out;
}

bool SameRgb(const draw::Color& a, const draw::Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

std::optional<Prepaint> PlanPrepaint(const std::vector<Footprint>& items, int width, int height) {
  std::optional<Prepaint> best;
  long long best_saving = 0;  // pixels cleared by the fills skipped, less the gaps cleared instead
  std::vector<draw::Color> colours;
  for (const Footprint& f : items) {
    if (f.fill && std::none_of(colours.begin(), colours.end(), [&](const draw::Color& c) { return SameRgb(c, f.color); })) {
      colours.push_back(f.color);
    }
  }
  for (const draw::Color& colour : colours) {
    Prepaint plan{colour, {}, {}};
    std::vector<PixelRect> painted;
    long long filled = 0;
    for (size_t i = 0; i < items.size(); ++i) {
      const Footprint& f = items[i];
      if (!f.fill || f.pixels.empty() || !SameRgb(f.color, colour)) continue;
      // anything before it on its pixels but a fill of its colour, and it is drawn in its place
      bool free = true;
      for (size_t j = 0; j < i && free; ++j) {
        const Footprint& e = items[j];
        free = (e.fill && SameRgb(e.color, colour)) || !Overlap(e.pixels, f.pixels);
      }
      if (!free) continue;
      plan.fills.push_back(i);
      painted.push_back(f.pixels);
      filled += f.pixels.area();
    }
    plan.uncovered = Uncovered(painted, width, height);
    long long gaps = 0;
    for (const PixelRect& r : plan.uncovered) gaps += r.area();
    if (filled - gaps > best_saving) {
      best_saving = filled - gaps;
      best = std::move(plan);
    }
  }
  return best;
}

}  // namespace aeroform::gl
