#pragma once
// The renderer's tessellator: 2-D shapes of a draw list into quads of one vertex format, with the
// kinds of coverage each batch holds (render/gl/renderer.cc draws them).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "render/draw/draw_list.h"
#include "render/gl/prepaint.h"
#include "render/text/text.h"

namespace aeroform::gl::internal {

// One 2-D vertex: position, colour, shape coordinates, and the shape's parameters with its kind
// (the fragment shader's coverage rule).
struct Vertex2d {
  float x, y;
  float r, g, b, a;
  float lx, ly;
  float p0, p1, p2, kind;
};

// Whether a line is drawn once a pixel (draw::Polyline::once).
inline bool DrawnOnce(const draw::Polyline& l) { return l.once && !l.closed; }

// Turns 2-D shapes into vertices of the common format.
class Tessellator {
 public:
  Tessellator(text::GlyphAtlas& atlas, std::vector<Vertex2d>& out, std::vector<uint32_t>& indices,
              bool fringes)
      : atlas_(atlas), out_(out), indices_(indices), fringes_(fringes) {}

  /// The kinds pushed since the last call (bit k for kind k), for the fragment shader to compile.
  unsigned TakeKinds() { return std::exchange(kinds_, 0u); }
  /// Line segments that cannot touch `pixels` are left out (a region redrawn in part).
  void set_cull(const PixelRect& pixels) { cull_ = pixels; }
  /// Where the next once-line of one colour puts the triangles of its second pass (none: it takes
  /// its first pass's again). That pass may cover any pixels that hold those of the first: a pixel
  /// the first did not reach keeps alpha 1, so the blend leaves it as it is (Flush2d).
  void set_cover(std::vector<uint32_t>* cover) { cover_ = cover; }
  /// The boxes of second passes made since the last call.
  long long TakeBoxes() { return std::exchange(boxes_, 0); }

  void operator()(const draw::Triangles& t) {
    for (const draw::Vec2& p : t.corners) Push(p, t.color, {0, 0}, {0, 0, 0, 0});
    if (!fringes_) return;
    // smooth edges: a coverage ramp from inside to outside along every outer edge (edges that
    // two triangles share are inner and get none)
    const size_t n = t.corners.size() / 3;
    auto shared = [&](const draw::Vec2& a, const draw::Vec2& b, size_t self) {
      for (size_t k = 0; k < n; ++k) {
        if (k == self) continue;
        for (int e = 0; e < 3; ++e) {
          const draw::Vec2& c = t.corners[3 * k + e];
          const draw::Vec2& d = t.corners[3 * k + (e + 1) % 3];
          if ((c == b && d == a) || (c == a && d == b)) return true;
        }
      }
      return false;
    };
    for (size_t k = 0; k < n; ++k) {
      const draw::Vec2* tri = &t.corners[3 * k];
      const float area = (tri[1] - tri[0]).x() * (tri[2] - tri[0]).y() -
                         (tri[1] - tri[0]).y() * (tri[2] - tri[0]).x();
      for (int e = 0; e < 3; ++e) {
        const draw::Vec2 a = tri[e], b = tri[(e + 1) % 3];
        if (shared(a, b, k)) continue;
        const draw::Vec2 d = (b - a).normalized();
        // the outward normal depends on the winding
        const draw::Vec2 out = area > 0 ? draw::Vec2(d.y(), -d.x()) : draw::Vec2(-d.y(), d.x());
        // a pixel whose centre lies d outside the edge is clamp(0.5 − d) covered: the line rule
        // with zero half width, over the half pixel where it is not 0; pixel-aligned edges stay
        // exact
        const float param[4] = {0.0f, 0, 0, 1};
        const draw::Vec2 half = 0.5f * out;
        Quad({a, t.color, {0.0f, 0}}, {a + half, t.color, {0.5f, 0}},
             {b + half, t.color, {0.5f, 0}}, {b, t.color, {0.0f, 0}}, param);
      }
    }
  }

  void operator()(const draw::Polyline& l) {
    const size_t n = l.points.size();
    if (n < 2) return;
    if (DrawnOnce(l)) return Once(l);
    const float hw = 0.5f * l.width_px;
    const float pad = hw + 0.5f;  // room for the anti-aliased edge, which ends half a pixel out
    const float reach = hw + pad + 1.0f;  // past a segment's ends, its quad's corners lie within hw + pad
    float along = 0.0f;
    const size_t segments = l.closed ? n : n - 1;
    for (size_t i = 0; i < segments; ++i) {
      const size_t j = (i + 1) % n;
      const draw::Vec2 a = l.points[i], b = l.points[j];
      const draw::Vec2 d = b - a;
      const float len = d.norm();
      if (len <= 0.0f) continue;
      if (Outside(a, b, reach)) {
        along += len;  // the dashes further on keep their phase
        continue;
      }
      const draw::Vec2 u = d / len, nrm(-u.y(), u.x());
      // square caps of half the width close the joints between segments
      const draw::Vec2 a0 = a - u * hw, b0 = b + u * hw;
      const draw::Color ca = l.point_colors.empty() ? l.color : l.point_colors[i];
      const draw::Color cb = l.point_colors.empty() ? l.color : l.point_colors[j];
      const float s0 = along - hw, s1 = along + len + hw;
      const float param[4] = {hw, l.dash_on_px, l.dash_off_px, 1};
      Quad({a0 + nrm * pad, ca, {pad, s0}}, {a0 - nrm * pad, ca, {-pad, s0}},
           {b0 - nrm * pad, cb, {-pad, s1}}, {b0 + nrm * pad, cb, {pad, s1}}, param);
      along += len;
    }
  }

  // a once-line: each segment a quad reaching half a pixel past its round ends
  void Once(const draw::Polyline& l) {
    const float hw = 0.5f * l.width_px;
    const float pad = hw + 0.5f;
    const float reach = hw + pad + 1.0f;
    float along = 0.0f;
    CoverRun cover;
    // the boxes' colour: a line that takes them has one but for alpha
    const draw::Color rgb = l.point_colors.empty() ? l.color : l.point_colors.front();
    for (size_t i = 0; i + 1 < l.points.size(); ++i) {
      const draw::Vec2 a = l.points[i], b = l.points[i + 1];
      const draw::Vec2 d = b - a;
      const float len = d.norm(), before = along;
      if (len > 0.0f) along += len;  // (counted for the dashes further on, drawn or not)
      if (!(len > 0.0f) || Outside(a, b, reach)) continue;  // a point alone is covered by its neighbours
      const draw::Vec2 u = d / len, nrm(-u.y(), u.x());
      const draw::Vec2 a0 = a - u * pad, b0 = b + u * pad;
      const draw::Color ca = l.point_colors.empty() ? l.color : l.point_colors[i];
      const draw::Color cb = l.point_colors.empty() ? l.color : l.point_colors[i + 1];
      const float param[4] = {hw, len, before, 4};
      if (cover_ && cover.segments == 0) cover.first_index = indices_.size();
      Quad({a0 + nrm * pad, ca, {pad, -pad}}, {a0 - nrm * pad, ca, {-pad, -pad}},
           {b0 - nrm * pad, cb, {-pad, len + pad}}, {b0 + nrm * pad, cb, {pad, len + pad}}, param);
      if (cover_) {
        for (size_t k = out_.size() - 4; k < out_.size(); ++k) cover.box.extend(Eigen::Vector2f(out_[k].x, out_[k].y));
        cover.quads_px += (len + 2.0f * pad) * 2.0f * pad;
        if (++cover.segments == CoverRun::kSegments) EndCover(cover, rgb);
      }
    }
    if (cover_) EndCover(cover, rgb);
  }
  // consecutive segments of a once-line, for its second pass: their quads, or the box around
  // them where that box is the smaller (a line that chatters to and fro within a few pixels)
  struct CoverRun {
    static constexpr size_t kSegments = 64;
    size_t first_index = 0, segments = 0;
    Eigen::AlignedBox2f box;
    float quads_px = 0.0f;
  };
  void EndCover(CoverRun& run, const draw::Color& c) {
    if (run.segments == 0) return;
    // the pixels it costs are those the scissor (the cull) lets through; the box itself is left
    // to the scissor, which under multisampling lets through what it lets through of the quads
    Eigen::AlignedBox2f seen = run.box;
    if (cull_) {
      seen = seen.intersection(Eigen::AlignedBox2f(Eigen::Vector2f(cull_->x0, cull_->y0),
                                                   Eigen::Vector2f(cull_->x1, cull_->y1)));
    }
    if (!seen.isEmpty() && seen.volume() < run.quads_px) {
      const auto first = static_cast<uint32_t>(out_.size());
      const float param[4] = {0, 0, 0, 4};
      for (const auto corner : {Eigen::AlignedBox2f::BottomLeft, Eigen::AlignedBox2f::BottomRight,
                                Eigen::AlignedBox2f::TopRight, Eigen::AlignedBox2f::TopLeft}) {
        Vertex(run.box.corner(corner), c, {0, 0}, param);
      }
      for (const uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) cover_->push_back(first + i);
      ++boxes_;
    } else {
      cover_->insert(cover_->end(), indices_.begin() + static_cast<std::ptrdiff_t>(run.first_index), indices_.end());
    }
    run = CoverRun{};
  }

  void operator()(const draw::Disc& c) {
    const float e = c.radius_px + 0.5f;  // the edge's coverage ends half a pixel out
    const float param[4] = {c.radius_px, c.inner_radius_px, 0, 2};
    const draw::Vec2 o = c.center;
    Quad({o + draw::Vec2(-e, -e), c.color, {-e, -e}}, {o + draw::Vec2(e, -e), c.color, {e, -e}},
         {o + draw::Vec2(e, e), c.color, {e, e}}, {o + draw::Vec2(-e, e), c.color, {-e, e}}, param);
  }

  void operator()(const draw::Text& t) {
    const int size = std::max(1, static_cast<int>(std::lround(t.size_px)));
    const text::Metrics m = atlas_.Measure(t.font, size, t.utf8);
    float x = t.pos.x(), baseline = t.pos.y();
    if (t.halign == draw::Align::kCenter) x -= 0.5f * m.width;
    if (t.halign == draw::Align::kEnd) x -= m.width;
    if (t.valign == draw::Align::kStart) baseline += m.ascent;
    if (t.valign == draw::Align::kCenter) baseline += 0.5f * (m.ascent - m.descent);
    // whole pixels keep glyphs crisp: the atlas is sampled 1:1
    int pen = static_cast<int>(std::lround(x));
    const int base = static_cast<int>(std::lround(baseline));
    const float inv = 1.0f / static_cast<float>(atlas_.size_px());
    const float param[4] = {0, 0, 0, 3};
    for (const char32_t cp : text::DecodeUtf8(t.utf8)) {
      const text::Glyph& g = atlas_.Get(t.font, size, cp);
      if (g.w > 0 && g.h > 0) {
        const float x0 = static_cast<float>(pen + g.left), y0 = static_cast<float>(base - g.top);
        const float x1 = x0 + static_cast<float>(g.w), y1 = y0 + static_cast<float>(g.h);
        const float u0 = static_cast<float>(g.x) * inv, v0 = static_cast<float>(g.y) * inv;
        const float u1 = static_cast<float>(g.x + g.w) * inv, v1 = static_cast<float>(g.y + g.h) * inv;
        Quad({{x0, y0}, t.color, {u0, v0}}, {{x1, y0}, t.color, {u1, v0}},
             {{x1, y1}, t.color, {u1, v1}}, {{x0, y1}, t.color, {u0, v1}}, param);
      }
      pen += g.advance;
    }
  }

  void operator()(const draw::Mesh&) {}  // drawn by the 3-D pass
  void operator()(const draw::Fill&) {}  // a scissored clear

 private:
  struct Corner {
    draw::Vec2 p;
    draw::Color c;
    draw::Vec2 local;
  };
  void Push(const draw::Vec2& p, const draw::Color& c, const draw::Vec2& local, const float* param) {
    indices_.push_back(static_cast<uint32_t>(out_.size()));
    Vertex(p, c, local, param);
  }
  void Vertex(const draw::Vec2& p, const draw::Color& c, const draw::Vec2& local, const float* param) {
    kinds_ |= 1u << static_cast<unsigned>(param[3]);
    out_.push_back({p.x(), p.y(), c.r, c.g, c.b, c.a, local.x(), local.y(), param[0], param[1],
                    param[2], param[3]});
  }
  void Push(const draw::Vec2& p, const draw::Color& c, const draw::Vec2& local,
            std::initializer_list<float> param) {
    Push(p, c, local, param.begin());
  }
  // whether the box of a and b, widened by `reach`, misses the pixels drawn (never when not finite)
  bool Outside(const draw::Vec2& a, const draw::Vec2& b, float reach) const {
    if (!cull_) return false;
    const PixelRect& c = *cull_;
    return std::min(a.x(), b.x()) - reach >= static_cast<float>(c.x1) ||
           std::max(a.x(), b.x()) + reach <= static_cast<float>(c.x0) ||
           std::min(a.y(), b.y()) - reach >= static_cast<float>(c.y1) ||
           std::max(a.y(), b.y()) + reach <= static_cast<float>(c.y0);
  }
  void Quad(const Corner& a, const Corner& b, const Corner& c, const Corner& d, const float* param) {
    const auto first = static_cast<uint32_t>(out_.size());
    for (const Corner* k : {&a, &b, &c, &d}) Vertex(k->p, k->c, k->local, param);
    for (const uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices_.push_back(first + i);
  }

  text::GlyphAtlas& atlas_;
  std::vector<Vertex2d>& out_;
  std::vector<uint32_t>& indices_;
  bool fringes_;
  unsigned kinds_ = 0;
  std::optional<PixelRect> cull_;
  std::vector<uint32_t>* cover_ = nullptr;
  long long boxes_ = 0;
};

}  // namespace aeroform::gl::internal
