#version 330 core
// The id pass (src/gpu/id_pass.hpp): every fragment writes its primitive's id, 24 bits over R, G and B
// of a single-sample RGBA8 target (no blending, no multisampling: each byte reads back exactly). Alpha
// decides coverage as mesh.frag does: MASK discards below the cutoff; BLEND keeps a fragment whose
// alpha could show in an 8-bit image (>= 0.5 / 255), OPAQUE keeps every one.

in vec2 v_texcoord0;
in vec2 v_texcoord1;
in vec4 v_color0;

struct Slot {
  int texcoord;
  mat3 transform;
};
uniform sampler2D u_base_color_texture;
uniform Slot u_base_color_slot;
uniform vec4 u_base_color_factor;
uniform int u_alpha_mode;  // 0 opaque, 1 mask, 2 blend
uniform float u_alpha_cutoff;
uniform int u_id;  // 1 to 2^24 - 1

out vec4 frag_id;

void main() {
  vec2 uv = u_base_color_slot.texcoord == 1 ? v_texcoord1 : v_texcoord0;
  uv = (u_base_color_slot.transform * vec3(uv, 1.0)).xy;
  float alpha = (u_base_color_factor * v_color0 * texture(u_base_color_texture, uv)).a;
  if (u_alpha_mode == 1 && alpha < u_alpha_cutoff) discard;
  if (u_alpha_mode == 2 && alpha < 0.5 / 255.0) discard;
  uint id = uint(u_id);
  frag_id = vec4(float(id & 255u), float((id >> 8) & 255u), float((id >> 16) & 255u), 255.0) / 255.0;
}
