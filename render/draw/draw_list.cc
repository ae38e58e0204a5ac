#include "render/draw/draw_list.h"

namespace aeroform::draw {

Triangles FanOf(const std::vector<Vec2>& polygon, Color color) {
  Triangles t;
  t.color = color;
  for (size_t i = 1; i + 1 < polygon.size(); ++i) {
    t.corners.insert(t.corners.end(), {polygon[0], polygon[i], polygon[i + 1]});
  }
  return t;
}

Triangles RectOf(const Rect& r, Color color) {
  return FanOf({{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}}, color);
}

}  // namespace aeroform::draw
