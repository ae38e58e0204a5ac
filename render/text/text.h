#pragma once
// Text: DejaVu fonts rasterised by FreeType into one glyph atlas, and text measuring for layout.
#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "engine/io/assets.h"
#include "render/draw/draw_list.h"

namespace aeroform::text {

using aeroform::AssetsDir;

/// Decodes UTF-8 (invalid bytes become U+FFFD).
std::u32string DecodeUtf8(std::string_view utf8);

/// Where one glyph sits in the atlas and how it is placed on the baseline, in pixels.
struct Glyph {
  int x = 0, y = 0, w = 0, h = 0;  // atlas rectangle
  int left = 0, top = 0;           // bitmap offset from the pen position (top is up from baseline)
  int advance = 0;                 // pen advance
};

/// Size of a run of text in pixels.
struct Metrics {
  float width = 0;
  float ascent = 0;   // above the baseline
  float descent = 0;  // below the baseline (positive)
};

/// The three fonts and a single-channel atlas holding every glyph asked for so far. Not thread-safe.
class GlyphAtlas {
 public:
  /// Loads the fonts from `assets_dir`/fonts; throws std::runtime_error if one cannot be loaded.
  explicit GlyphAtlas(const std::string& assets_dir, int size_px = 1024);
  ~GlyphAtlas();
  GlyphAtlas(const GlyphAtlas&) = delete;
  GlyphAtlas& operator=(const GlyphAtlas&) = delete;

  /// The glyph of `codepoint` at an integer pixel size, rasterised on first use.
  const Glyph& Get(draw::Font font, int size_px, char32_t codepoint);
  /// Width and vertical extent of `utf8` at `size_px`.
  Metrics Measure(draw::Font font, int size_px, std::string_view utf8);

  int size_px() const { return size_; }
  const std::vector<uint8_t>& pixels() const { return pixels_; }
  /// Whether glyphs were added since the last call (then the GL texture needs an upload).
  bool TakeDirty();

 private:
  struct Faces;
  std::unique_ptr<Faces> faces_;
  int size_;
  std::vector<uint8_t> pixels_;
  std::map<std::tuple<int, int, char32_t>, Glyph> glyphs_;
  int shelf_x_ = 1, shelf_y_ = 1, shelf_h_ = 0;  // shelf packing, 1 px gutter
  bool dirty_ = true;
};

/// `utf8` if it fits in `max_width_px` at `size_px`, else its longest prefix (whole code points)
/// followed by "…" that fits; "" if not even "…" fits.
std::string Elide(GlyphAtlas& atlas, draw::Font font, int size_px, std::string_view utf8, float max_width_px);

}  // namespace aeroform::text
