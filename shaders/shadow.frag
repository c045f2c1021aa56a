#version 330 core
// The ground's shadow pass (src/gpu/shadow_pass.hpp): depth only, into a framebuffer without a colour
// attachment, so nothing is shaded. Only a MASK material's cutoff decides coverage, as mesh.frag cuts
// it; every other fragment just keeps the depth the rasteriser gives it.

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
uniform bool u_alpha_mask;
uniform float u_alpha_cutoff;

void main() {
  if (!u_alpha_mask) return;
  vec2 uv = u_base_color_slot.texcoord == 1 ? v_texcoord1 : v_texcoord0;
  uv = (u_base_color_slot.transform * vec3(uv, 1.0)).xy;
  float alpha = (u_base_color_factor * v_color0 * texture(u_base_color_texture, uv)).a;
  if (alpha < u_alpha_cutoff) discard;
}
