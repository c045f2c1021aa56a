#version 330 core
// The ground's grid lines and the main directional light's shadow, composited over the frame with
// premultiplied alpha (blend ONE, ONE_MINUS_SRC_ALPHA). The frame already holds display (sRGB) values,
// so the grid is an sRGB grey and the shadow scales what is under it towards black.

in vec3 v_world;

uniform vec3 u_center;
uniform float u_extent;
uniform float u_spacing;  // world units between minor lines; every 5th line is a major one
uniform bool u_grid;
uniform bool u_shadow;
uniform mat4 u_light_view_projection;  // world -> the shadow map's clip space (orthographic)
uniform sampler2DShadow u_shadow_map;  // depth in [0, 1] of the model seen from the light, compared by the sampler
uniform vec2 u_shadow_texel;           // 1 / the shadow map's size
uniform float u_shadow_bias;           // depth units: where the feet touch the plane, no acne

out vec4 frag_color;

// 1 on a line of the lattice with period 1 in `p`, fading to 0 one pixel away (screen-space width).
float line_coverage(vec2 p) {
  vec2 width = max(fwidth(p), vec2(1e-6));
  vec2 distance = abs(fract(p - 0.5) - 0.5) / width;
  return 1.0 - min(min(distance.x, distance.y), 1.0);
}

// The fraction of the shadow map around this point that sees the model in front of it: percentage-closer
// filtering, four bilinear depth comparisons (each 2x2 texels, GL_LINEAR on a depth-compare texture) a
// texel apart, so 4x4 texels soften the edge instead of texel stairs.
float shadow_fraction() {
  vec4 clip = u_light_view_projection * vec4(v_world, 1.0);
  vec3 s = clip.xyz / clip.w * 0.5 + 0.5;
  if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 0.0;
  float reference = min(s.z, 1.0) - u_shadow_bias;  // past the far plane: behind everything drawn
  float lit = 0.0;
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x)
      lit += texture(u_shadow_map, vec3(s.xy + (vec2(x, y) - 0.5) * u_shadow_texel, reference));
  return 1.0 - lit / 4.0;
}

void main() {
  // Fades out towards the quad's edge, so the ground has no hard border.
  float fade = 1.0 - smoothstep(0.55, 1.0, length(v_world.xz - u_center.xz) / u_extent);
  float grid = 0.0;
  if (u_grid) {
    vec2 p = v_world.xz / u_spacing;
    grid = max(0.3 * line_coverage(p), 0.55 * line_coverage(p / 5.0)) * fade;
  }
  float shadow = u_shadow ? 0.6 * shadow_fraction() * fade : 0.0;
  // Grid over the background, then the shadow over both: a = 1 - (1 - grid)(1 - shadow).
  vec3 grey = vec3(0.78);
  frag_color = vec4(grey * grid * (1.0 - shadow), 1.0 - (1.0 - grid) * (1.0 - shadow));
}
