#version 330 core
// The ground: one quad in the plane y = u_height around the model (src/gpu/ground.cpp).

layout(location = 0) in vec2 a_corner;  // (-1, -1) .. (1, 1)

uniform mat4 u_view_projection;
uniform vec3 u_center;  // the model's bounds centre; the plane lies at y = u_height below it
uniform float u_height;
uniform float u_extent;  // half the quad's side, world units

out vec3 v_world;

void main() {
  v_world = vec3(u_center.x + u_extent * a_corner.x, u_height, u_center.z + u_extent * a_corner.y);
  gl_Position = u_view_projection * vec4(v_world, 1.0);
}
