#version 330 core
in vec3 v_normal;
uniform vec4 u_color;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_normal);
  float light = 0.35 + 0.65 * max(dot(n, normalize(vec3(0.4, -0.5, 0.75))), 0.0);
  o_color = vec4(u_color.rgb * light, u_color.a);
}
