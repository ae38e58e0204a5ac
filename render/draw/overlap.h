#pragma once
// Which drawn things a rectangle meets, in pixels: the dashboard's label placement and the test
// that looks for text written over other things both ask this of a draw list.
#include <functional>
#include <vector>

#include "render/draw/draw_list.h"

namespace aeroform::draw {

/// The overlap of two rectangles (w or h ≤ 0 when they are apart).
Rect Intersection(const Rect& a, const Rect& b);
/// Whether two rectangles share an area (touching edges do not).
bool Overlaps(const Rect& a, const Rect& b);
/// `r` grown by `d` on every side (shrunk for d < 0).
Rect Grown(const Rect& r, float d);

/// The box of a text item whose run is `width` wide, `ascent` high above the baseline and
/// `descent` below it, placed as the renderer places it (see Text's alignments).
Rect TextBox(const Text& t, float width, float ascent, float descent);

/// Whether the pixels a shape paints inside its clip meet `r`: lines with their width (dashes as if
/// solid), rings without their hole, meshes as their clip. Not for text, whose box needs a font.
bool Touches(const Item& item, const Rect& r);

/// A text item written over something: indices of the text and the other item in the list.
struct Collision {
  size_t text = 0, other = 0;
};

/// Every text whose box (shrunk by `slack_px`, so that boxes touching by a pixel of rounding do
/// not count) meets another text's box, or a solid or path item the text is not on top of an
/// opaque Fill of, or a path with no halo between the two (see Layer). `text_box` gives a text
/// item's box: TextBox with the font's measures.
std::vector<Collision> FindCollisions(const DrawList& list, const std::function<Rect(const Text&)>& text_box,
                                      float slack_px = 1.0f);

}  // namespace aeroform::draw
