#version 330 core
// glTF 2.0 metallic-roughness shading (glTF 2.0 specification, Appendix B "BRDF Implementation"), lit by
// punctual lights (KHR_lights_punctual) plus a constant ambient irradiance, exposed, tone mapped and
// written sRGB-encoded into a plain RGBA8 target (so the bytes read back are display values, identical
// on every backend).

in vec3 v_world_position;
in vec3 v_world_normal;
in vec4 v_world_tangent;
in vec2 v_texcoord0;
in vec2 v_texcoord1;
in vec4 v_color0;

// One material texture slot: its sampler, the TEXCOORD set it reads and its KHR_texture_transform
// as a 3x3 matrix (T * R * S, applied to (u, v, 1)).
struct Slot {
  int texcoord;
  mat3 transform;
};
uniform sampler2D u_base_color_texture;          // GL_SRGB8_ALPHA8: sampling decodes to linear
uniform sampler2D u_metallic_roughness_texture;  // linear; B = metal, G = roughness
uniform sampler2D u_normal_texture;              // linear
uniform sampler2D u_occlusion_texture;           // linear; R
uniform sampler2D u_emissive_texture;            // sRGB
uniform Slot u_base_color_slot, u_metallic_roughness_slot, u_normal_slot, u_occlusion_slot, u_emissive_slot;
// Variants (src/gpu/renderer.cpp, variant_source) define HAS_METALLIC_ROUGHNESS_TEXTURE,
// HAS_NORMAL_TEXTURE, HAS_OCCLUSION_TEXTURE, HAS_EMISSIVE_TEXTURE and DEBUG_VIEW: code for an absent slot
// is not compiled at all, since llvmpipe would run it under masks anyway.

uniform vec4 u_base_color_factor;  // linear
uniform float u_metallic_factor;
uniform float u_roughness_factor;
uniform float u_normal_scale;
uniform float u_occlusion_strength;
uniform vec3 u_emissive;  // emissiveFactor * KHR_materials_emissive_strength
uniform bool u_unlit;     // KHR_materials_unlit: base colour only
uniform int u_alpha_mode;  // 0 opaque, 1 mask, 2 blend
uniform float u_alpha_cutoff;

uniform vec3 u_camera_position;
// Punctual lights, world space. type 0 directional, 1 point, 2 spot; color = colour * intensity;
// direction = the way the light travels (the light node's -Z); cone = (scale, offset) of the spot's
// angular attenuation as KHR_lights_punctual writes it.
const int kMaxLights = 8;
uniform int u_light_count;
uniform int u_directional_count;  // lights [0, this) are directional,
uniform int u_point_end;          // [directional, this) point lights, [this, count) spot lights
uniform vec3 u_light_color[kMaxLights];
uniform vec3 u_light_position[kMaxLights];
uniform vec3 u_light_direction[kMaxLights];
uniform float u_light_range[kMaxLights];  // 0 = infinite
uniform vec2 u_light_cone[kMaxLights];
uniform vec3 u_ambient;  // constant irradiance (as three.js's AmbientLight), scaled by occlusion

uniform float u_exposure;  // 2^EV
// Tone mapping: none, or the variant's TONE_MAPPING_PBR_NEUTRAL (Khronos PBR Neutral) or TONE_MAPPING_ACES
// (Hill's fit, as three.js).
// 0 shaded; 1 base colour, 2 geometry normal, 3 mapped normal, 4 tangent, 5 metallic, 6 roughness,
// 7 occlusion, 8 emissive, 9 uv0, 10 alpha.
uniform int u_debug_view;

out vec4 frag_color;

const float kPi = 3.14159265358979;

// The exact sRGB transfer function (IEC 61966-2-1), not the 2.2 power approximation.
vec3 srgb_encode(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  vec3 low = 12.92 * c;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, lessThanEqual(c, vec3(0.0031308)));
}

// UV0_ONLY (the renderer's variant for materials whose every slot reads TEXCOORD_0 without a transform):
// the identity matrix would give back the same floats, so it is skipped and TEXCOORD_1 not interpolated.
vec2 slot_uv(Slot slot) {
#ifdef UV0_ONLY
  return v_texcoord0;
#else
  vec2 uv = slot.texcoord == 1 ? v_texcoord1 : v_texcoord0;
  return (slot.transform * vec3(uv, 1.0)).xy;
#endif
}

// Khronos PBR Neutral tone mapper (Khronos PBR Neutral specification, 2024), exactly as written there.
vec3 pbr_neutral(vec3 color) {
  const float start_compression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < start_compression) return color;
  const float d = 1.0 - start_compression;
  float new_peak = 1.0 - d * d / (peak + d - start_compression);
  color *= new_peak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - new_peak) + 1.0);
  return mix(color, vec3(new_peak), g);
}

// ACES filmic: Stephen Hill's fit of the RRT + ODT (BakingLab, ACES.hlsl), with three.js's 1/0.6 input
// scale (ACESFilmicToneMapping) so `--tone-mapping aces` matches three.js.
vec3 aces_filmic(vec3 color) {
  const mat3 input_matrix = mat3(0.59719, 0.07600, 0.02840, 0.35458, 0.90834, 0.13383, 0.04823, 0.01566, 0.83777);
  const mat3 output_matrix =
      mat3(1.60475, -0.10208, -0.00327, -0.53108, 1.10813, -0.07276, -0.07367, -0.00605, 1.07602);
  color = input_matrix * (color / 0.6);
  vec3 a = color * (color + 0.0245786) - 0.000090537;
  vec3 b = color * (0.983729 * color + 0.4329510) + 0.238081;
  return clamp(output_matrix * (a / b), 0.0, 1.0);
}

// The tangent frame: from TANGENT when the mesh has one (bitangent = cross(n, t) * w, glTF 2.0 3.7.2.1),
// else from screen-space derivatives of position and uv: t = dP/du, and the bitangent points up the
// image, -dP/dv (v grows downwards), which keeps mirrored uv layouts right. `n` is already flipped on a
// back face; t and b flip with it there (as the Khronos sample viewer and three.js do).
mat3 tangent_frame(vec3 n, vec2 uv) {
  float face = gl_FrontFacing ? 1.0 : -1.0;
  vec3 t, b;
  if (dot(v_world_tangent.xyz, v_world_tangent.xyz) > 1e-12) {
    t = normalize(v_world_tangent.xyz - n * dot(n, v_world_tangent.xyz));
    b = cross(n, t) * (v_world_tangent.w < 0.0 ? -1.0 : 1.0);  // n is flipped already: b flips with it
    t *= face;
  } else {
    vec3 dpdx = dFdx(v_world_position), dpdy = dFdy(v_world_position);
    vec2 dudx = dFdx(uv), dudy = dFdy(uv);
    // Solve dP = dP/du du + dP/dv dv over the two screen axes (Cramer's rule; the 1/det is dropped,
    // only the sign matters).
    float det = dudx.x * dudy.y - dudy.x * dudx.y;
    float s = det < 0.0 ? -1.0 : 1.0;
    vec3 dpdu = (dudy.y * dpdx - dudx.y * dpdy) * s;
    vec3 up = -(dudx.x * dpdy - dudy.x * dpdx) * s;  // -dP/dv
    t = dpdu - n * dot(n, dpdu);
    t = dot(t, t) > 1e-20 ? normalize(t) : normalize(abs(n.x) < 0.9 ? cross(n, vec3(1, 0, 0)) : cross(n, vec3(0, 1, 0)));
    b = cross(n, t);
    if (dot(b, up) < 0.0) b = -b;
    t *= face;
    b *= face;
  }
  return mat3(t, b, n);
}

// Appendix B: D = GGX / Trowbridge-Reitz, V = height-correlated Smith (Heitz 2014), alpha = roughness^2.
float distribution_ggx(float n_dot_h, float alpha) {
  float a2 = alpha * alpha;
  float f = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
  return a2 / (kPi * f * f);
}
float visibility_smith(float n_dot_l, float n_dot_v, float alpha) {
  float a2 = alpha * alpha;
  float gl = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
  float gv = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
  float sum = gl + gv;
  return sum > 0.0 ? 0.5 / sum : 0.0;
}

// f(l, v) x n.l for one light direction l (Appendix B). material = mix(dielectric_brdf, metal_brdf,
// metallic) with Schlick's Fresnel: the specular lobe's weight blends to F(f0), while the diffuse base,
// only in the dielectric part (c_diff has the 1 - metallic), keeps 1 - F of the dielectric's f0 = 0.04
// (fresnel_mix).
vec3 brdf_cos(vec3 n, vec3 v, vec3 l, float n_dot_v, vec3 c_diff, vec3 f0, float alpha) {
  float n_dot_l = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float v_dot_h = max(dot(v, h), 0.0);
  float s1 = 1.0 - v_dot_h, s2 = s1 * s1;
  float schlick = s2 * s2 * s1;
  vec3 fresnel = f0 + (1.0 - f0) * schlick;
  vec3 diffuse = (1.0 - (0.04 + 0.96 * schlick)) * c_diff / kPi;
  vec3 specular = fresnel * distribution_ggx(max(dot(n, h), 0.0), alpha) * visibility_smith(n_dot_l, n_dot_v, alpha);
  return (diffuse + specular) * n_dot_l;
}

void main() {
  vec4 base = u_base_color_factor * v_color0 * texture(u_base_color_texture, slot_uv(u_base_color_slot));
  if (u_alpha_mode == 1 && base.a < u_alpha_cutoff) discard;
  float alpha = u_alpha_mode == 2 ? base.a : 1.0;

#ifdef HAS_METALLIC_ROUGHNESS_TEXTURE
  vec4 mr = texture(u_metallic_roughness_texture, slot_uv(u_metallic_roughness_slot));
#else
  vec4 mr = vec4(1.0);
#endif
  float metallic = clamp(u_metallic_factor * mr.b, 0.0, 1.0);
  // Roughness 0 makes a point light's highlight a Dirac: clamp it to 0.045, as three.js r187 does.
  float roughness = clamp(u_roughness_factor * mr.g, 0.045, 1.0);
  float occlusion = 1.0;
#ifdef HAS_OCCLUSION_TEXTURE
  occlusion += u_occlusion_strength * (texture(u_occlusion_texture, slot_uv(u_occlusion_slot)).r - 1.0);
#endif
  vec3 emissive = u_emissive;
#ifdef HAS_EMISSIVE_TEXTURE
  emissive *= texture(u_emissive_texture, slot_uv(u_emissive_slot)).rgb;
#endif

  float len = length(v_world_normal);
  bool has_normal = len > 1e-6;  // points and lines without normals: unlit base colour
  vec3 geometry_normal = has_normal ? v_world_normal / len : vec3(0.0, 0.0, 1.0);
  if (!gl_FrontFacing) geometry_normal = -geometry_normal;  // double-sided: the back face's own normal
  vec3 n = geometry_normal;
  mat3 tbn = mat3(1.0);
#if defined(HAS_NORMAL_TEXTURE) || defined(DEBUG_VIEW)
  if (has_normal) {
    vec2 uv = slot_uv(u_normal_slot);
    tbn = tangent_frame(geometry_normal, uv);
#ifdef HAS_NORMAL_TEXTURE
    // scaledNormal = normalize((sample * 2 - 1) * (scale, scale, 1)) (glTF 2.0, 5.23).
    vec3 m = texture(u_normal_texture, uv).rgb * 2.0 - 1.0;
    n = normalize(tbn * (m * vec3(u_normal_scale, u_normal_scale, 1.0)));
#endif
  }
#endif

#ifdef DEBUG_VIEW
  vec3 c = vec3(0.0);
  if (u_debug_view == 1) c = srgb_encode(base.rgb);
  else if (u_debug_view == 2) c = geometry_normal * 0.5 + 0.5;
  else if (u_debug_view == 3) c = n * 0.5 + 0.5;
  else if (u_debug_view == 4) c = tbn[0] * 0.5 + 0.5;
  else if (u_debug_view == 5) c = vec3(metallic);
  else if (u_debug_view == 6) c = vec3(roughness);
  else if (u_debug_view == 7) c = vec3(occlusion);
  else if (u_debug_view == 8) c = srgb_encode(emissive);
  else if (u_debug_view == 9) c = vec3(fract(v_texcoord0), 0.0);
  else if (u_debug_view == 10) c = vec3(base.a);
  frag_color = vec4(c, 1.0);
  return;
#endif

  vec3 color = base.rgb;
  if (has_normal && !u_unlit) {
    vec3 v = normalize(u_camera_position - v_world_position);
    float n_dot_v = max(dot(n, v), 0.0);
    vec3 c_diff = mix(base.rgb, vec3(0.0), metallic);
    vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
    float alpha_roughness = roughness * roughness;
    color = u_ambient * occlusion * c_diff / kPi;
    // Directional lights first, then point and spot lights (the renderer orders them so): a scene with
    // directional lights only never runs the distance and cone code (llvmpipe would, under masks).
    for (int i = 0; i < u_directional_count; ++i)
      color += u_light_color[i] * brdf_cos(n, v, -u_light_direction[i], n_dot_v, c_diff, f0, alpha_roughness);
    for (int i = u_directional_count; i < u_light_count && i < kMaxLights; ++i) {
      vec3 to_light = u_light_position[i] - v_world_position;
      float d2 = max(dot(to_light, to_light), 1e-8);
      vec3 l = to_light * inversesqrt(d2);
      // KHR_lights_punctual "Range Property": max(min(1 - (d / range)^4, 1), 0) / d^2.
      float window = 1.0;
      if (u_light_range[i] > 0.0) {
        float r = d2 / (u_light_range[i] * u_light_range[i]);
        window = clamp(1.0 - r * r, 0.0, 1.0);
      }
      vec3 radiance = u_light_color[i] * (window / d2);
      if (i >= u_point_end) {
        // KHR_lights_punctual "Spot": saturate(cos * scale + offset), squared.
        float cone = clamp(dot(u_light_direction[i], -l) * u_light_cone[i].x + u_light_cone[i].y, 0.0, 1.0);
        radiance *= cone * cone;
      }
      color += radiance * brdf_cos(n, v, l, n_dot_v, c_diff, f0, alpha_roughness);
    }
#ifdef HAS_IBL
    // The environment (shaders/ibl.glsl), dimmed by the occlusion texture: the Sample Viewer applies
    // occlusion to the image-based term only, never to punctual lights.
    color += ibl_radiance(n, v, n_dot_v, c_diff, f0, roughness) * occlusion;
#endif
  }
  if (!u_unlit) color += emissive;
  color *= u_exposure;
#if defined(TONE_MAPPING_PBR_NEUTRAL)
  color = pbr_neutral(color);
#elif defined(TONE_MAPPING_ACES)
  color = aces_filmic(color);
#endif
  frag_color = vec4(srgb_encode(color), alpha);
}
