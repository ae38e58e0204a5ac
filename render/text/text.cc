#include "render/text/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace aeroform::text {

std::u32string DecodeUtf8(std::string_view s) {
  std::u32string out;
  for (size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : -1;
    if (extra < 0 || (extra > 0 && i + static_cast<size_t>(extra) >= s.size())) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    char32_t cp = extra == 0 ? c : c & (0x3f >> extra);
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + static_cast<size_t>(k)]);
      ok = ok && (cc >> 6) == 2;
      cp = (cp << 6) | (cc & 0x3f);
    }
    out.push_back(ok ? cp : U'\uFFFD');
    i += ok ? static_cast<size_t>(extra) + 1 : 1;
  }
  return out;
}

struct GlyphAtlas::Faces {
  FT_Library library = nullptr;
  std::array<FT_Face, 3> faces{};  // by draw::Font

  ~Faces() {
    for (FT_Face f : faces) {
      if (f != nullptr) FT_Done_Face(f);
    }
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

GlyphAtlas::GlyphAtlas(const std::string& assets_dir, int size_px)
    : faces_(std::make_unique<Faces>()), size_(size_px),
      pixels_(static_cast<size_t>(size_px) * static_cast<size_t>(size_px), 0) {
  if (FT_Init_FreeType(&faces_->library) != 0) throw std::runtime_error("FreeType did not start");
  const char* files[3] = {"DejaVuSans.ttf", "DejaVuSans-Bold.ttf", "DejaVuSansMono.ttf"};
  for (size_t i = 0; i < 3; ++i) {
    const std::string path = assets_dir + "/fonts/" + files[i];
    if (FT_New_Face(faces_->library, path.c_str(), 0, &faces_->faces[i]) != 0) {
      throw std::runtime_error("cannot load the font '" + path + "'");
    }
  }
}

GlyphAtlas::~GlyphAtlas() = default;

bool GlyphAtlas::TakeDirty() {
  const bool d = dirty_;
  dirty_ = false;
  return d;
}

const Glyph& GlyphAtlas::Get(draw::Font font, int size_px, char32_t cp) {
  const auto key = std::make_tuple(static_cast<int>(font), size_px, cp);
  if (const auto it = glyphs_.find(key); it != glyphs_.end()) return it->second;

  FT_Face face = faces_->faces[static_cast<size_t>(font)];
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size_px));
  FT_UInt index = FT_Get_Char_Index(face, cp);
  if (index == 0) index = FT_Get_Char_Index(face, U'?');
  Glyph g;
  if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
    const FT_Bitmap& bm = face->glyph->bitmap;
    g.w = static_cast<int>(bm.width);
    g.h = static_cast<int>(bm.rows);
    g.left = face->glyph->bitmap_left;
    g.top = face->glyph->bitmap_top;
    g.advance = static_cast<int>(std::lround(static_cast<double>(face->glyph->advance.x) / 64.0));
    // shelf packing; a full atlas starts over (glyphs are re-rasterised as asked)
    if (shelf_x_ + g.w + 1 > size_) shelf_x_ = 1, shelf_y_ += shelf_h_ + 1, shelf_h_ = 0;
    if (shelf_y_ + g.h + 1 > size_) {
      glyphs_.clear();
      std::fill(pixels_.begin(), pixels_.end(), 0);
      shelf_x_ = shelf_y_ = 1;
      shelf_h_ = 0;
    }
    g.x = shelf_x_;
    g.y = shelf_y_;
    for (int row = 0; row < g.h; ++row) {
      const uint8_t* src = bm.buffer + row * bm.pitch;
      std::copy(src, src + g.w,
                pixels_.begin() + static_cast<long>((g.y + row) * size_ + g.x));
    }
    shelf_x_ += g.w + 1;
    shelf_h_ = std::max(shelf_h_, g.h);
    dirty_ = true;
  }
  return glyphs_.emplace(key, g).first->second;
}

Metrics GlyphAtlas::Measure(draw::Font font, int size_px, std::string_view utf8) {
  Metrics m;
  FT_Face face = faces_->faces[static_cast<size_t>(font)];
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(size_px));
  m.ascent = static_cast<float>(face->size->metrics.ascender) / 64.0f;
  m.descent = -static_cast<float>(face->size->metrics.descender) / 64.0f;
  int width = 0;
  for (const char32_t cp : DecodeUtf8(utf8)) width += Get(font, size_px, cp).advance;
  m.width = static_cast<float>(width);
  return m;
}

std::string Elide(GlyphAtlas& atlas, draw::Font font, int size_px, std::string_view utf8, float max_width_px) {
  const std::u32string cps = DecodeUtf8(utf8);
  std::vector<int> advance_before(cps.size() + 1, 0);  // pen position before code point i
  for (size_t i = 0; i < cps.size(); ++i) {
    advance_before[i + 1] = advance_before[i] + atlas.Get(font, size_px, cps[i]).advance;
    if (static_cast<float>(advance_before[i + 1]) > 2.0f * max_width_px + 1.0f) {
      advance_before.resize(i + 2);  // far past the width: the rest cannot fit
      break;
    }
  }
  if (advance_before.size() == cps.size() + 1 && static_cast<float>(advance_before.back()) <= max_width_px) {
    return std::string(utf8);
  }
  const int ellipsis = atlas.Get(font, size_px, U'\u2026').advance;
  size_t keep = advance_before.size() - 1;
  while (keep > 0 && static_cast<float>(advance_before[keep] + ellipsis) > max_width_px) --keep;
  if (static_cast<float>(advance_before[keep] + ellipsis) > max_width_px) return "";
  // the first `keep` code points as UTF-8 (as decoded: an invalid byte is U+FFFD, as drawn)
  std::string out;
  for (size_t n = 0; n < keep; ++n) {
    const char32_t c = cps[n];
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xc0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3f));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xe0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (c & 0x3f));
    } else {
      out += static_cast<char>(0xf0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3f));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (c & 0x3f));
    }
  }
  return out + "\u2026";
}

}  // namespace aeroform::text
