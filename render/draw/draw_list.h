#pragma once
// A plain draw list: what a frame contains, in pixels, with no GL and no engine internals.
//
// 2-D coordinates are pixels with the origin at the top-left corner of the frame, y down.
// Items are drawn in order (painter's algorithm); each has a clip rectangle.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace aeroform::draw {

/// Straight (non-premultiplied) RGBA, each in [0, 1].
struct Color {
  float r = 0, g = 0, b = 0, a = 1;
  Color WithAlpha(float alpha) const { return {r, g, b, alpha}; }
  bool operator==(const Color&) const = default;
};

/// Colour from 0xRRGGBB and an alpha.
constexpr Color Hex(uint32_t rgb, float a = 1.0f) {
  return {static_cast<float>((rgb >> 16) & 0xff) / 255.0f,
          static_cast<float>((rgb >> 8) & 0xff) / 255.0f, static_cast<float>(rgb & 0xff) / 255.0f,
          a};
}

/// A rectangle in pixels: top-left corner and size.
struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
  bool operator==(const Rect&) const = default;
};

using Vec2 = Eigen::Vector2f;

/// Filled triangles (a list of 3·n corners) in one colour; use FanOf for a convex polygon.
struct Triangles {
  std::vector<Vec2> corners;
  Color color;
  bool operator==(const Triangles&) const = default;
};

/// An opaque axis-aligned rectangle (panels, backgrounds): the cheapest thing to fill.
struct Fill {
  Rect rect;
  Color color;  // alpha is ignored
  bool operator==(const Fill&) const = default;
};

/// A polyline with a width, an optional dash pattern and optionally one colour per point
/// (e.g. a fading trail).
struct Polyline {
  std::vector<Vec2> points;
  float width_px = 1.0f;
  Color color;
  std::vector<Color> point_colors;  // empty: `color` everywhere
  float dash_on_px = 0.0f;          // 0: solid
  float dash_off_px = 0.0f;
  bool closed = false;
  // solid and open: drawn as one shape, every pixel within half the width of the path blended
  // once, with round joins and ends. So a line that is dense or runs over itself draws as its path
  // does, however many points it has, and a simplified line (simplify.h) draws the same.
  bool once = false;
  bool operator==(const Polyline&) const = default;
};

/// A disc, or a ring when inner_radius_px > 0.
struct Disc {
  Vec2 center;
  float radius_px = 1.0f;
  float inner_radius_px = 0.0f;
  Color color;
  bool operator==(const Disc&) const = default;
};

/// Horizontal and vertical placement of text relative to its position.
enum class Align { kStart, kCenter, kEnd };
enum class Font { kSans, kSansBold, kMono };

/// A run of text (UTF-8) at a pixel size; `pos` is placed per the alignments, the vertical one
/// against the baseline (kStart: pos is the top of the text, kEnd: its baseline).
struct Text {
  Vec2 pos;
  std::string utf8;
  float size_px = 14.0f;
  Color color;
  Font font = Font::kSans;
  Align halign = Align::kStart;
  Align valign = Align::kStart;
  bool operator==(const Text&) const = default;
};

/// A triangle mesh in 3-D with a camera: drawn with depth testing and simple lighting.
struct Mesh {
  std::vector<Eigen::Vector3f> positions;  // world units
  std::vector<Eigen::Vector3f> normals;    // one per position
  std::vector<uint32_t> indices;           // triangles, counter-clockwise from outside
  Color color;
  Eigen::Matrix4f view_projection = Eigen::Matrix4f::Identity();  // world → clip
  bool cull_back_faces = true;
  bool operator==(const Mesh&) const = default;
};

/// What an item is to a label written over it (the label placement and draw::FindCollisions).
enum class Layer : uint8_t {
  kSolid,     // satellites, plates, arrows, markers: no text may cover them
  kPath,      // trails, paths, plotted series: text may cross them only on a halo
  kBackdrop,  // panels, grids, flow streaks, translucent fills: text may sit on them
  kHalo,      // the backing of a label: hides the paths beneath it
};

/// One thing to draw, clipped to `clip` (in pixels). Text is always solid to other text; a Fill
/// is opaque and hides whatever is beneath it.
struct Item {
  Rect clip;
  std::variant<Fill, Triangles, Polyline, Disc, Text, Mesh> shape;
  Layer layer = Layer::kSolid;
  bool operator==(const Item&) const = default;
};

/// A part of a frame that its own items decide: items [first_item, end_item), the first an
/// opaque Fill that covers `rect`, each drawn clipped to `rect`. A renderer may keep a region's
/// pixels from one frame to the next and redraw only where its items changed, such as the end of
/// a growing series (render/gl/retained.h).
struct Region {
  Rect rect;
  size_t first_item = 0, end_item = 0;
  bool operator==(const Region&) const = default;
};

/// A whole frame.
struct DrawList {
  int width_px = 1280;
  int height_px = 720;
  Color background = Hex(0x10141c);
  std::vector<Item> items;
  std::vector<Region> regions;  // in the order of their items, none overlapping another's items

  /// The whole frame as a clip rectangle.
  Rect Full() const { return {0, 0, static_cast<float>(width_px), static_cast<float>(height_px)}; }
};

/// Triangles of a convex polygon (a fan from its first corner).
Triangles FanOf(const std::vector<Vec2>& polygon, Color color);

/// A UV sphere mesh (e.g. a translucent forbidden zone in a 3-D view), outward normals.
Mesh SphereMesh(const Eigen::Vector3f& center, float radius, Color color,
                const Eigen::Matrix4f& view_projection, int segments = 24);

/// A filled axis-aligned rectangle.
Triangles RectOf(const Rect& r, Color color);

}  // namespace aeroform::draw
