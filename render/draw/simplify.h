#pragma once
// A line reduced to the points a pixel grid can tell apart, before it is drawn.
#include "render/draw/draw_list.h"

namespace aeroform::draw {

/// The points of an open line that matter at `tolerance_px`: every point of the result lies within
/// `tolerance_px` of the line and every point of the line within `tolerance_px` of the result
/// (their Hausdorff distance), and every dropped point's colour within `color_tolerance` per
/// channel of the kept point before it. The points kept are the line's own, and appending points
/// to the line changes only the result's last point and what follows it. A dashed line's dashes
/// lie along the points: its chords are at most half `tolerance_px` shorter, over the whole line,
/// than the points they stand for (a straight run of samples goes; a curve keeps most of its
/// points). Open lines come back drawn once a pixel (Polyline::once), with every point when the
/// tolerance is 0; closed lines, and lines with a point that is not finite, come back as they are.
Polyline Simplified(const Polyline& line, float tolerance_px, float color_tolerance = 1.0f / 255.0f);

/// The tolerance frames are reduced with: a line's coverage moves by at most this at any pixel
/// when the renderer draws it once a pixel (render/gl/renderer.h), under the snapshot comparison's
/// slack for edges (docs/snapshots.md).
inline constexpr float kSimplifyTolerancePx = 1.0f / 32.0f;

}  // namespace aeroform::draw
