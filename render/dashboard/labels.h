#pragma once
// Labels of a view placed where they cover the fewest drawn things. Each label has candidate spots
// in order of preference and takes the cheapest: covering a satellite, plate, arrow, marker or
// other text costs most, crossing a path (trail, plan, orbit) little, a later spot a little more.
// What covers is read from the draw list itself, on a coarse grid of cells marked conservatively (a
// cell free on the grid is free in the picture). A label that crosses a path is drawn on a halo.
#include <cstdint>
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

/// What a path drawn frame after frame with points added at its end (the trail) marks, kept by the
/// caller between frames, so that LabelPlacer::MarkFrom marks only the segments it has not marked
/// (the same cells as marking the whole path again).
class PathMarks {
 public:
  /// Segments marked through these marks since construction (a test's and a benchmark's count).
  size_t segments_marked() const { return segments_marked_; }

 private:
  friend class LabelPlacer;
  std::vector<draw::Vec2> points_;  // the points whose segments are marked
  draw::Rect clip_, region_;
  float width_px_ = 0.0f, cell_px_ = 0.0f;
  uint8_t mark_ = 0;
  std::vector<uint8_t> cells_;  // what those segments mark, on the placer's grid
  size_t segments_marked_ = 0;
};

/// Places the labels of one region of one frame. `memory` (kept by the caller between frames) holds
/// each label's last spot, so that a label stays where it is while that spot stays free.
class LabelPlacer {
 public:
  LabelPlacer(draw::DrawList& list, const draw::Rect& region, float cell_px, text::GlyphAtlas& atlas,
              std::map<std::string, size_t>& memory);

  /// Marks what list.items[first, end) paint inside the region: solid things, text and opaque
  /// fills as taken, paths as crossable on a halo; backdrops not at all.
  /// The items `kept` names (an index into the list, and its marks) are marked through those marks.
  struct Kept {
    size_t item;
    PathMarks* marks;
  };
  void MarkFrom(size_t first, std::initializer_list<Kept> kept = {});
  /// Adds `text` at the best of `spots` (the text's own pos and alignment are replaced), on a halo
  /// if it crosses a path, and marks it taken. Returns the spot's index.
  size_t Place(const std::string& key, draw::Text text, const std::vector<LabelSpot>& spots, draw::Color halo);
  /// What is marked so far: a cell_px grid over the region, row by row (0 free, 1 a path, 2 taken).
  const std::vector<uint8_t>& marks() const { return cells_; }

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
  void MarkRect(const draw::Rect& r, Mark mark, std::vector<uint8_t>& cells);
  void MarkRect(const draw::Rect& r, Mark mark) { MarkRect(r, mark, cells_); }
  void MarkItem(const draw::Item& item);
  // how one line's samples mark, worked out once a line: each sample's box grows by `pad`, only
  // boxes within `reach` can meet the cells, and every box is clipped to the item's `clip`
  struct LineMarks {
    float pad;
    draw::Rect reach, clip;
    Mark mark;
  };
  LineMarks LineMarksOf(const draw::Polyline& line, const draw::Rect& clip, Mark mark) const;
  // the segment a→b, samples half a cell apart, into `cells`; with `last`, a alone (an open line's end)
  void MarkSegment(const LineMarks& how, const draw::Vec2& a, const draw::Vec2& b, bool last,
                   std::vector<uint8_t>& cells);
  // an open line through its kept marks: marks the segments they lack, then the whole line
  void MarkKept(const draw::Item& item, PathMarks& kept);

  draw::DrawList& list_;
  draw::Rect region_;
  float cell_;
  int nx_, ny_;
  std::vector<uint8_t> cells_;
  text::GlyphAtlas& atlas_;
  std::map<std::string, size_t>& memory_;
};

}  // namespace aeroform::dashboard
