#include "render/draw/overlap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aeroform::draw {
namespace {

bool Empty(const Rect& r) { return !(r.w > 0.0f && r.h > 0.0f); }

bool Contains(const Rect& outer, const Rect& inner) {
  return inner.x >= outer.x && inner.y >= outer.y && inner.x + inner.w <= outer.x + outer.w &&
         inner.y + inner.h <= outer.y + outer.h;
}

// Liang–Barsky: whether the segment ab meets the closed rectangle r.
bool SegmentMeets(Vec2 a, Vec2 b, const Rect& r) {
  const Vec2 d = b - a;
  float t0 = 0.0f, t1 = 1.0f;
  const float p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const float q[4] = {a.x() - r.x, r.x + r.w - a.x(), a.y() - r.y, r.y + r.h - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0f) {
      if (q[k] < 0.0f) return false;  // parallel and outside
      continue;
    }
    const float t = q[k] / p[k];
    if (p[k] < 0.0f) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t0 > t1) return false;
  }
  return true;
}

// Separating axes: the rectangle's two and the triangle's three edge normals.
bool TriangleMeets(const Vec2 (&t)[3], const Rect& r) {
  const Vec2 corners[4] = {{r.x, r.y}, {r.x + r.w, r.y}, {r.x + r.w, r.y + r.h}, {r.x, r.y + r.h}};
  auto apart = [&](Vec2 axis) {
    float lo_t = std::numeric_limits<float>::infinity(), hi_t = -lo_t, lo_r = lo_t, hi_r = -lo_t;
    for (const Vec2& p : t) lo_t = std::min(lo_t, axis.dot(p)), hi_t = std::max(hi_t, axis.dot(p));
    for (const Vec2& p : corners) lo_r = std::min(lo_r, axis.dot(p)), hi_r = std::max(hi_r, axis.dot(p));
    return hi_t < lo_r || hi_r < lo_t;
  };
  if (apart({1, 0}) || apart({0, 1})) return false;
  for (int k = 0; k < 3; ++k) {
    const Vec2 e = t[(k + 1) % 3] - t[k];
    if (apart({-e.y(), e.x()})) return false;
  }
  return true;
}

// The smallest rectangle holding what an item may paint, clip included.
Rect BoundsOf(const Item& item) {
  float x0 = std::numeric_limits<float>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  auto hold = [&](Vec2 p, float pad) {
    x0 = std::min(x0, p.x() - pad), y0 = std::min(y0, p.y() - pad);
    x1 = std::max(x1, p.x() + pad), y1 = std::max(y1, p.y() + pad);
  };
  if (const auto* f = std::get_if<Fill>(&item.shape)) {
    return Intersection(f->rect, item.clip);
  } else if (const auto* t = std::get_if<Triangles>(&item.shape)) {
    for (const Vec2& p : t->corners) hold(p, 0.0f);
  } else if (const auto* l = std::get_if<Polyline>(&item.shape)) {
    for (const Vec2& p : l->points) hold(p, 0.5f * l->width_px);
  } else if (const auto* d = std::get_if<Disc>(&item.shape)) {
    hold(d->center, d->radius_px);
  } else {
    return item.clip;  // meshes (and text, which is not asked)
  }
  return x1 < x0 ? Rect{} : Intersection({x0, y0, x1 - x0, y1 - y0}, item.clip);
}

}  // namespace

Rect Intersection(const Rect& a, const Rect& b) {
  const float x0 = std::max(a.x, b.x), y0 = std::max(a.y, b.y);
  const float x1 = std::min(a.x + a.w, b.x + b.w), y1 = std::min(a.y + a.h, b.y + b.h);
  return {x0, y0, x1 - x0, y1 - y0};
}

bool Overlaps(const Rect& a, const Rect& b) { return !Empty(Intersection(a, b)); }

Rect Grown(const Rect& r, float d) { return {r.x - d, r.y - d, r.w + 2 * d, r.h + 2 * d}; }

Rect TextBox(const Text& t, float width, float ascent, float descent) {
  float x = t.pos.x(), baseline = t.pos.y();
  if (t.halign == Align::kCenter) x -= 0.5f * width;
  if (t.halign == Align::kEnd) x -= width;
  if (t.valign == Align::kStart) baseline += ascent;
  if (t.valign == Align::kCenter) baseline += 0.5f * (ascent - descent);
  return {x, baseline - ascent, width, ascent + descent};
}

bool Touches(const Item& item, const Rect& r) {
  const Rect in = Intersection(r, item.clip);
  if (Empty(in)) return false;
  if (const auto* f = std::get_if<Fill>(&item.shape)) return Overlaps(f->rect, in);
  if (const auto* t = std::get_if<Triangles>(&item.shape)) {
    for (size_t i = 0; i + 2 < t->corners.size(); i += 3) {
      const Vec2 tri[3] = {t->corners[i], t->corners[i + 1], t->corners[i + 2]};
      if (TriangleMeets(tri, in)) return true;
    }
    return false;
  }
  if (const auto* l = std::get_if<Polyline>(&item.shape)) {
    // the line's width as a margin around the rectangle (square where a round cap would be)
    const Rect grown = Grown(in, 0.5f * l->width_px);
    const size_t n = l->points.size();
    if (n == 1) return SegmentMeets(l->points[0], l->points[0], grown);
    for (size_t i = 0; i + 1 < n; ++i) {
      if (SegmentMeets(l->points[i], l->points[i + 1], grown)) return true;
    }
    return l->closed && n > 2 && SegmentMeets(l->points[n - 1], l->points[0], grown);
  }
  if (const auto* d = std::get_if<Disc>(&item.shape)) {
    const Vec2 c = d->center;
    const float nx = std::clamp(c.x(), in.x, in.x + in.w), ny = std::clamp(c.y(), in.y, in.y + in.h);
    if (std::hypot(nx - c.x(), ny - c.y()) > d->radius_px) return false;
    // a ring's hole: the rectangle's farthest corner still inside it
    const float fx = std::max(std::abs(in.x - c.x()), std::abs(in.x + in.w - c.x()));
    const float fy = std::max(std::abs(in.y - c.y()), std::abs(in.y + in.h - c.y()));
    return std::hypot(fx, fy) >= d->inner_radius_px;
  }
  return std::holds_alternative<Mesh>(item.shape);
}

std::vector<Collision> FindCollisions(const DrawList& list, const std::function<Rect(const Text&)>& text_box,
                                      float slack_px) {
  const size_t n = list.items.size();
  std::vector<Rect> box(n);  // text: its visible box; else: the bounds of what it paints
  std::vector<size_t> texts, hiders;
  for (size_t i = 0; i < n; ++i) {
    const Item& item = list.items[i];
    if (const auto* t = std::get_if<Text>(&item.shape)) {
      box[i] = Intersection(Grown(text_box(*t), -slack_px), item.clip);
      if (!Empty(box[i]) && !t->utf8.empty()) texts.push_back(i);
    } else {
      box[i] = BoundsOf(item);
      if (std::holds_alternative<Fill>(item.shape) || item.layer == Layer::kHalo) hiders.push_back(i);
    }
  }
  // whether an item drawn strictly between a and b hides everything of `r`: a Fill, or a halo
  // when what is hidden is a path
  auto hidden = [&](size_t a, size_t b, const Rect& r, bool path) {
    for (const size_t k : hiders) {
      if (k <= a || k >= b) continue;
      const bool opaque = std::holds_alternative<Fill>(list.items[k].shape);
      if ((opaque || path) && Contains(box[k], r)) return true;
    }
    return false;
  };
  std::vector<Collision> out;
  for (const size_t i : texts) {
    const Rect& b = box[i];
    for (size_t j = 0; j < n; ++j) {
      if (j == i || !Overlaps(b, box[j])) continue;
      const Item& other = list.items[j];
      if (std::holds_alternative<Text>(other.shape)) {
        if (j > i && std::find(texts.begin(), texts.end(), j) != texts.end() &&
            !hidden(i, j, Intersection(b, box[j]), false)) {
          out.push_back({i, j});
        }
        continue;
      }
      if (std::holds_alternative<Fill>(other.shape) || other.layer == Layer::kBackdrop ||
          other.layer == Layer::kHalo || !Touches(other, b)) {
        continue;
      }
      const bool path = other.layer == Layer::kPath;
      if (j < i ? !hidden(j, i, b, path) : !hidden(i, j, b, false)) out.push_back({i, j});
    }
  }
  return out;
}

}  // namespace aeroform::draw
