#pragma once
// A chart page (chart.png, admissible_region.png): the theme's background and a bold title.
#include <string>

#include "render/dashboard/theme.h"
#include "render/draw/draw_list.h"

namespace aeroform::dashboard {

/// An empty page of width × height px with `title` at the top left (sizes scale with height/720).
inline draw::DrawList ChartPage(int width_px, int height_px, const std::string& title) {
  draw::DrawList list;
  list.width_px = width_px;
  list.height_px = height_px;
  const float u = static_cast<float>(height_px) / 720.0f;
  list.items.push_back({list.Full(), draw::Fill{list.Full(), theme::kBackground}});
  list.items.push_back({list.Full(), draw::Text{{16 * u, 14 * u}, title, 18 * u, theme::kText, draw::Font::kSansBold}});
  return list;
}

}  // namespace aeroform::dashboard
