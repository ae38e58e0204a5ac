// The overlap geometry against cases whose answer is plain from the picture: a diagonal line just
// beside a box, a triangle whose hypotenuse alone separates it, a box in a ring's hole, and the
// painter's order deciding what hides what.
#include "render/draw/overlap.h"

#include <gtest/gtest.h>

namespace aeroform::draw {
namespace {

Item At(std::variant<Fill, Triangles, Polyline, Disc, Text, Mesh> shape, Layer layer = Layer::kSolid) {
  return {{0, 0, 200, 200}, std::move(shape), layer};
}

TEST(Overlap, ALineTouchesABoxByItsWidthAndNotBeyond) {
  const Rect box{100, 100, 20, 10};
  // the diagonal x + y = 240 passes the corner (120, 110) at (240 − 230)/√2 = 7.07 px
  EXPECT_TRUE(Touches(At(Polyline{{{240, 0}, {0, 240}}, 16.0f, Color{}}), box));  // half width 8 > 7.07
  // x + y = 250 is 14.1 px off; the width's square margin reaches the corner (126, 116): 242 < 250
  EXPECT_FALSE(Touches(At(Polyline{{{250, 0}, {0, 250}}, 12.0f, Color{}}), box));
  // through the box
  EXPECT_TRUE(Touches(At(Polyline{{{0, 0}, {200, 210}}, 1.0f, Color{}}), box));
  // a closed outline meets it only by its closing side
  Polyline outline{{{90, 90}, {130, 90}, {130, 120}}, 1.0f, Color{}};
  EXPECT_FALSE(Touches(At(outline), {100, 96, 10, 4}));
  outline.closed = true;  // the side (130, 120) → (90, 90): y = 90 + 0.75 (x − 90), 97.5 at x = 100
  EXPECT_TRUE(Touches(At(outline), {100, 96, 10, 4}));
}

TEST(Overlap, ATriangleApartOnlyAcrossItsHypotenuseDoesNotTouch) {
  // corners (0,0), (100,0), (0,100): the box at (60, 60) is inside both bounding ranges
  const Triangles t{{{0, 0}, {100, 0}, {0, 100}}, Color{}};
  EXPECT_FALSE(Touches(At(t), {60, 60, 10, 10}));
  EXPECT_TRUE(Touches(At(t), {45, 45, 10, 10}));
  // and a clip that cuts the triangle away
  EXPECT_FALSE(Touches(Item{{50, 0, 50, 50}, t}, {10, 10, 10, 10}));
}

TEST(Overlap, ARingMissesABoxInItsHole) {
  const Disc ring{{100, 100}, 50, 40, Color{}};
  EXPECT_FALSE(Touches(At(ring), {90, 90, 20, 20}));   // farthest corner 14 px from the centre
  EXPECT_TRUE(Touches(At(ring), {130, 95, 20, 10}));   // across the band 40..50 px
  EXPECT_FALSE(Touches(At(ring), {151, 95, 20, 10}));  // beyond the rim
  EXPECT_TRUE(Touches(At(Disc{{100, 100}, 50, 0, Color{}}), {90, 90, 20, 20}));
}

TEST(Overlap, TextBoxesFollowTheAlignments) {
  Text t{{100, 50}, "x"};
  t.halign = Align::kEnd;
  t.valign = Align::kEnd;  // pos is the right end of the baseline
  const Rect r = TextBox(t, 30, 10, 4);
  EXPECT_FLOAT_EQ(r.x, 70);
  EXPECT_FLOAT_EQ(r.y, 40);
  EXPECT_FLOAT_EQ(r.h, 14);
  t.halign = Align::kCenter;
  t.valign = Align::kCenter;  // the baseline 3 px below pos: (10 − 4)/2
  EXPECT_FLOAT_EQ(TextBox(t, 30, 10, 4).x, 85);
  EXPECT_FLOAT_EQ(TextBox(t, 30, 10, 4).y, 43);
}

TEST(Overlap, ThePaintersOrderDecidesWhatAHaloOrAPanelHides) {
  const auto box = [](const Text& t) { return TextBox(t, 40, 10, 4); };  // every text 40 × 14
  const Text label{{100, 100}, "label"};                                 // (100..140, 100..114)
  const Polyline path{{{90, 107}, {150, 107}}, 2.0f, Color{}};
  const Triangles body = RectOf({110, 104, 6, 6}, Color{});
  const Triangles halo = RectOf({96, 96, 48, 22}, Color{});

  DrawList list;
  list.items = {At(path, Layer::kPath), At(label)};
  ASSERT_EQ(FindCollisions(list, box).size(), 1u);  // text on a bare path
  list.items = {At(path, Layer::kPath), At(halo, Layer::kHalo), At(label)};
  EXPECT_TRUE(FindCollisions(list, box).empty());  // on a halo
  list.items = {At(body), At(halo, Layer::kHalo), At(label)};
  EXPECT_EQ(FindCollisions(list, box).size(), 1u);  // a halo does not excuse covering a body
  list.items = {At(body), At(Fill{{90, 90, 80, 40}, Color{}}), At(label)};
  EXPECT_TRUE(FindCollisions(list, box).empty());  // a panel drawn over it does
  list.items = {At(label), At(body)};
  EXPECT_EQ(FindCollisions(list, box).size(), 1u);  // drawn over the text
  list.items = {At(path, Layer::kBackdrop), At(label)};
  EXPECT_TRUE(FindCollisions(list, box).empty());  // a grid line

  Text other = label;
  other.pos = {130, 110};  // overlaps (130..140, 110..114)
  list.items = {At(label), At(other)};
  const std::vector<Collision> c = FindCollisions(list, box);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].text, 0u);
  EXPECT_EQ(c[0].other, 1u);
  other.pos = {139.5f, 100};  // touching by half a pixel: within the slack
  list.items = {At(label), At(other)};
  EXPECT_TRUE(FindCollisions(list, box).empty());
}

}  // namespace
}  // namespace aeroform::draw
