#version 330 core
// One directional light plus ambient, computed in linear space, written sRGB-encoded into a plain
// RGBA8 target (so the bytes read back are display values, identical on every backend).

in vec3 v_world_position;
in vec3 v_world_normal;
in vec2 v_texcoord0;

uniform vec4 u_base_color_factor;      // linear
uniform sampler2D u_base_color_texture;  // GL_SRGB8_ALPHA8: sampling decodes to linear
uniform vec3 u_light_direction;        // normalized, the direction the light travels
uniform vec3 u_light_color;            // linear
uniform vec3 u_ambient_color;          // linear
uniform int u_alpha_mode;              // 0 opaque, 1 mask, 2 blend
uniform float u_alpha_cutoff;

out vec4 frag_color;

// The exact sRGB transfer function (IEC 61966-2-1), not the 2.2 power approximation.
vec3 srgb_encode(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  vec3 low = 12.92 * c;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

void main() {
  vec4 base = u_base_color_factor * texture(u_base_color_texture, v_texcoord0);
  if (u_alpha_mode == 1 && base.a < u_alpha_cutoff) discard;

  vec3 color = base.rgb;
  float len = length(v_world_normal);
  // Points and lines without normals come with a zero normal: unlit base colour.
  if (len > 1e-6) {
    vec3 n = v_world_normal / len;
    if (!gl_FrontFacing) n = -n;  // double-sided: light the back face with its own normal
    float diffuse = max(dot(n, -u_light_direction), 0.0);
    color = base.rgb * (u_ambient_color + diffuse * u_light_color);
  }
  float alpha = u_alpha_mode == 2 ? base.a : 1.0;
  frag_color = vec4(srgb_encode(color), alpha);
}
