#pragma once
// Regions kept from one frame to the next. A dashboard's plots grow by a sample a frame while
// their axes stay put, yet drawing them whole took two thirds of a long scene's frame. A region
// (draw::Region) depends on its own items only, so the pixels of the last frame stay right
// wherever none of its items changed: the renderer puts them back and redraws the rest, every
// item clipped to it, in the same order. The pixels are the same as a whole redraw's
// (docs/performance.md, "Plots kept between frames").
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "render/draw/draw_list.h"
#include "render/gl/prepaint.h"

namespace aeroform::gl {

/// Every pixel an item may touch (its clip included).
using TouchedFn = std::function<PixelRect(const draw::Item&)>;

/// How many first points `after` shares with `before`, when both are the same line but for what
/// follows them (0 when they differ in anything else). Their first segments are then the same
/// quads, dashes included (their phase is the length along the line), so only the segments from
/// the last point shared on can differ: a line that grew, or a simplified line (simplify.h) whose
/// last point moved on.
size_t SharedPoints(const draw::Polyline& before, const draw::Polyline& after);

/// The pixels of `region` where `after` (a region's items) can differ from `before` (the same
/// region's items in the last frame), as few rectangles, or nothing when it is about all of it.
/// An item that changed counts where it was and where it is; a line that grew or moved its end,
/// its segments from the last point shared on, before and after.
std::optional<std::vector<PixelRect>> Damage(const std::vector<draw::Item>& before,
                                             std::span<const draw::Item> after,
                                             const PixelRect& region, const TouchedFn& touched);

/// Whether items [first, end) of `list` form a region the renderer may keep: the first a fill
/// that covers `region` (pixels), no mesh among them (they use the depth buffer).
bool Retainable(const draw::DrawList& list, const draw::Region& r, const PixelRect& region);

}  // namespace aeroform::gl
