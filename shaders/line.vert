#version 330 core
// Screen-space thick lines: each segment is a quad whose vertices are pushed
// sideways by half the line width in pixels.
layout(location = 0) in vec3 a_position;  // this end of the segment
layout(location = 1) in vec3 a_other;     // the other end
layout(location = 2) in float a_side;     // +1 or -1
layout(location = 3) in vec4 a_color;
uniform mat4 u_view_proj;
uniform vec2 u_viewport;  // pixels
uniform float u_width;    // pixels
out vec4 v_color;
void main() {
  vec4 a = u_view_proj * vec4(a_position, 1.0);
  vec4 b = u_view_proj * vec4(a_other, 1.0);
  vec2 sa = a.xy / max(a.w, 1e-6) * u_viewport;
  vec2 sb = b.xy / max(b.w, 1e-6) * u_viewport;
  vec2 dir = sb - sa;
  float len = length(dir);
  dir = len > 1e-6 ? dir / len : vec2(1.0, 0.0);
  vec2 normal = vec2(-dir.y, dir.x);
  vec2 offset = normal * a_side * u_width / u_viewport;
  gl_Position = vec4(a.xy + offset * a.w, a.z, a.w);
  v_color = a_color;
}
