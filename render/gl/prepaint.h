#pragma once
// Panels painted by the clear. In llvmpipe a clear of the whole frame costs next to nothing (it is
// deferred per tile), while a scissored clear shades its pixels: a dashboard's panels cover 93 % of
// a frame and took a quarter of its drawing. When the fills of a draw list are disjoint from
// everything drawn before them, the frame can be cleared to the panels' colour instead, and only
// what those fills leave uncovered cleared to the background: the same pixels (docs/performance.md,
// "Panels painted by the clear").
#include <optional>
#include <vector>

#include "render/draw/draw_list.h"

namespace aeroform::gl {

/// Whole pixels [x0, x1) × [y0, y1), image rows (y down).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0) * (y1 - y0); }
  bool operator==(const PixelRect&) const = default;
};

bool Overlap(const PixelRect& a, const PixelRect& b);
PixelRect Intersection(const PixelRect& a, const PixelRect& b);

/// The pixels a rectangle's scissor box takes: the floor of its start to the ceiling of its end.
PixelRect ScissorPixels(const draw::Rect& r);

/// The pixels a fill clears: its rectangle within its clip, or none when they do not meet.
PixelRect FillPixels(const draw::Rect& rect, const draw::Rect& clip);

/// Rectangles that cover, once each, exactly the pixels of [0, width) × [0, height) that none of
/// `covered` covers.
std::vector<PixelRect> Uncovered(const std::vector<PixelRect>& covered, int width, int height);

/// One item of a draw list as the planning sees it: a fill and its pixels, or any other item and
/// every pixel it may touch.
struct Footprint {
  bool fill = false;
  draw::Color color;  // a fill's (alpha ignored)
  PixelRect pixels;
};

/// What the clear paints: the frame cleared to `color`, then `uncovered` cleared to the
/// background, and the fills `fills` (indices into the footprints) skipped.
struct Prepaint {
  draw::Color color;
  std::vector<size_t> fills;
  std::vector<PixelRect> uncovered;
};

/// The plan that spares the most pixels, or nothing. A fill of a colour may be painted by the
/// clear when nothing drawn before it touches its pixels but fills of its own colour: then they
/// hold that colour when the fill comes, as they would have after it. Other fills are drawn in
/// their place as before.
std::optional<Prepaint> PlanPrepaint(const std::vector<Footprint>& items, int width, int height);

bool SameRgb(const draw::Color& a, const draw::Color& b);

}  // namespace aeroform::gl
