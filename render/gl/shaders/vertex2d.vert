#version 330 core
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
