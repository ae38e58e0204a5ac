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
