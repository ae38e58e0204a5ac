#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_vp;
out vec3 v_normal;
void main() {
  gl_Position = u_vp * vec4(a_pos, 1.0);
  gl_Position.y = -gl_Position.y;  // the same flip as the 2-D pass
  v_normal = a_normal;
}
