#include "render/frames/contact_sheet.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aeroform::frames {

std::vector<int64_t> ContactSheet::Picks(int64_t count, int cells) {
  std::vector<int64_t> picks;
  if (count <= 0) return picks;
  const int64_t n = std::min<int64_t>(count, cells);
  for (int64_t i = 0; i < n; ++i) {
    picks.push_back(n == 1 ? 0 : (i * (count - 1) + (n - 1) / 2) / (n - 1));
  }
  picks.erase(std::unique(picks.begin(), picks.end()), picks.end());
  return picks;
}

ContactSheet::ContactSheet(int64_t frame_count, int w, int h, int cells, int shrink)
    : picks_(Picks(frame_count, cells)), thumb_w_(w / shrink), thumb_h_(h / shrink), shrink_(shrink) {}

bool ContactSheet::Wants(int64_t index) const {
  return std::binary_search(picks_.begin(), picks_.end(), index);
}

void ContactSheet::Add(int64_t index, double t_s, double t_orbits, const image::Rgb8& frame) {
  Thumb t;
  t.index = index;
  char label[96];
  std::snprintf(label, sizeof label, "frame %lld   t = %.0f s (%.2f orbits)", static_cast<long long>(index),
                t_s, t_orbits);
  t.label = label;
  t.pixels = {thumb_w_, thumb_h_, std::vector<uint8_t>(static_cast<size_t>(3 * thumb_w_ * thumb_h_))};
  // box filter: each thumbnail pixel is the mean of a shrink × shrink block
  const int area = shrink_ * shrink_;
  for (int y = 0; y < thumb_h_; ++y) {
    for (int x = 0; x < thumb_w_; ++x) {
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < shrink_; ++dy) {
          const uint8_t* row = &frame.pixels[3 * static_cast<size_t>((y * shrink_ + dy) * frame.width + x * shrink_)];
          for (int dx = 0; dx < shrink_; ++dx) sum += row[3 * dx + c];
        }
        t.pixels.pixels[3 * static_cast<size_t>(y * thumb_w_ + x) + static_cast<size_t>(c)] =
            static_cast<uint8_t>((sum + area / 2) / area);
      }
    }
  }
  thumbs_.push_back(std::move(t));
}

std::vector<ContactSheet::Label> ContactSheet::Labels(text::GlyphAtlas& atlas) const {
  std::vector<Label> labels;
  for (size_t k = 0; k < thumbs_.size(); ++k) {
    const int x0 = kGap + static_cast<int>(k % kColumns) * (thumb_w_ + kGap);
    const int y0 = kGap + static_cast<int>(k / kColumns) * (thumb_h_ + kLabelH + kGap);
    // in 13 px unless that is wider than the thumbnail (small frames), then smaller down to 7 px,
    // then elided
    int size = 13;
    while (size > 7 && atlas.Measure(draw::Font::kSans, size, thumbs_[k].label).width > static_cast<float>(thumb_w_)) --size;
    Label l{{}, text::Elide(atlas, draw::Font::kSans, size, thumbs_[k].label, static_cast<float>(thumb_w_)), size};
    const text::Metrics m = atlas.Measure(draw::Font::kSans, size, l.text);
    const float baseline = static_cast<float>(y0 + thumb_h_ + 17);
    l.box = {static_cast<float>(x0), baseline - m.ascent, m.width, m.ascent + m.descent};
    labels.push_back(std::move(l));
  }
  return labels;
}

image::Rgb8 ContactSheet::Compose(text::GlyphAtlas& atlas) const {
  const int columns = kColumns, label_h = kLabelH, gap = kGap;
  const int rows = static_cast<int>((thumbs_.size() + columns - 1) / columns);
  image::Rgb8 sheet;
  sheet.width = columns * thumb_w_ + (columns + 1) * gap;
  sheet.height = std::max(1, rows) * (thumb_h_ + label_h) + (std::max(1, rows) + 1) * gap;
  sheet.pixels.assign(static_cast<size_t>(3 * sheet.width * sheet.height), 0);
  for (size_t i = 0; i < sheet.pixels.size(); i += 3) sheet.pixels[i] = 0x10, sheet.pixels[i + 1] = 0x14, sheet.pixels[i + 2] = 0x1c;
  const auto put = [&](int x, int y, const uint8_t* rgb, float alpha) {
    if (x < 0 || y < 0 || x >= sheet.width || y >= sheet.height) return;
    uint8_t* d = &sheet.pixels[3 * static_cast<size_t>(y * sheet.width + x)];
    for (int c = 0; c < 3; ++c) d[c] = static_cast<uint8_t>(std::lround(d[c] + alpha * (rgb[c] - d[c])));
  };
  const uint8_t label_rgb[3] = {0xe6, 0xe9, 0xef};
  const std::vector<Label> labels = Labels(atlas);
  for (size_t k = 0; k < thumbs_.size(); ++k) {
    const Thumb& t = thumbs_[k];
    const int x0 = gap + static_cast<int>(k % columns) * (thumb_w_ + gap);
    const int y0 = gap + static_cast<int>(k / columns) * (thumb_h_ + label_h + gap);
    for (int y = 0; y < thumb_h_; ++y) {
      for (int x = 0; x < thumb_w_; ++x) put(x0 + x, y0 + y, &t.pixels.pixels[3 * static_cast<size_t>(y * thumb_w_ + x)], 1.0f);
    }
    // the label from the glyph atlas, blended by coverage
    const Label& l = labels[k];
    const std::string& label = l.text;
    const int size = l.size_px;
    const int baseline = y0 + thumb_h_ + 17;
    int pen = x0;
    for (const char32_t cp : text::DecodeUtf8(label)) {
      const text::Glyph& g = atlas.Get(draw::Font::kSans, size, cp);
      for (int gy = 0; gy < g.h; ++gy) {
        for (int gx = 0; gx < g.w; ++gx) {
          const uint8_t cover = atlas.pixels()[static_cast<size_t>((g.y + gy) * atlas.size_px() + g.x + gx)];
          if (cover) put(pen + g.left + gx, baseline - g.top + gy, label_rgb, cover / 255.0f);
        }
      }
      pen += g.advance;
    }
  }
  return sheet;
}

}  // namespace aeroform::frames
