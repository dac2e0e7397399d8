#version 330 core
// Soft shading: hemisphere ambient (sky above, ground below) + two diffuse
// lights + a little specular, so meshes read well from every side.
in vec3 v_normal;
in vec3 v_world;
uniform vec4 u_color;
uniform vec3 u_eye;
uniform vec3 u_up;
out vec4 frag_color;
void main() {
  vec3 n = normalize(v_normal);
  vec3 view = normalize(u_eye - v_world);
  if (dot(n, view) < 0.0) n = -n;  // two-sided (meshes are not always closed)
  float hemi = 0.5 + 0.5 * dot(n, u_up);
  vec3 ambient = mix(vec3(0.28, 0.27, 0.26), vec3(0.62, 0.64, 0.68), hemi);
  vec3 key = normalize(view + 0.6 * u_up);
  float diffuse = max(dot(n, key), 0.0) * 0.55 + max(dot(n, normalize(u_up - view)), 0.0) * 0.15;
  vec3 h = normalize(key + view);
  float spec = pow(max(dot(n, h), 0.0), 40.0) * 0.18;
  vec3 c = u_color.rgb * (ambient + diffuse) + vec3(spec);
  frag_color = vec4(c, u_color.a);
}
