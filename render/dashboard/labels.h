#pragma once
// Labels of a view placed where they cover the fewest drawn things. Each label has candidate spots
// in order of preference and takes the cheapest: covering a satellite, plate, arrow, marker or
// other text costs most, crossing a path (trail, plan, orbit) little, a later spot a little more.
// What covers is read from the draw list itself, on a coarse grid of cells marked conservatively (a
// cell free on the grid is free in the picture). A label that crosses a path is drawn on a halo.
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include "render/draw/draw_list.h"
#include "render/text/text.h"

namespace aeroform::dashboard {

/// Where a label may go: its position and alignment (as draw::Text's).
struct LabelSpot {
  draw::Vec2 pos;
  draw::Align halign = draw::Align::kStart;
  draw::Align valign = draw::Align::kStart;
};

/// The spot at `gap` px from `at` in the direction `e` (unit, screen px, y down), aligned so that
/// the text extends away from `at`.
LabelSpot SpotToward(draw::Vec2 at, draw::Vec2 e, float gap);

/// The eight spots around `at` at `gap` px (east first, then counter-clockwise on screen), each
/// aligned so that the text extends away from `at`; ordered by how well they point along `toward`
/// (screen px, y down; zero keeps the order).
std::vector<LabelSpot> SpotsAround(draw::Vec2 at, float gap, draw::Vec2 toward = {0, 0});

/// SpotsAround at each gap in turn: nearer rings first.
std::vector<LabelSpot> SpotsAround(draw::Vec2 at, std::initializer_list<float> gaps, draw::Vec2 toward = {0, 0});

/// Places the labels of one region of one frame. `memory` (kept by the caller between frames) holds
/// each label's last spot, so that a label stays where it is while that spot stays free.
class LabelPlacer {
 public:
  LabelPlacer(draw::DrawList& list, const draw::Rect& region, float cell_px, text::GlyphAtlas& atlas,
              std::map<std::string, size_t>& memory);

  /// Marks what list.items[first, end) paint inside the region: solid things, text and opaque
  /// fills as taken, paths as crossable on a halo; backdrops not at all.
  void MarkFrom(size_t first);
  /// Adds `text` at the best of `spots` (the text's own pos and alignment are replaced), on a halo
  /// if it crosses a path, and marks it taken. Returns the spot's index.
  size_t Place(const std::string& key, draw::Text text, const std::vector<LabelSpot>& spots, draw::Color halo);

 private:
  // cells of solid things and of paths covered; a spot further down the list costs a little more,
  // so that crossing a path on a halo (some 20 cells) is worth it against about a ring of 8 spots
  struct Cost {
    double taken = 0, paths = 0, rank = 0;
    bool outside = false;
    double Total() const { return (outside ? 1e9 : 0.0) + 1e4 * taken + paths + 2.5 * rank; }
  };
  enum Mark : uint8_t { kFree = 0, kPathCell = 1, kTaken = 2 };
  draw::Rect BoxOf(const draw::Text& text);
  Cost CostOf(const draw::Rect& box) const;
  // the cells [x0, x1] × [y0, y1] that `r` meets inside the region; false when none
  bool CellsOf(const draw::Rect& r, int& x0, int& y0, int& x1, int& y1) const;
  void MarkRect(const draw::Rect& r, Mark mark);
  void MarkItem(const draw::Item& item);

  draw::DrawList& list_;
  draw::Rect region_;
  float cell_;
  int nx_, ny_;
  std::vector<uint8_t> cells_;
  text::GlyphAtlas& atlas_;
  std::map<std::string, size_t>& memory_;
};

}  // namespace aeroform::dashboard
