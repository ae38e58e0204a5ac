// The snapshot comparison's defaults against real frames (issue 20): every change a reviewer would
// see fails, every re-render that only rounds differently passes. The frame is the avoidance golden
// scene near its tangency at 1280×720 (zone, inset, plan markers, trail, legend, plot strip); each
// change is made in the draw list and rendered, as a code change would be.
//
// AEROFORM_MUTATION_DUMP=DIR writes every changed frame and its diff image there, to look at.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <sys/wait.h>

#include "engine/scene/scene.h"
#include "render/dashboard/dashboard.h"
#include "render/dashboard/theme.h"
#include "render/gl/context.h"
#include "render/gl/renderer.h"
#include "render/image/compare.h"

#include <unistd.h>

namespace aeroform {
namespace {

namespace fs = std::filesystem;
using draw::Vec2;

const fs::path kGolden = AEROFORM_SOURCE_DIR "/tests/render/golden";
constexpr int64_t kFrame = 400;

// Collects the snapshot of frame kFrame, feeding every frame before it to the dashboard.
struct FrameAt final : RunObserver {
  explicit FrameAt(dashboard::Dashboard& d) : dashboard(d) {}
  bool OnFrame(const Snapshot& s) override {
    dashboard.Observe(s);
    if (s.frame < kFrame) return true;
    list = dashboard.Compose(s);
    return false;
  }
  dashboard::Dashboard& dashboard;
  draw::DrawList list;
};

bool SameRgb(const draw::Color& a, const draw::Color& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

bool Inside(const draw::Rect& r, const Vec2& p) { return p.x() >= r.x && p.y() >= r.y && p.x() <= r.x + r.w && p.y() <= r.y + r.h; }

struct Mutations : ::testing::Test {
  static void SetUpTestSuite() {
    auto context_made = gl::CreateContext();
    ASSERT_TRUE(context_made.ok()) << context_made.Message();
    context = std::move(*context_made.value);
    atlas = std::make_unique<text::GlyphAtlas>(text::AssetsDir());
    const auto parsed = LoadScene((kGolden / "avoid.toml").string());
    ASSERT_TRUE(parsed.ok()) << FormatAll(parsed.diagnostics);
    const auto model = CompileScene(*parsed.value);
    ASSERT_TRUE(model.ok()) << FormatAll(model.diagnostics);
    dashboard::Dashboard dash({1280, 720}, *atlas);
    FrameAt at(dash);
    aeroform::Run(**model.value, at, /*frames=*/true);
    ASSERT_FALSE(at.list.items.empty());
    frame = std::make_unique<draw::DrawList>(std::move(at.list));
    auto renderer_made = gl::Renderer::Create(1280, 720, {true, 0}, *atlas);
    ASSERT_TRUE(renderer_made.ok()) << renderer_made.Message();
    renderer = std::move(*renderer_made.value);
    original = std::make_unique<image::Rgb8>(Render(*frame));
  }
  static void TearDownTestSuite() {
    std::string header = "want  case";
    header.resize(40, ' ');
    std::printf("\n%s  8/0.5%%  Magnum  pixelm.  cluster  default\n", header.c_str());
    for (const std::string& row : table) std::printf("%s\n", row.c_str());
    // GL objects go before their context
    original.reset(), renderer.reset(), frame.reset(), atlas.reset(), context.reset();
  }

  static image::Rgb8 Render(const draw::DrawList& list) {
    image::Rgb8 img{list.width_px, list.height_px, {}};
    renderer->Draw(list);
    renderer->ReadRgb(img.pixels);
    return img;
  }

  // Compares `changed` with the original frame under the defaults, measures the other designs
  // issue 20 names on it for the table at the end, and dumps both images on request.
  static image::Comparison Check(const std::string& name, const image::Rgb8& changed, bool should_agree) {
    const image::Comparison c = image::CompareImages(*original, changed);
    if (const char* dir = std::getenv("AEROFORM_MUTATION_DUMP")) {
      fs::create_directories(dir);
      auto write = [&](const std::string& file, const image::Rgb8& img) {
        const std::vector<uint8_t> png = image::EncodePng(img);
        std::ofstream(fs::path(dir) / file, std::ios::binary)
            .write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
      };
      write(name + ".png", changed);
      write(name + "_diff.png", image::DiffImage(*original, c));
    }
    std::printf("%-30s counted %6lld px, largest cluster %5lld px, edges %5lld px, max %3d, mean %.4f\n", name.c_str(),
                static_cast<long long>(c.counted_px), static_cast<long long>(c.largest_cluster_px),
                static_cast<long long>(c.edge_px), c.max_channel, c.mean_channel);
    std::string row = std::string(should_agree ? "pass" : "fail") + "  " + name;
    row.resize(40, ' ');
    for (const bool agree : OtherDesigns(changed)) row += agree == should_agree ? "  right " : "  WRONG ";
    row += c.agree == should_agree ? "  right" : "  WRONG";
    table.push_back(row);
    return c;
  }

  // Verdicts of the designs the defaults were chosen against (docs/snapshots.md):
  static std::vector<bool> OtherDesigns(const image::Rgb8& b) {
    const image::Rgb8& a = *original;
    // the goldens' old setting: 8 levels on 0.5 % of the pixels
    const bool old = image::CompareImages(a, b, {8, 0, 0, std::numeric_limits<int64_t>::max(), 0.005}).agree;
    // a cluster limit alone: 2 levels, no group of more than 4 touching pixels, no edge slack
    const bool cluster = image::CompareImages(a, b, {2, 0, 0, 4, 1.0}).agree;
    // Magnum's CompareImage: the per-pixel difference averaged over channels, at most 12 anywhere
    // and at most 1 on average
    double worst = 0, sum = 0;
    const size_t n = a.pixels.size() / 3;
    for (size_t i = 0; i < n; ++i) {
      double d = 0;
      for (size_t c = 0; c < 3; ++c) d += std::abs(int(a.pixels[3 * i + c]) - int(b.pixels[3 * i + c]));
      worst = std::max(worst, d / 3), sum += d / 3;
    }
    const bool magnum = worst <= 12.0 && sum / static_cast<double>(n) <= 1.0;
    // pixelmatch's rule: a differing pixel (beyond 2 levels) is ignored when it is a blend, strictly
    // between a darker and a brighter neighbour, in either image; any other difference fails
    auto blend = [](const image::Rgb8& img, int x, int y) {
      for (int c = 0; c < 3; ++c) {
        const int v = img.pixels[3 * (static_cast<size_t>(y) * img.width + x) + c];
        const auto [lo, hi] = image::BlockRange(img, x, y, c);
        if (lo < v - 2 && hi > v + 2) return true;
      }
      return false;
    };
    bool pixelmatch = true;
    for (size_t i = 0; i < n && pixelmatch; ++i) {
      int d = 0;
      for (size_t c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[3 * i + c]) - int(b.pixels[3 * i + c])));
      const int x = static_cast<int>(i % a.width), y = static_cast<int>(i / a.width);
      if (d > 2 && !blend(a, x, y) && !blend(b, x, y)) pixelmatch = false;
    }
    return {old, magnum, pixelmatch, cluster};
  }

  // The frame's draw list with `change` applied to a copy, which must have found what to change.
  static image::Rgb8 Changed(const std::function<bool(draw::DrawList&)>& change) {
    draw::DrawList list = *frame;
    EXPECT_TRUE(change(list)) << "the frame no longer has what this change needs";
    return Render(list);
  }

  static inline std::unique_ptr<gl::Context> context;
  static inline std::unique_ptr<text::GlyphAtlas> atlas;
  static inline std::unique_ptr<draw::DrawList> frame;
  static inline std::unique_ptr<gl::Renderer> renderer;
  static inline std::unique_ptr<image::Rgb8> original;
  static inline std::vector<std::string> table;  // one row per case: each design right or wrong
};


const dashboard::Layout kLayout = dashboard::LayoutOf({1280, 720});

TEST_F(Mutations, TheSameDrawListRendersTheSameBytes) {
  EXPECT_EQ(Render(*frame).pixels, original->pixels);
}

// Every other digit in place of the first digit of the Numbers panel's first number.
TEST_F(Mutations, EveryDigitReplacedInTheNumbersPanelFails) {
  for (char digit = '0'; digit <= '9'; ++digit) {
    bool replaced_itself = false;
    const image::Rgb8 changed = Changed([&](draw::DrawList& list) {
      for (draw::Item& item : list.items) {
        auto* t = std::get_if<draw::Text>(&item.shape);
        if (t == nullptr || !Inside(kLayout.numbers, t->pos)) continue;
        const size_t at = t->utf8.find_first_of("0123456789");
        if (at == std::string::npos) continue;
        replaced_itself = t->utf8[at] == digit;
        t->utf8[at] = digit;
        return true;
      }
      return false;
    });
    if (replaced_itself) continue;
    EXPECT_FALSE(Check(std::string("digit_to_") + digit, changed, false).agree) << "digit " << digit;
  }
}

// Satellite 2's marker: its octagonal body in the formation view (the largest shape in its colour).
TEST_F(Mutations, SatelliteTwoMovedByTwoPixelsFails) {
  for (const Vec2& shift : {Vec2(2, 0), Vec2(0, 2), Vec2(-2, 0), Vec2(0, -2)}) {
    const image::Rgb8 changed = Changed([&](draw::DrawList& list) {
      draw::Triangles* body = nullptr;
      auto extent = [](const draw::Triangles& t) { return (t.corners.front() - t.corners[1]).norm(); };
      for (draw::Item& item : list.items) {
        auto* t = std::get_if<draw::Triangles>(&item.shape);
        if (t == nullptr || t->corners.empty() || !SameRgb(t->color, dashboard::theme::kSat2) ||
            !Inside(kLayout.formation, t->corners.front())) {
          continue;
        }
        if (body == nullptr || extent(*t) > extent(*body)) body = t;
      }
      if (body == nullptr) return false;
      for (Vec2& p : body->corners) p += shift;
      return true;
    });
    EXPECT_FALSE(Check("sat2_moved_" + std::to_string(int(shift.x())) + "_" + std::to_string(int(shift.y())), changed, false).agree);
  }
}

// The zone's colour (red here: the frame is at the tangency, inside the zone) 24 levels greener:
// a shade a reviewer notices side by side, far from another colour. The zone is the large discs,
// its ring and its translucent fill, in the formation view and the close-up.
TEST_F(Mutations, ZoneColourChangedFails) {
  const image::Rgb8 changed = Changed([](draw::DrawList& list) {
    int recoloured = 0;
    for (draw::Item& item : list.items) {
      auto* d = std::get_if<draw::Disc>(&item.shape);
      if (d == nullptr || d->radius_px < 20.0f) continue;
      d->color.g = std::min(1.0f, d->color.g + 24.0f / 255.0f);
      ++recoloured;
    }
    return recoloured >= 2;
  });
  EXPECT_FALSE(Check("zone_colour", changed, false).agree);
}

// 20 px of the travelled trail (the polyline with a colour per point) erased halfway along it.
TEST_F(Mutations, TwentyPixelsOfTrailErasedFails) {
  const image::Rgb8 changed = Changed([](draw::DrawList& list) {
    for (size_t i = 0; i < list.items.size(); ++i) {
      auto* line = std::get_if<draw::Polyline>(&list.items[i].shape);
      if (line == nullptr || line->point_colors.empty() || line->points.size() < 8) continue;
      std::vector<float> along(line->points.size(), 0.0f);
      for (size_t k = 1; k < along.size(); ++k) along[k] = along[k - 1] + (line->points[k] - line->points[k - 1]).norm();
      const float from = 0.5f * along.back(), to = from + 20.0f;
      if (along.back() < to) continue;
      draw::Polyline before = *line, after = *line;
      before.points.clear(), before.point_colors.clear(), after.points.clear(), after.point_colors.clear();
      for (size_t k = 0; k < along.size(); ++k) {
        draw::Polyline* part = along[k] <= from ? &before : along[k] >= to ? &after : nullptr;
        if (part == nullptr) continue;
        part->points.push_back(line->points[k]);
        part->point_colors.push_back(line->point_colors[k]);
      }
      const draw::Rect clip = list.items[i].clip;
      list.items[i].shape = before;
      list.items.insert(list.items.begin() + static_cast<std::ptrdiff_t>(i) + 1, draw::Item{clip, after});
      return true;
    }
    return false;
  });
  EXPECT_FALSE(Check("trail_erased_20px", changed, false).agree);
}

// Each curve of the plot strip (a polyline of many points) moved down by one pixel, one at a time.
TEST_F(Mutations, EveryPlotCurveMovedByOnePixelFails) {
  int curves = 0;
  for (size_t which = 0; which < frame->items.size(); ++which) {
    const auto* line = std::get_if<draw::Polyline>(&frame->items[which].shape);
    // a series: drawn once a pixel, as simplified (render/draw/simplify.h), unlike grid and cursor
    if (line == nullptr || !line->once || !Inside(kLayout.plots, line->points.front())) continue;
    ++curves;
    const image::Rgb8 changed = Changed([&](draw::DrawList& list) {
      for (Vec2& p : std::get<draw::Polyline>(list.items[which].shape).points) p.y() += 1.0f;
      return true;
    });
    EXPECT_FALSE(Check("plot_curve_" + std::to_string(curves) + "_down_1px", changed, false).agree) << "curve " << curves;
  }
  EXPECT_GE(curves, 3);
}

// Each entry of the formation view's legend (its label and its swatch before it) left out.
TEST_F(Mutations, EveryLegendEntryMissingFails) {
  for (const std::string& label : std::vector<std::string>{"travelled", "free motion, 1 orbit", "planned"}) {
    const image::Rgb8 changed = Changed([&](draw::DrawList& list) {
      for (size_t i = 1; i < list.items.size(); ++i) {
        const auto* t = std::get_if<draw::Text>(&list.items[i].shape);
        if (t == nullptr || t->utf8 != label || !std::holds_alternative<draw::Polyline>(list.items[i - 1].shape)) continue;
        list.items.erase(list.items.begin() + static_cast<std::ptrdiff_t>(i) - 1, list.items.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        return true;
      }
      return false;
    });
    EXPECT_FALSE(Check("legend_without_" + label.substr(0, label.find(',')), changed, false).agree) << label;
  }
}

// ±1 level on every channel of every pixel (clamped to 0..255).
TEST_F(Mutations, OneLevelOfNoiseEverywherePasses) {
  image::Rgb8 noisy = *original;
  std::mt19937 rng(20);
  std::uniform_int_distribution<int> step(-1, 1);
  for (uint8_t& v : noisy.pixels) v = static_cast<uint8_t>(std::clamp(int(v) + step(rng), 0, 255));
  EXPECT_TRUE(Check("noise_1_level", noisy, true).agree);
}

// ±12 levels on the anti-aliased edge pixels alone. Which pixels those are comes from the
// renderer, not from the comparison: the pixels where the frame drawn with analytic coverage
// differs from the same draw list drawn with hard edges. The change stays inside the range of
// the pixel's neighbours, as a change of coverage does (a blend of two sides never leaves them).
TEST_F(Mutations, TwelveLevelsOnAntialiasedEdgePixelsPasses) {
  auto hard_made = gl::Renderer::Create(1280, 720, {false, 0}, *atlas);
  ASSERT_TRUE(hard_made.ok()) << hard_made.Message();
  const auto hard = std::move(*hard_made.value);
  hard->Draw(*frame);
  std::vector<uint8_t> aliased;
  hard->ReadRgb(aliased);
  image::Rgb8 shifted = *original;
  std::mt19937 rng(12);
  std::uniform_int_distribution<int> coin(0, 1);
  const int w = original->width, h = original->height;
  int64_t edge_pixels = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * w + x);
      if (std::equal(aliased.begin() + i, aliased.begin() + i + 3, original->pixels.begin() + i)) continue;
      ++edge_pixels;
      const int delta = coin(rng) ? 12 : -12;
      for (int c = 0; c < 3; ++c) {
        const auto [lo, hi] = image::BlockRange(*original, x, y, c);
        shifted.pixels[i + c] = static_cast<uint8_t>(std::clamp(int(original->pixels[i + c]) + delta, lo, hi));
      }
    }
  }
  EXPECT_GT(edge_pixels, 10000);  // a frame full of text, lines and discs
  EXPECT_TRUE(Check("edges_12_levels", shifted, true).agree) << edge_pixels << " edge pixels";
}

}  // namespace
}  // namespace aeroform
