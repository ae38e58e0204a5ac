#pragma once
// contact_sheet.png: a grid of evenly spaced frames of a run, each labelled with its time.
#include <cstdint>
#include <string>
#include <vector>

#include "render/image/image.h"
#include "render/text/text.h"

namespace aeroform::frames {

/// Collects thumbnails while a run renders, then lays them out.
class ContactSheet {
 public:
  /// For a run of `frame_count` frames of width×height; at most `cells` thumbnails, each 1/`shrink`.
  ContactSheet(int64_t frame_count, int width_px, int height_px, int cells = 12, int shrink = 4);

  /// Whether frame `index` is one of the sheet's.
  bool Wants(int64_t index) const;
  /// Keeps a box-filtered thumbnail of `frame` (which must be one the sheet wants).
  void Add(int64_t index, double t_s, double t_orbits, const image::Rgb8& frame);
  void Add(int64_t index, double t_s, double t_orbits, const image::Rgba8& frame) {
    Add(index, t_s, t_orbits, image::DropAlpha(frame));
  }
  /// The sheet, with each thumbnail's time beneath it.
  image::Rgb8 Compose(text::GlyphAtlas& atlas) const;

  /// Each thumbnail's label: where it is drawn (its text's box, in the sheet's pixels), its text
  /// (elided to the thumbnail's width) and its size.
  struct Label {
    draw::Rect box;
    std::string text;
    int size_px;
  };
  std::vector<Label> Labels(text::GlyphAtlas& atlas) const;
  /// A thumbnail's cell: where its pixels go.
  draw::Rect Cell(size_t k) const {
    return {static_cast<float>(kGap + static_cast<int>(k % kColumns) * (thumb_w_ + kGap)),
            static_cast<float>(kGap + static_cast<int>(k / kColumns) * (thumb_h_ + kLabelH + kGap)),
            static_cast<float>(thumb_w_), static_cast<float>(thumb_h_ + kLabelH)};
  }

  /// The frames a sheet of `cells` takes from `frame_count`: evenly spaced, first and last included.
  static std::vector<int64_t> Picks(int64_t frame_count, int cells);

 private:
  static constexpr int kColumns = 4, kLabelH = 24, kGap = 12;
  struct Thumb {
    int64_t index;
    std::string label;
    image::Rgb8 pixels;
  };
  std::vector<int64_t> picks_;
  int thumb_w_, thumb_h_, shrink_;
  std::vector<Thumb> thumbs_;
};

}  // namespace aeroform::frames
