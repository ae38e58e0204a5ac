// The GL plumbing: exact pixels of an asymmetric image (catches a flipped origin), text, blending.
#include "render/gl/renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>

#include "render/draw/simplify.h"
#include "render/gl/context.h"

namespace aeroform {
namespace {

struct Gl : ::testing::Test {
  void SetUp() override {
    auto context_made = gl::CreateContext();
    ASSERT_TRUE(context_made.ok()) << context_made.Message();
    context = std::move(*context_made.value);
    atlas = std::make_unique<text::GlyphAtlas>(text::AssetsDir());
  }
  std::array<int, 3> Pixel(const std::vector<uint8_t>& rgb, int w, int x, int y) {
    const size_t i = 3 * (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  std::unique_ptr<gl::Context> context;
  std::unique_ptr<text::GlyphAtlas> atlas;
};

TEST_F(Gl, AsymmetricImageHasExactPixelsTopRowFirst) {
  // red block top-left, green block bottom-right, blue triangle in the top-right corner
  draw::DrawList list;
  list.width_px = 64;
  list.height_px = 32;
  list.background = draw::Hex(0x000000);
  list.items.push_back({list.Full(), draw::RectOf({0, 0, 16, 8}, draw::Hex(0xff0000))});
  list.items.push_back({list.Full(), draw::Fill{{48, 24, 16, 8}, draw::Hex(0x00ff00)}});
  list.items.push_back({list.Full(), draw::FanOf({{40, 0}, {64, 0}, {64, 12}}, draw::Hex(0x0000ff))});
  for (const bool analytic : {false, true}) {
    auto r_made = gl::Renderer::Create(64, 32, {analytic, 0}, *atlas);
    ASSERT_TRUE(r_made.ok()) << r_made.Message();
    auto r = std::move(*r_made.value);
    r->Draw(list);
    std::vector<uint8_t> rgb;
    r->ReadRgb(rgb);
    ASSERT_EQ(rgb.size(), 64u * 32u * 3u);
    EXPECT_EQ(Pixel(rgb, 64, 2, 2), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(Pixel(rgb, 64, 15, 7), (std::array<int, 3>{255, 0, 0}));
    EXPECT_EQ(Pixel(rgb, 64, 16, 2), (std::array<int, 3>{0, 0, 0}));
    EXPECT_EQ(Pixel(rgb, 64, 60, 30), (std::array<int, 3>{0, 255, 0}));
    EXPECT_EQ(Pixel(rgb, 64, 2, 30), (std::array<int, 3>{0, 0, 0}));
    EXPECT_EQ(Pixel(rgb, 64, 62, 1), (std::array<int, 3>{0, 0, 255}));
    EXPECT_EQ(Pixel(rgb, 64, 42, 10), (std::array<int, 3>{0, 0, 0}));
  }
}

TEST_F(Gl, TranslucentShapesBlendOverTheBackground) {
  draw::DrawList list;
  list.width_px = 32;
  list.height_px = 32;
  list.background = draw::Hex(0x000000);
  list.items.push_back({list.Full(), draw::Disc{{16, 16}, 10, 0, draw::Hex(0xffffff, 0.5f)}});
  auto r_made = gl::Renderer::Create(32, 32, {true, 0}, *atlas);
  ASSERT_TRUE(r_made.ok()) << r_made.Message();
  auto r = std::move(*r_made.value);
  r->Draw(list);
  std::vector<uint8_t> rgb;
  r->ReadRgb(rgb);
  const auto centre = Pixel(rgb, 32, 16, 16);
  EXPECT_NEAR(centre[0], 128, 1);  // half of white over black
  EXPECT_EQ(Pixel(rgb, 32, 1, 1), (std::array<int, 3>{0, 0, 0}));
  // pixel (22, 23) has its centre 9.92 px from the centre: 58 % covered, between background and disc
  const auto rim = Pixel(rgb, 32, 22, 23);
  EXPECT_GT(rim[0], 0);
  EXPECT_LT(rim[0], 128);
}

TEST_F(Gl, TextIsDrawnWhereMeasured) {
  draw::DrawList list;
  list.width_px = 200;
  list.height_px = 40;
  list.background = draw::Hex(0x000000);
  list.items.push_back({list.Full(), draw::Text{{10, 10}, "aeroform 12", 16, draw::Hex(0xffffff)}});
  auto r_made = gl::Renderer::Create(200, 40, {true, 0}, *atlas);
  ASSERT_TRUE(r_made.ok()) << r_made.Message();
  auto r = std::move(*r_made.value);
  r->Draw(list);
  std::vector<uint8_t> rgb;
  r->ReadRgb(rgb);
  const float width = atlas->Measure(draw::Font::kSans, 16, "aeroform 12").width;
  int lit_min_x = 1000, lit_max_x = -1, lit_min_y = 1000, lit_max_y = -1;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 200; ++x) {
      if (Pixel(rgb, 200, x, y)[0] > 64) {
        lit_min_x = std::min(lit_min_x, x), lit_max_x = std::max(lit_max_x, x);
        lit_min_y = std::min(lit_min_y, y), lit_max_y = std::max(lit_max_y, y);
      }
    }
  }
  EXPECT_GE(lit_min_x, 10);
  EXPECT_LE(lit_max_x, 10 + static_cast<int>(width));
  EXPECT_GT(lit_max_x, 10 + static_cast<int>(0.8f * width));
  EXPECT_GE(lit_min_y, 10);               // the text's top is at y = 10
  EXPECT_GE(lit_max_y - lit_min_y, 10);   // glyphs at least 12 px tall for 16 px text
}

TEST_F(Gl, MeshesAreDepthTestedAndBackFacesCulled) {
  // clip coordinates straight through (identity camera): x right, y up, as GL has them
  draw::DrawList list;
  list.width_px = 40;
  list.height_px = 40;
  list.background = draw::Hex(0x000000);
  draw::Mesh front;
  front.positions = {{-1, -1, 0.5f}, {1, -1, 0.5f}, {-1, 1, 0.5f}};  // counter-clockwise: faces us
  front.normals.assign(3, Eigen::Vector3f(0, 0, 1));
  front.indices = {0, 1, 2};
  front.color = draw::Hex(0xff0000);
  draw::Mesh back = front;
  back.indices = {0, 2, 1};  // clockwise: culled
  back.color = draw::Hex(0x00ff00);
  back.positions = {{-1, -1, 0.0f}, {1, -1, 0.0f}, {-1, 1, 0.0f}};  // nearer, but facing away
  list.items.push_back({list.Full(), front});
  list.items.push_back({list.Full(), back});
  auto r_made = gl::Renderer::Create(40, 40, {true, 0}, *atlas);
  ASSERT_TRUE(r_made.ok()) << r_made.Message();
  auto r = std::move(*r_made.value);
  r->Draw(list);
  std::vector<uint8_t> rgb;
  r->ReadRgb(rgb);
  // the lower-left half (clip y up is image y down) is lit red; the culled triangle left no green
  const auto lower_left = Pixel(rgb, 40, 5, 34);
  EXPECT_GT(lower_left[0], 100);
  EXPECT_EQ(lower_left[1], 0);
  EXPECT_EQ(Pixel(rgb, 40, 35, 5), (std::array<int, 3>{0, 0, 0}));
  // a translucent sphere shows the background through it
  draw::DrawList sphere;
  sphere.width_px = sphere.height_px = 40;
  sphere.background = draw::Hex(0x0000ff);
  sphere.items.push_back({sphere.Full(), draw::SphereMesh({0, 0, 0}, 0.5f, draw::Hex(0xffffff, 0.5f),
                                                          Eigen::Matrix4f::Identity())});
  r->Draw(sphere);
  r->ReadRgb(rgb);
  const auto centre = Pixel(rgb, 40, 20, 20);
  EXPECT_GT(centre[0], 40);
  EXPECT_GT(centre[2], 100);
  EXPECT_EQ(Pixel(rgb, 40, 2, 2), (std::array<int, 3>{0, 0, 255}));
}

TEST_F(Gl, DashedLinesLeaveGaps) {
  draw::DrawList list;
  list.width_px = 100;
  list.height_px = 10;
  list.background = draw::Hex(0x000000);
  draw::Polyline dashed{{{0, 5}, {100, 5}}, 3.0f, draw::Hex(0xffffff)};
  dashed.dash_on_px = 10;
  dashed.dash_off_px = 10;
  list.items.push_back({list.Full(), dashed});
  auto r_made = gl::Renderer::Create(100, 10, {false, 0}, *atlas);
  ASSERT_TRUE(r_made.ok()) << r_made.Message();
  auto r = std::move(*r_made.value);
  r->Draw(list);
  std::vector<uint8_t> rgb;
  r->ReadRgb(rgb);
  // the dash pattern starts at the square cap, half a width before the first point
  int lit = 0;
  for (int x = 0; x < 100; ++x) lit += Pixel(rgb, 100, x, 5)[0] > 128;
  EXPECT_NEAR(lit, 50, 3);
  EXPECT_EQ(Pixel(rgb, 100, 5, 5)[0], 255);   // in the first dash
  EXPECT_EQ(Pixel(rgb, 100, 12, 5)[0], 0);    // in the first gap
}

// A small dashboard: a header and panels with edges on fractions of a pixel, their content clipped
// to them, a legend box of another colour, text, a disc, a translucent line across a gap.
draw::DrawList Panels() {
  draw::DrawList list;
  list.width_px = 160;
  list.height_px = 90;
  const draw::Color panel = draw::Hex(0x161b26);
  const draw::Rect header{0, 0, 160, 12}, left{4, 16, 75.3f, 70}, right{82.6f, 16, 73.4f, 70};
  list.items.push_back({list.Full(), draw::Fill{header, panel}});
  list.items.push_back({list.Full(), draw::Text{{3, 2}, "aeroform", 9, draw::Hex(0xe0e0e0)}});
  list.items.push_back({list.Full(), draw::Fill{left, panel}});
  list.items.push_back({left, draw::Polyline{{{0, 90}, {40, 20}, {100, 60}}, 2.0f, draw::Hex(0x40a0ff)}});
  list.items.push_back({left, draw::Disc{{40, 50}, 6, 0, draw::Hex(0xff8040, 0.7f)}});
  list.items.push_back({list.Full(), draw::Fill{right, panel}});
  list.items.push_back({right, draw::FanOf({{90, 80}, {150, 20}, {150, 80}}, draw::Hex(0x30ff60, 0.5f))});
  list.items.push_back({list.Full(), draw::Fill{{120.5f, 60.5f, 30, 20}, draw::Hex(0x303848)}});  // a legend box
  list.items.push_back({list.Full(), draw::Polyline{{{0, 14}, {160, 14}}, 3.0f, draw::Hex(0xffffff, 0.4f)}});
  return list;
}

// A line drawn once a pixel blends each pixel once, however often it passes: a translucent line
// that runs over itself three times draws the bytes of one pass, where a line drawn segment by
// segment piles its blends up. A second such line over it blends over it as a line of its own.
TEST_F(Gl, ALineDrawnOnceAPixelBlendsEachPixelOnce) {
  const draw::Color bg = draw::Hex(0x202838), ink = draw::Hex(0xffffff, 0.5f);
  std::vector<draw::Vec2> path;
  for (int i = 0; i <= 400; ++i) {
    const float t = 0.01f * static_cast<float>(i);
    path.emplace_back(20.3f + 30 * t, 30.2f + 12 * std::sin(2 * t));
  }
  std::vector<draw::Vec2> thrice = path;
  thrice.insert(thrice.end(), path.rbegin(), path.rend());
  thrice.insert(thrice.end(), path.begin(), path.end());
  auto frame = [&](const std::vector<draw::Vec2>& points, bool once, bool crossed) {
    draw::DrawList list;
    list.width_px = 160, list.height_px = 64, list.background = bg;
    draw::Polyline line{points, 3.0f, ink};
    line.once = once;
    list.items.push_back({list.Full(), line});
    if (crossed) {
      draw::Polyline across{{{80, 2}, {81, 30}, {80, 60}}, 4.0f, draw::Hex(0xff8000, 0.5f)};
      across.once = true;
      list.items.push_back({list.Full(), across});
    }
    return list;
  };
  for (const bool analytic : {false, true}) {
    auto r_made = gl::Renderer::Create(160, 64, {analytic, 0}, *atlas);
    ASSERT_TRUE(r_made.ok()) << r_made.Message();
    auto r = std::move(*r_made.value);
    auto draw_ = [&](const draw::DrawList& list) {
      r->Draw(list);
      std::vector<uint8_t> rgb;
      r->ReadRgb(rgb);
      return rgb;
    };
    const std::vector<uint8_t> once = draw_(frame(path, true, false));
    EXPECT_TRUE(draw_(frame(thrice, true, false)) == once) << (analytic ? "analytic" : "aliased");
    EXPECT_FALSE(draw_(frame(thrice, false, false)) == draw_(frame(path, false, false)));  // piled up
    // on the path, away from its ends: the background half covered by white, once
    const int x = 50, y = static_cast<int>(std::lround(30.2f + 12 * std::sin(2.0f)));
    const std::array<int, 3> on = Pixel(once, 160, x, y);
    const std::array<int, 3> want = {static_cast<int>(std::lround(255 * (0.5f * bg.r + 0.5f))),
                                     static_cast<int>(std::lround(255 * (0.5f * bg.g + 0.5f))),
                                     static_cast<int>(std::lround(255 * (0.5f * bg.b + 0.5f)))};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(on[c], want[c], 1) << c;
    // where the orange line crosses the white one, it blends over what the white one left
    const std::vector<uint8_t> crossed = draw_(frame(thrice, true, true));
    const float y80 = 30.2f + 12 * std::sin(2 * 0.6f);
    const std::array<int, 3> under = Pixel(once, 160, 80, static_cast<int>(std::lround(y80)));
    const std::array<int, 3> both = Pixel(crossed, 160, 80, static_cast<int>(std::lround(y80)));
    const float orange[3] = {1.0f, 128.0f / 255.0f, 0.0f};
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(both[c], 0.5f * static_cast<float>(under[c]) + 0.5f * 255 * orange[c], 1.5f) << c;
  }
}

// A once-line of one colour takes its colour from boxes around runs of its segments where they are
// smaller than the segments' quads: the same pixels as from the quads, for lines that chatter (solid,
// dashed, fading in alpha, across a clip's edge), under a line of several colours that takes no boxes,
// aliased, analytic and multisampled, and in a region redrawn in part.
TEST_F(Gl, ALinesColourFromBoxesAroundItsSegmentsIsTheColourFromTheirQuads) {
  auto chatter = [](float y0, float amplitude, float phase) {
    std::vector<draw::Vec2> points;
    for (int i = 0; i <= 3000; ++i) {
      const float t = static_cast<float>(i);
      const float x = 4.3f + 0.05f * t;
      points.emplace_back(x, y0 + amplitude * std::sin(2.3f * t + phase) + 4.0f * std::sin(0.01f * t));
    }
    return points;
  };
  draw::DrawList list;
  list.width_px = 160, list.height_px = 96, list.background = draw::Hex(0x202838);
  draw::Polyline solid{chatter(20.2f, 9.0f, 0.0f), 1.8f, draw::Hex(0xffffff, 0.6f)};
  draw::Polyline dashed{chatter(46.7f, 6.0f, 1.0f), 1.8f, draw::Hex(0xf0d040, 0.8f)};
  dashed.dash_on_px = 5, dashed.dash_off_px = 3;
  draw::Polyline fading{chatter(70.1f, 12.0f, 2.0f), 2.5f, draw::Hex(0x80c0ff)};
  draw::Polyline rainbow{chatter(58.0f, 20.0f, 0.5f), 1.5f, draw::Hex(0xffffff)};
  for (size_t i = 0; i < fading.points.size(); ++i) {
    const float age = static_cast<float>(i) / static_cast<float>(fading.points.size());
    fading.point_colors.push_back(draw::Hex(0x80c0ff, 0.12f + 0.8f * age));
    rainbow.point_colors.push_back(draw::Hex(i % 2 ? 0xff4040 : 0x40ff40, 0.5f));
  }
  const draw::Rect clip{10.5f, 5.0f, 130.0f, 80.0f};  // the lines run past its edges
  for (draw::Polyline* line : {&solid, &dashed, &fading, &rainbow}) {
    line->once = true;
    list.items.push_back({line == &solid ? list.Full() : clip, *line});
  }
  list.regions.push_back({{0, 0, 160, 96}, 0, list.items.size()});
  draw::DrawList moved = list;  // a kept region whose last points moved: redrawn in part
  std::get<draw::Polyline>(moved.items[0].shape).points.back() += draw::Vec2(0, 3);
  for (const gl::Antialiasing aa : {gl::Antialiasing{false, 0}, gl::Antialiasing{true, 0}, gl::Antialiasing{true, 4}}) {
    const std::string name = aa.msaa_samples ? "msaa" : aa.analytic ? "analytic" : "aliased";
    auto r_made = gl::Renderer::Create(160, 96, aa, *atlas);
    ASSERT_TRUE(r_made.ok()) << r_made.Message();
    auto r = std::move(*r_made.value);
    std::vector<std::vector<uint8_t>> frames[2];
    for (const bool boxes : {false, true}) {
      r->set_cover_rects(boxes);
      for (const draw::DrawList* l : {&list, &moved}) {
        r->Draw(*l);
        if (boxes) {
          EXPECT_GT(r->cover_rects_drawn(), 10) << name;
        } else {
          EXPECT_EQ(r->cover_rects_drawn(), 0) << name;
        }
        frames[boxes].emplace_back();
        r->ReadRgb(frames[boxes].back());
      }
    }
    EXPECT_TRUE(frames[0][0] == frames[1][0]) << name;
    EXPECT_TRUE(frames[0][1] == frames[1][1]) << name << ", redrawn in part";
    EXPECT_FALSE(frames[1][0] == frames[1][1]) << name;  // (the moved point shows)
  }
}

TEST_F(Gl, PanelsPaintedByTheClearGiveTheSamePixels) {
  draw::DrawList list = Panels();
  for (const bool analytic : {false, true}) {
    auto r_made = gl::Renderer::Create(160, 90, {analytic, 0}, *atlas);
    ASSERT_TRUE(r_made.ok()) << r_made.Message();
    auto r = std::move(*r_made.value);
    std::vector<uint8_t> plain, painted;
    r->set_prepaint(false);
    r->Draw(list);
    EXPECT_FALSE(r->prepainted());
    r->ReadRgb(plain);
    r->set_prepaint(true);
    r->Draw(list);
    EXPECT_TRUE(r->prepainted());
    r->ReadRgb(painted);
    EXPECT_TRUE(plain == painted) << (analytic ? "analytic" : "aliased");
    EXPECT_EQ(Pixel(painted, 160, 1, 50), Pixel(plain, 160, 1, 50));
    EXPECT_EQ(Pixel(painted, 160, 1, 50), (std::array<int, 3>{0x10, 0x14, 0x1c}));  // a gap: the background
  }
  // a line drawn before the panel under it: painting the panel first would hide the line
  list.items.insert(list.items.begin() + 2, {list.Full(), draw::Polyline{{{10, 30}, {60, 30}}, 2.0f, draw::Hex(0xff0000)}});
  auto r_made = gl::Renderer::Create(160, 90, {true, 0}, *atlas);
  ASSERT_TRUE(r_made.ok()) << r_made.Message();
  auto r = std::move(*r_made.value);
  r->Draw(list);
  EXPECT_FALSE(r->prepainted());
  std::vector<uint8_t> rgb;
  r->ReadRgb(rgb);
  EXPECT_EQ(Pixel(rgb, 160, 30, 30), (std::array<int, 3>{0x16, 0x1b, 0x26}));  // the panel covers the line
}

// A batch is drawn by a fragment shader compiled for the kinds it holds: the same pixels as the
// shader of every kind, for a batch of every kind and for the same items each in a batch of its
// own (a clip of another value over the same pixels splits them).
TEST_F(Gl, ABatchesShaderForItsKindsDrawsAsTheShaderOfEveryKind) {
  draw::DrawList mixed = Panels();
  draw::Polyline dashed{{{5, 40}, {70, 55}, {150, 30}}, 2.5f, draw::Hex(0xf0d040, 0.8f)};
  dashed.dash_on_px = 6;
  dashed.dash_off_px = 3;
  mixed.items.push_back({mixed.Full(), dashed});
  mixed.items.push_back({mixed.Full(), draw::Disc{{120, 45}, 9, 4, draw::Hex(0x80ffff, 0.6f)}});
  mixed.items.push_back({mixed.Full(), draw::Text{{90, 60}, "Δv 12", 11, draw::Hex(0xffffff)}});
  mixed.items.push_back({mixed.Full(), draw::FanOf({{20, 70}, {60, 62}, {45, 88}}, draw::Hex(0xff60a0, 0.7f))});
  draw::DrawList alone = mixed;
  const draw::Rect full = mixed.Full(), wider{0, 0, full.w + 1, full.h + 1};
  for (size_t i = 0; i < alone.items.size(); i += 2) {
    draw::Rect& clip = alone.items[i].clip;
    if (clip.x == full.x && clip.y == full.y && clip.w == full.w && clip.h == full.h) clip = wider;
  }
  for (const bool analytic : {false, true}) {
    auto r_made = gl::Renderer::Create(160, 90, {analytic, 0}, *atlas);
    ASSERT_TRUE(r_made.ok()) << r_made.Message();
    auto r = std::move(*r_made.value);
    for (const draw::DrawList* list : {&mixed, &alone}) {
      std::vector<uint8_t> every, own;
      r->set_shader_per_batch(false);
      r->Draw(*list);
      r->ReadRgb(every);
      r->set_shader_per_batch(true);
      r->Draw(*list);
      r->ReadRgb(own);
      EXPECT_TRUE(every == own) << (analytic ? "analytic, " : "aliased, ") << (list == &mixed ? "together" : "apart");
    }
  }
}

// A plot after `n` samples, as a region: a growing solid line that chatters (its segments overlap
// and blend), a growing dashed translucent one, a moving cursor and marker, a readout that changes
// now and then. Before it, a backdrop and a line across its edge that its fill covers; after it, a
// translucent label over it.
draw::DrawList Plot(int n, const draw::Rect& area = {20.5f, 10.3f, 150.4f, 90}) {
  draw::DrawList list;
  list.width_px = 200;
  list.height_px = 120;
  list.items.push_back({list.Full(), draw::Fill{{0, 0, 200, 120}, draw::Hex(0x202838)}});
  list.items.push_back({list.Full(), draw::Polyline{{{0, 50}, {200, 60}}, 3.0f, draw::Hex(0xffffff, 0.5f)}});
  const size_t first = list.items.size();
  list.items.push_back({list.Full(), draw::Fill{area, draw::Hex(0x161b26)}});
  const draw::Rect plot{area.x + 8, area.y + 12, area.w - 16, area.h - 24};
  for (int k = 0; k <= 4; ++k) {
    const float y = plot.y + plot.h * static_cast<float>(k) / 4;
    list.items.push_back({plot, draw::Polyline{{{plot.x, y}, {plot.x + plot.w, y}}, 1.0f, draw::Hex(0x2a3142)}});
  }
  draw::Polyline chatter{{}, 1.8f, draw::Hex(0xffb040)};
  draw::Polyline dashed{{}, 1.5f, draw::Hex(0x60c0ff, 0.7f)};
  dashed.dash_on_px = 5;
  dashed.dash_off_px = 3;
  for (int i = 0; i < n; ++i) {
    const float wave = std::sin(0.05f * static_cast<float>(i));
    chatter.points.emplace_back(plot.x + 0.37f * static_cast<float>(i),
                                plot.y + plot.h * (0.5f + 0.4f * (i % 3 == 0 ? -wave : wave)));
    dashed.points.emplace_back(plot.x + 0.45f * static_cast<float>(i),
                               plot.y + plot.h * (0.5f + 0.3f * std::cos(0.03f * static_cast<float>(i))));
  }
  // a fading trail drawn once a pixel, simplified as the dashboard does: its last point moves on
  draw::Polyline trail{{}, 2.5f, draw::Hex(0x40ff80)};
  for (int i = 0; i < n; ++i) {
    const float t = 0.02f * static_cast<float>(i);
    trail.points.emplace_back(plot.x + 0.5f * plot.w + 0.4f * plot.w * std::sin(t) * std::cos(0.3f * t),
                              plot.y + 0.5f * plot.h + 0.4f * plot.h * std::cos(t));
    trail.point_colors.push_back(draw::Hex(0x40ff80, 0.2f + 0.7f * std::min(1.0f, 0.004f * static_cast<float>(i))));
  }
  list.items.push_back({plot, chatter, draw::Layer::kPath});
  list.items.push_back({plot, dashed, draw::Layer::kPath});
  list.items.push_back({plot, draw::Simplified(trail, draw::kSimplifyTolerancePx), draw::Layer::kPath});
  // the cursor and the marker away from the lines' ends, which only the lines' growth redraws
  const float now = plot.x + 0.37f * static_cast<float>(n / 2);
  const draw::Polyline cursor{{{now, plot.y}, {now, plot.y + plot.h}}, 1.0f, draw::Hex(0xffffff, 0.6f)};
  list.items.push_back({plot, cursor});
  if (n > 0) list.items.push_back({plot, draw::Disc{dashed.points[n / 2], 3, 0, draw::Hex(0xffb040)}});
  const draw::Text readout{{area.x + 4, area.y + 2}, "n " + std::to_string(n / 25), 9, draw::Hex(0xe0e0e0)};
  list.items.push_back({list.Full(), readout});
  list.regions.push_back({area, first, list.items.size()});
  list.items.push_back({list.Full(), draw::Text{{60, 70}, "label", 12, draw::Hex(0xffffff, 0.8f)}});
  return list;
}

// A region kept from frame to frame draws the same bytes as a whole redraw, frame after frame:
// while its lines grow or a point of theirs moves or they shrink (redrawn in part, from the point
// on), and when the region moves and when its items change in number (redrawn whole).
TEST_F(Gl, ARegionKeptBetweenFramesDrawsAsAWholeRedraw) {
  std::vector<draw::DrawList> frames;
  for (int n = 0; n <= 300; n += 7) frames.push_back(Plot(n));
  const size_t grown = frames.size();  // frames 1 to here only grow
  frames.push_back(Plot(300));
  std::get<draw::Polyline>(frames.back().items[8].shape).points[150].y() += 3;  // a point moved
  frames.push_back(Plot(200));                                                // shorter
  frames.push_back(Plot(210, {24, 10, 150, 90}));                             // moved
  frames.push_back(Plot(220, {24, 10, 150, 90}));
  frames.push_back(Plot(230, {24, 10, 150, 90}));
  draw::DrawList& more = frames.back();                                       // one item more
  more.items.insert(more.items.begin() + static_cast<std::ptrdiff_t>(more.regions[0].end_item),
                    {more.Full(), draw::Disc{{100, 60}, 4, 0, draw::Hex(0x80ff80, 0.5f)}});
  ++more.regions[0].end_item;
  frames.push_back(Plot(240, {24, 10, 150, 90}));                             // one fewer again
  frames.push_back(Plot(250, {24, 10, 150, 90}));
  // the first frame, the second (its marker appears), the move and the changes in number
  const std::set<size_t> redrawn_whole = {0, 1, grown + 2, grown + 4, grown + 5};
  for (const bool analytic : {false, true}) {
    // an atlas each: a renderer uploads the glyphs an atlas gained since it last looked
    text::GlyphAtlas own_atlas(text::AssetsDir());
    auto kept_made = gl::Renderer::Create(200, 120, {analytic, 0}, *atlas);
    auto whole_made = gl::Renderer::Create(200, 120, {analytic, 0}, own_atlas);
    ASSERT_TRUE(kept_made.ok() && whole_made.ok()) << kept_made.Message() << whole_made.Message();
    auto kept = std::move(*kept_made.value);
    auto whole = std::move(*whole_made.value);
    whole->set_retained(false);
    long long grown_drawn = 0, grown_px = 0;
    for (size_t f = 0; f < frames.size(); ++f) {
      std::vector<uint8_t> a, b;
      kept->Draw(frames[f]);
      kept->ReadRgb(a);
      whole->Draw(frames[f]);
      whole->ReadRgb(b);
      ASSERT_TRUE(a == b) << (analytic ? "analytic" : "aliased") << ", frame " << f;
      const auto [drawn, px] = kept->region_pixels_drawn();
      if (redrawn_whole.contains(f)) {
        EXPECT_EQ(drawn, px) << "frame " << f;
      } else {
        EXPECT_LT(drawn, px) << "frame " << f;
      }
      if (f > 1 && f < grown) grown_drawn += drawn, grown_px += px;
      EXPECT_EQ(whole->region_pixels_drawn().first, whole->region_pixels_drawn().second);
    }
    // the growing frames redraw a few columns of the region, not the whole of it
    EXPECT_LT(grown_drawn, grown_px / 5);
  }
}

// Each compiled back end gives a context of its own name that draws: a red clear reads back red.
TEST(GlContext, EveryCompiledBackEndGivesAWorkingContext) {
  const auto backends = gl::CompiledBackends();
  ASSERT_FALSE(backends.empty());
  const auto atlas = std::make_unique<text::GlyphAtlas>(text::AssetsDir());
  for (const gl::Backend b : backends) {
    SCOPED_TRACE(std::string(gl::BackendName(b)));
    auto context_made = gl::CreateContext(gl::BackendName(b));
    ASSERT_TRUE(context_made.ok()) << context_made.Message();
    auto context = std::move(*context_made.value);
    EXPECT_EQ(context->backend(), b);
    EXPECT_NE(context->Describe().find("Core Profile"), std::string::npos) << context->Describe();
    draw::DrawList list;
    list.width_px = 8;
    list.height_px = 8;
    list.background = draw::Hex(0xff0000);
    auto r_made = gl::Renderer::Create(8, 8, {true, 0}, *atlas);
    ASSERT_TRUE(r_made.ok()) << r_made.Message();
    auto r = std::move(*r_made.value);
    r->Draw(list);
    std::vector<uint8_t> rgb;
    r->ReadRgb(rgb);
    EXPECT_EQ(rgb[0], 255);
    EXPECT_EQ(rgb[1], 0);
  }
}

TEST(GlContext, AnUnknownRequestIsRefusedWithTheNames) {
  const auto made = gl::CreateContext("vulkan");
  EXPECT_FALSE(made.ok());
  EXPECT_EQ(made.Message(), "AEROFORM_GL must be one of auto, egl, egl-device, osmesa; got 'vulkan'");
}

// A request that cannot be met lists each back end tried and why it failed.
TEST(GlContext, AFailedRequestSaysWhatWasTriedAndWhy) {
  const auto backends = gl::CompiledBackends();
  if (std::find(backends.begin(), backends.end(), gl::Backend::kEglDevice) == backends.end()) {
    const auto made = gl::CreateContext("egl-device");
    EXPECT_FALSE(made.ok());
    EXPECT_NE(made.Message().find("egl-device: not compiled into this build"), std::string::npos) << made.Message();
    return;
  }
  setenv("AEROFORM_EGL_DEVICE", "99", 1);
  const auto made = gl::CreateContext("egl-device");
  EXPECT_FALSE(made.ok());
  const std::string error = made.Message();
  unsetenv("AEROFORM_EGL_DEVICE");
  EXPECT_EQ(error.rfind("no OpenGL context (AEROFORM_GL=egl-device; compiled in: ", 0), 0u) << error;
  EXPECT_NE(error.find("\n  egl-device: AEROFORM_EGL_DEVICE must be a device index from 0 to "), std::string::npos)
      << error;
}

}  // namespace
}  // namespace aeroform
