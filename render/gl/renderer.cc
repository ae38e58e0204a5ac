#include "render/gl/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <variant>

#include <Eigen/Geometry>

#include "render/gl/gl.h"
#include "render/gl/prepaint.h"
#include "render/gl/retained.h"

namespace aeroform::gl {
namespace {

// 2-D: one vertex format for every shape; `kind` picks the coverage rule in the fragment shader.
constexpr const char* kVertex2d = R"(#version 330 core
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
layout(location = 2) in vec2 a_local;
layout(location = 3) in vec4 a_param;
uniform vec2 u_size;
out vec4 v_color;
out vec2 v_local;
flat out vec4 v_param;
void main() {
  // y down, and the top row at GL's row 0: read back, the rows come out top first
  gl_Position = vec4(a_pos.x / u_size.x * 2.0 - 1.0, a_pos.y / u_size.y * 2.0 - 1.0, 0.0, 1.0);
  v_color = a_color;
  v_local = a_local;
  v_param = a_param;
}
)";

// kind 0 fill; 1 line (local = across, along; param = half width, dash on, dash off);
// 2 disc (local = offset from centre; param = radius, inner radius); 3 text (local = atlas uv);
// 4 a segment of a line drawn once a pixel (local = across, along from its start; param = half
// width, length, the line's length before it), covered by its distance to the segment: round
// joins and ends; its dashes are the batch's (u_dash: one such line a batch), smoothed at their ends.
// Compiled for the kinds a batch holds (KINDS, bit k for kind k): llvmpipe runs every branch of a
// varying condition with a mask, so a line's pixels would otherwise pay for the disc's square root
// and the text's texture fetch too.
constexpr const char* kFragment2d = R"(
in vec4 v_color;
in vec2 v_local;
flat in vec4 v_param;
uniform sampler2D u_atlas;
uniform int u_aa;
// 0: blended; 1: a once-line's largest coverage kept in alpha (GL_MIN of 1 − α·cover), colour
// masked; 2: its colour blended by that alpha, which goes back to 1 (render/gl/renderer.h)
uniform int u_pass;
uniform vec2 u_dash;
out vec4 o_color;
float edge(float inside) { return u_aa == 1 ? clamp(inside + 0.5, 0.0, 1.0) : step(0.0, inside); }
void main() {
  int kind = int(v_param.w + 0.5);
  float cover = 1.0;
#if (KINDS & 2) != 0
  if (KINDS == 2 || kind == 1) {
    cover = edge(v_param.x - abs(v_local.x));
    float period = v_param.y + v_param.z;
    if (v_param.y > 0.0 && mod(v_local.y, period) > v_param.y) discard;
  }
#endif
#if (KINDS & 4) != 0
  if (KINDS == 4 || kind == 2) {
    float r = length(v_local);
    cover = edge(v_param.x - r);
    if (v_param.y > 0.0) cover *= edge(r - v_param.y);
  }
#endif
#if (KINDS & 8) != 0
  if (KINDS == 8 || kind == 3) {
    cover = texture(u_atlas, v_local).r;
  }
#endif
#if (KINDS & 16) != 0
  if (KINDS == 16 || kind == 4) {
    float t = clamp(v_local.y, 0.0, v_param.y);
    cover = edge(v_param.x - length(vec2(v_local.x, v_local.y - t)));
    if (u_dash.x > 0.0) {
      // smoothed at the dashes' ends too, by the distance along to the nearer end (negative in a
      // gap): a dash moved on by a little changes its end pixels by as little
      float s = mod(v_param.z + v_local.y, u_dash.x + u_dash.y);
      cover = min(cover, edge(s <= u_dash.x ? min(s, u_dash.x - s) : -min(s - u_dash.x, u_dash.x + u_dash.y - s)));
    }
  }
#endif
  if (cover <= 0.0) discard;
  if (u_pass == 1) {
    o_color = vec4(0.0, 0.0, 0.0, 1.0 - v_color.a * cover);
  } else if (u_pass == 2) {
    o_color = vec4(v_color.rgb, 1.0);
  } else {
    o_color = vec4(v_color.rgb, v_color.a * cover);
  }
}
)";
constexpr unsigned kAllKinds = 31;

// A once-line's second pass when its colour is one: every pixel of its quads takes it, blended by
// what the first pass left in alpha (pixels it did not cover keep alpha 1, so stay as they are).
// Half the work of the coverage shader, for the same pixels.
constexpr const char* kFragmentOneColour = R"(#version 330 core
in vec4 v_color;
out vec4 o_color;
void main() { o_color = vec4(v_color.rgb, 1.0); }
)";

// The 2-D fragment shader for a set of kinds.
std::string Fragment2d(unsigned kinds) {
  return "#version 330 core\n#define KINDS " + std::to_string(kinds) + "\n" + kFragment2d;
}

constexpr const char* kVertex3d = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_vp;
out vec3 v_normal;
void main() {
  gl_Position = u_vp * vec4(a_pos, 1.0);
  gl_Position.y = -gl_Position.y;  // the same flip as the 2-D pass
  v_normal = a_normal;
}
)";

constexpr const char* kFragment3d = R"(#version 330 core
in vec3 v_normal;
uniform vec4 u_color;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  float light = 0.35 + 0.65 * max(dot(n, normalize(vec3(0.4, -0.5, 0.75))), 0.0);
  o_color = vec4(u_color.rgb * light, u_color.a);
}
)";

struct Vertex2d {
  float x, y;
  float r, g, b, a;
  float lx, ly;
  float p0, p1, p2, kind;
};

Result<GLuint> Compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    return Result<GLuint>::Fail(std::string("shader: ") + log);
  }
  return Result<GLuint>::Of(s);
}

Result<GLuint> Link(const char* vs, const char* fs) {
  const Result<GLuint> vertex = Compile(GL_VERTEX_SHADER, vs);
  if (!vertex.ok()) return vertex;
  const Result<GLuint> fragment = Compile(GL_FRAGMENT_SHADER, fs);
  if (!fragment.ok()) {
    glDeleteShader(*vertex.value);
    return fragment;
  }
  const GLuint v = *vertex.value, f = *fragment.value;
  const GLuint p = glCreateProgram();
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) return Result<GLuint>::Fail("shader program did not link");
  return Result<GLuint>::Of(p);
}

// Whether a line is drawn once a pixel (draw::Polyline::once).
bool DrawnOnce(const draw::Polyline& l) { return l.once && !l.closed; }

// Whether every point of a line has the same colour but for alpha.
bool OneColour(const draw::Polyline& l) {
  return std::all_of(l.point_colors.begin(), l.point_colors.end(), [&](const draw::Color& c) {
    return c.r == l.point_colors[0].r && c.g == l.point_colors[0].g && c.b == l.point_colors[0].b;
  });
}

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

}  // namespace

struct Renderer::Gl {
  GLuint draw_fbo = 0, resolve_fbo = 0;
  GLuint draw_color = 0, draw_depth = 0, resolve_color = 0;
  struct Program2d {
    GLuint id = 0;
    GLint u_size = -1, u_aa = -1, u_atlas = -1, u_pass = -1, u_dash = -1;
  };
  // by the kinds they draw; linked when first needed
  std::array<Program2d, kAllKinds + 1> programs2d;
  Program2d one_colour;  // kFragmentOneColour's
  GLuint program3d = 0;
  GLuint vao2d = 0, vbo2d = 0, vao3d = 0, vbo3d = 0, ibo3d = 0;
  GLuint atlas_texture = 0;
  GLint u_vp = -1, u_color = -1;
  std::vector<Vertex2d> vertices;
  // three a triangle into `vertices`, which hold a quad's four corners once each
  std::vector<uint32_t> indices;
  // a once-line's second pass, when it is not its first's again (Tessellator::set_cover)
  std::vector<uint32_t> cover_indices;
  GLuint ibo2d = 0;
  std::vector<Vertex2d> scratch;  // an item's vertices, for its footprint
  std::vector<uint32_t> scratch_indices;
  // a region's pixels and the items that drew them, by the region's place in the list
  struct Kept {
    PixelRect pixels;
    GLuint texture = 0, fbo = 0;
    std::vector<draw::Item> items;
  };
  std::vector<Kept> kept;

  ~Gl() {
    glDeleteFramebuffers(1, &draw_fbo);
    glDeleteFramebuffers(1, &resolve_fbo);
    glDeleteRenderbuffers(1, &draw_color);
    glDeleteRenderbuffers(1, &draw_depth);
    glDeleteRenderbuffers(1, &resolve_color);
    for (const Program2d& p : programs2d) glDeleteProgram(p.id);
    glDeleteProgram(one_colour.id);
    glDeleteProgram(program3d);
    glDeleteVertexArrays(1, &vao2d);
    glDeleteVertexArrays(1, &vao3d);
    glDeleteBuffers(1, &vbo2d);
    glDeleteBuffers(1, &ibo2d);
    glDeleteBuffers(1, &vbo3d);
    glDeleteBuffers(1, &ibo3d);
    glDeleteTextures(1, &atlas_texture);
    for (const Kept& k : kept) {
      glDeleteFramebuffers(1, &k.fbo);
      glDeleteTextures(1, &k.texture);
    }
  }
};

// The framebuffer drawn into (multisampled with anti-aliasing) and the one read back.
Status Renderer::InitFramebuffers() {
  Gl& g = *gl_;
  const GLsizei samples = aa_.msaa_samples, width = width_, height = height_;
  glGenRenderbuffers(1, &g.draw_color);
  glBindRenderbuffer(GL_RENDERBUFFER, g.draw_color);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &g.draw_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, g.draw_depth);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &g.draw_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, g.draw_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.draw_color);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, g.draw_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    return Status::Fail("the drawing framebuffer is incomplete");
  }
  if (samples > 0) {
    glGenRenderbuffers(1, &g.resolve_color);
    glBindRenderbuffer(GL_RENDERBUFFER, g.resolve_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenFramebuffers(1, &g.resolve_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, g.resolve_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, g.resolve_color);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      return Status::Fail("the resolve framebuffer is incomplete");
    }
  }
  return {};
}

// The vertex layouts of 2-D batches (position, colour, texture or shape coordinates, kind data) and 3-D meshes.
void Renderer::InitVertexArrays() {
  Gl& g = *gl_;
  glGenVertexArrays(1, &g.vao2d);
  glBindVertexArray(g.vao2d);
  glGenBuffers(1, &g.vbo2d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo2d);
  glGenBuffers(1, &g.ibo2d);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo2d);
  const GLsizei stride = sizeof(Vertex2d);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(8 * sizeof(float)));

  glGenVertexArrays(1, &g.vao3d);
  glBindVertexArray(g.vao3d);
  glGenBuffers(1, &g.vbo3d);
  glGenBuffers(1, &g.ibo3d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo3d);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo3d);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
}

Renderer::Renderer(int w, int h, Antialiasing aa, text::GlyphAtlas& atlas)
    : gl_(std::make_unique<Gl>()), width_(w), height_(h), aa_(aa), atlas_(atlas) {}

Renderer::~Renderer() = default;

Result<std::unique_ptr<Renderer>> Renderer::Create(int w, int h, Antialiasing aa, text::GlyphAtlas& atlas) {
  std::unique_ptr<Renderer> r(new Renderer(w, h, aa, atlas));
  if (const Status init = r->Init(); !init.ok()) return {std::nullopt, init.diagnostics};
  return Result<std::unique_ptr<Renderer>>::Of(std::move(r));
}

Status Renderer::Init() {
  Gl& g = *gl_;
  if (Status made = InitFramebuffers(); !made.ok()) return made;
  const Result<GLuint> one_colour = Link(kVertex2d, kFragmentOneColour);
  if (!one_colour.ok()) return {one_colour.diagnostics};
  g.one_colour.id = *one_colour.value;
  g.one_colour.u_size = glGetUniformLocation(g.one_colour.id, "u_size");
  if (Status linked = LinkProgram2d(kAllKinds); !linked.ok()) return linked;
  const Result<GLuint> program3d = Link(kVertex3d, kFragment3d);
  if (!program3d.ok()) return {program3d.diagnostics};
  g.program3d = *program3d.value;
  g.u_vp = glGetUniformLocation(g.program3d, "u_vp");
  g.u_color = glGetUniformLocation(g.program3d, "u_color");

  InitVertexArrays();

  glGenTextures(1, &g.atlas_texture);
  glBindTexture(GL_TEXTURE_2D, g.atlas_texture);
  // nearest: glyphs are placed on whole pixels and sampled 1:1
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_.size_px(), atlas_.size_px(), 0, GL_RED,
               GL_UNSIGNED_BYTE, atlas_.pixels().data());
  if (glGetError() != GL_NO_ERROR) return Status::Fail("GL error during set-up");
  return {};
}

namespace {

// GL's scissor box of a rectangle, widened to whole pixels (rows are flipped: GL's y is the image's y).
void Scissor(const PixelRect& p) { glScissor(p.x0, p.y0, p.x1 - p.x0, p.y1 - p.y0); }
void Scissor(const draw::Rect& r) { Scissor(ScissorPixels(r)); }

// A fill as a scissored clear: half the cost in llvmpipe of shading the same pixels as a quad.
void ClearPixels(const PixelRect& p, const draw::Color& color) {
  if (p.empty()) return;
  Scissor(p);
  glClearColor(color.r, color.g, color.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// A texture of width × height and a framebuffer drawing into it, for a region's pixels.
void MakeKept(GLuint& texture, GLuint& fbo, int width, int height, GLuint draw_fbo) {
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &texture);
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
}

// Pixels `from` of one framebuffer copied as they are to (to_x, to_y) of another; `draw_fbo`
// is bound again after.
void CopyPixels(GLuint from_fbo, GLuint to_fbo, const PixelRect& from, int to_x, int to_y, GLuint draw_fbo) {
  glDisable(GL_SCISSOR_TEST);  // it would clip the copy
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from_fbo);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, to_fbo);
  glBlitFramebuffer(from.x0, from.y0, from.x1, from.y1, to_x, to_y, to_x + from.x1 - from.x0,
                    to_y + from.y1 - from.y0, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo);
  glEnable(GL_SCISSOR_TEST);
}

}  // namespace

Status Renderer::LinkProgram2d(unsigned kinds) {
  Gl::Program2d& p = gl_->programs2d[kinds];
  const Result<GLuint> linked = Link(kVertex2d, Fragment2d(kinds).c_str());
  if (!linked.ok()) return {linked.diagnostics};
  p.id = *linked.value;
  p.u_size = glGetUniformLocation(p.id, "u_size");
  p.u_aa = glGetUniformLocation(p.id, "u_aa");
  p.u_atlas = glGetUniformLocation(p.id, "u_atlas");
  p.u_pass = glGetUniformLocation(p.id, "u_pass");
  p.u_dash = glGetUniformLocation(p.id, "u_dash");
  return {};
}

void Renderer::Flush2d(const PixelRect& scissor, unsigned kinds, const draw::Polyline* once, bool one_colour) {
  Gl& g = *gl_;
  if (g.vertices.empty()) return;
  if (atlas_.TakeDirty()) {
    glBindTexture(GL_TEXTURE_2D, g.atlas_texture);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, atlas_.size_px(), atlas_.size_px(), GL_RED,
                    GL_UNSIGNED_BYTE, atlas_.pixels().data());
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  // the program of every kind, linked at Init, stands in should one for fewer fail
  if (!shader_per_batch_ || (g.programs2d[kinds].id == 0 && !LinkProgram2d(kinds).ok())) {
    kinds = kAllKinds;
  }
  const Gl::Program2d& p = g.programs2d[kinds];
  glUseProgram(p.id);
  glUniform2f(p.u_size, static_cast<float>(width_), static_cast<float>(height_));
  glUniform1i(p.u_aa, aa_.analytic ? 1 : 0);
  glUniform1i(p.u_atlas, 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, g.atlas_texture);
  glBindVertexArray(g.vao2d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo2d);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(g.vertices.size() * sizeof(Vertex2d)),
               g.vertices.data(), GL_STREAM_DRAW);
  // a once-line's second pass after its first, in the same buffer
  const auto count = static_cast<GLsizei>(g.indices.size());
  const auto cover_count = static_cast<GLsizei>(g.cover_indices.size());
  g.indices.insert(g.indices.end(), g.cover_indices.begin(), g.cover_indices.end());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo2d);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(g.indices.size() * sizeof(uint32_t)), g.indices.data(),
               GL_STREAM_DRAW);
  Scissor(scissor);
  if (once) {
    // the framebuffer's alpha is 1 everywhere (opaque clears, and blending keeps it so): pass 1
    // leaves 1 − (largest α·cover) there, pass 2 blends the colour by it and puts 1 back, so a
    // pixel covered again keeps what it has
    glUniform2f(p.u_dash, once->dash_on_px, once->dash_off_px);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glBlendEquationSeparate(GL_FUNC_ADD, GL_MIN);
    glUniform1i(p.u_pass, 1);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE_MINUS_DST_ALPHA, GL_DST_ALPHA, GL_ONE, GL_ZERO);
    if (one_colour) {
      glUseProgram(g.one_colour.id);
      glUniform2f(g.one_colour.u_size, static_cast<float>(width_), static_cast<float>(height_));
    } else {
      glUniform1i(p.u_pass, 2);
    }
    if (cover_count > 0) {
      glDrawElements(GL_TRIANGLES, cover_count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(static_cast<uintptr_t>(count) * sizeof(uint32_t)));
    } else {
      glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
    }
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glUniform1i(p.u_pass, 0);
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT, nullptr);
  }
  g.vertices.clear();
  g.indices.clear();
  g.cover_indices.clear();
}

void Renderer::DrawMesh(const draw::Mesh& mesh, const draw::Rect& r) {
  Gl& g = *gl_;
  std::vector<float> data;
  data.reserve(mesh.positions.size() * 6);
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    data.insert(data.end(), {mesh.positions[i].x(), mesh.positions[i].y(), mesh.positions[i].z(),
                             mesh.normals[i].x(), mesh.normals[i].y(), mesh.normals[i].z()});
  }
  glViewport(static_cast<GLint>(r.x), static_cast<GLint>(r.y), static_cast<GLsizei>(r.w),
             static_cast<GLsizei>(r.h));
  Scissor(r);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(mesh.color.a < 1.0f ? GL_FALSE : GL_TRUE);  // translucent: test, don't occlude
  if (mesh.cull_back_faces) glEnable(GL_CULL_FACE); else glDisable(GL_CULL_FACE);
  glFrontFace(GL_CW);  // the flip mirrors the winding
  glUseProgram(g.program3d);
  glUniformMatrix4fv(g.u_vp, 1, GL_FALSE, mesh.view_projection.data());
  glUniform4f(g.u_color, mesh.color.r, mesh.color.g, mesh.color.b, mesh.color.a);
  glBindVertexArray(g.vao3d);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo3d);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               GL_STREAM_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ibo3d);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(uint32_t)),
               mesh.indices.data(), GL_STREAM_DRAW);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(mesh.indices.size()), GL_UNSIGNED_INT, nullptr);
  glDepthMask(GL_TRUE);
  glViewport(0, 0, width_, height_);
}

PixelRect Renderer::Touched(const draw::Item& item) {
  Gl& g = *gl_;
  if (const auto* fill = std::get_if<draw::Fill>(&item.shape)) return FillPixels(fill->rect, item.clip);
  if (std::holds_alternative<draw::Mesh>(item.shape)) return ScissorPixels(item.clip);
  // every pixel a triangle touches lies within its corners' box; a corner that is not finite (a
  // state gone non-finite) may touch the whole clip
  g.scratch.clear();
  g.scratch_indices.clear();
  Tessellator tess(atlas_, g.scratch, g.scratch_indices, aa_.analytic);
  std::visit(tess, item.shape);
  if (g.scratch.empty()) return {};
  float x0 = g.scratch[0].x, y0 = g.scratch[0].y, x1 = x0, y1 = y0;
  bool finite = true;
  for (const Vertex2d& v : g.scratch) {
    finite = finite && std::isfinite(v.x) && std::isfinite(v.y);
    x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  }
  return finite ? Intersection(ScissorPixels({x0, y0, x1 - x0, y1 - y0}), ScissorPixels(item.clip))
                : ScissorPixels(item.clip);
}

std::vector<Footprint> Renderer::Footprints(const draw::DrawList& list) {
  size_t end = 0;  // past the last fill: what comes after does not decide anything
  for (size_t i = 0; i < list.items.size(); ++i) {
    if (std::holds_alternative<draw::Fill>(list.items[i].shape)) end = i + 1;
  }
  std::vector<Footprint> out;
  out.reserve(end);
  for (size_t i = 0; i < end; ++i) {
    const draw::Item& item = list.items[i];
    const auto* fill = std::get_if<draw::Fill>(&item.shape);
    out.push_back({fill != nullptr, fill ? fill->color : draw::Color{}, Touched(item)});
  }
  return out;
}

void Renderer::Draw(const draw::DrawList& list) {
  Gl& g = *gl_;
  const std::vector<Footprint> footprints = Footprints(list);
  const std::optional<Prepaint> painted = prepaint_ ? PlanPrepaint(footprints, width_, height_) : std::nullopt;
  const draw::Color clear = painted ? painted->color : list.background;
  prepainted_ = painted.has_value();
  glBindFramebuffer(GL_FRAMEBUFFER, g.draw_fbo);
  glViewport(0, 0, width_, height_);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(clear.r, clear.g, clear.b, 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glEnable(GL_SCISSOR_TEST);
  std::vector<bool> skip(list.items.size(), false);  // fills the clear painted
  if (painted) {
    for (const PixelRect& p : painted->uncovered) ClearPixels(p, list.background);
    for (const size_t i : painted->fills) skip[i] = true;
  }
  const PixelRect frame{0, 0, width_, height_};
  region_drawn_px_ = region_px_ = cover_rects_drawn_ = 0;
  size_t next = 0;  // the first item not drawn yet
  for (size_t r = 0; r < list.regions.size(); ++r) {
    const draw::Region& region = list.regions[r];
    // a region out of order, or empty, is no region: its items are drawn as any others
    if (region.first_item < next || region.end_item <= region.first_item || region.end_item > list.items.size()) {
      continue;
    }
    DrawRange(list, next, region.first_item, &skip, frame);
    DrawRegion(list, r, skip);
    next = region.end_item;
  }
  DrawRange(list, next, list.items.size(), &skip, frame);
  glBindVertexArray(0);
}

void Renderer::DrawRange(const draw::DrawList& list, size_t first, size_t end, const std::vector<bool>* skip,
                         const PixelRect& within) {
  Gl& g = *gl_;
  // 2-D shapes are batched until the scissor changes or a mesh or fill comes
  PixelRect batch{};
  Tessellator tess(atlas_, g.vertices, g.indices, aa_.analytic);
  g.vertices.clear();
  g.indices.clear();
  for (size_t i = first; i < end; ++i) {
    const draw::Item& item = list.items[i];
    if (skip && (*skip)[i]) continue;
    const PixelRect scissor = Intersection(ScissorPixels(item.clip), within);
    if (scissor.empty()) continue;  // nothing of it can show
    if (const auto* mesh = std::get_if<draw::Mesh>(&item.shape)) {
      Flush2d(batch, tess.TakeKinds());
      DrawMesh(*mesh, item.clip);
    } else if (const auto* fill = std::get_if<draw::Fill>(&item.shape)) {
      Flush2d(batch, tess.TakeKinds());
      ClearPixels(Intersection(FillPixels(fill->rect, item.clip), within), fill->color);
    } else {
      const auto* line = std::get_if<draw::Polyline>(&item.shape);
      const bool once = line && DrawnOnce(*line);
      if (scissor != batch || once) {
        Flush2d(batch, tess.TakeKinds());
        batch = scissor;
        tess.set_cull(scissor);
      }
      // its second pass by the shader that only writes its colour, from boxes where they are smaller
      const bool one_colour = once && shader_per_batch_ && OneColour(*line);
      tess.set_cover(one_colour && cover_rects_ ? &g.cover_indices : nullptr);
      std::visit(tess, item.shape);
      if (once) Flush2d(batch, tess.TakeKinds(), line, one_colour);  // a batch of its own: others blend over it
    }
  }
  Flush2d(batch, tess.TakeKinds());
  cover_rects_drawn_ += tess.TakeBoxes();
}

void Renderer::DrawRegion(const draw::DrawList& list, size_t r, const std::vector<bool>& skip) {
  Gl& g = *gl_;
  const draw::Region& region = list.regions[r];
  const PixelRect pixels = Intersection(ScissorPixels(region.rect), {0, 0, width_, height_});
  region_px_ += pixels.area();
  if (!retain_ || aa_.msaa_samples > 0 || !Retainable(list, region, pixels)) {
    DrawRange(list, region.first_item, region.end_item, &skip, pixels);
    region_drawn_px_ += pixels.area();
    return;
  }
  if (g.kept.size() <= r) g.kept.resize(r + 1);
  Gl::Kept& kept = g.kept[r];
  const std::span<const draw::Item> items(list.items.data() + region.first_item, region.end_item - region.first_item);
  std::optional<std::vector<PixelRect>> damage;
  if (kept.fbo != 0 && kept.pixels == pixels) {
    damage = Damage(kept.items, items, pixels, [this](const draw::Item& item) { return Touched(item); });
  }
  if (damage) {
    // the last frame's pixels, then what changed drawn afresh from the region's fill up
    CopyPixels(kept.fbo, g.draw_fbo, {0, 0, pixels.x1 - pixels.x0, pixels.y1 - pixels.y0}, pixels.x0, pixels.y0,
               g.draw_fbo);
    for (const PixelRect& d : *damage) DrawRange(list, region.first_item, region.end_item, nullptr, d);
  } else {
    DrawRange(list, region.first_item, region.end_item, &skip, pixels);
    damage = {{pixels}};
    if (kept.fbo == 0 || kept.pixels.x1 - kept.pixels.x0 != pixels.x1 - pixels.x0 ||
        kept.pixels.y1 - kept.pixels.y0 != pixels.y1 - pixels.y0) {
      MakeKept(kept.texture, kept.fbo, pixels.x1 - pixels.x0, pixels.y1 - pixels.y0, g.draw_fbo);
    }
  }
  for (const PixelRect& d : *damage) {
    CopyPixels(g.draw_fbo, kept.fbo, d, d.x0 - pixels.x0, d.y0 - pixels.y0, g.draw_fbo);
    region_drawn_px_ += d.area();
  }
  kept.pixels = pixels;
  kept.items.assign(items.begin(), items.end());
}

void Renderer::ReadRgb(std::vector<uint8_t>& rgb) { Read(GL_RGB, 3, rgb); }

void Renderer::ReadRgba(std::vector<uint8_t>& rgba) { Read(GL_RGBA, 4, rgba); }

void Renderer::Read(unsigned format, int channels, std::vector<uint8_t>& out) {
  Gl& g = *gl_;
  glDisable(GL_SCISSOR_TEST);
  if (aa_.msaa_samples > 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.draw_fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.resolve_fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.resolve_fbo);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.draw_fbo);
  }
  // rendered with the top row first, so the rows come straight out (no flip)
  out.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * static_cast<size_t>(channels));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, format, GL_UNSIGNED_BYTE, out.data());
}

}  // namespace aeroform::gl
