// Image-based lighting for shaders/mesh.frag (inserted into its HAS_IBL variant by the renderer, after
// the #version line): the Khronos glTF Sample Viewer's split-sum IBL (ibl.glsl there, "getIBLRadianceGGX"
// and "getIBLRadianceLambertian" with the multiple-scattering term), with the diffuse light from 9 spherical
// harmonics (baked into a 32 x 16 map: on llvmpipe one bilinear read costs less than 9 SH terms) instead of a
// filtered cube map. Cheap on purpose: three texture reads per fragment.

uniform sampler2D u_ibl_specular;  // equirectangular, level i prefiltered for roughness i / u_ibl_max_lod
uniform sampler2D u_ibl_brdf_lut;  // (n.v, roughness) -> (A, B): DFG = F0 A + B
uniform float u_ibl_max_lod;
uniform sampler2D u_ibl_irradiance;  // equirectangular E(n) / pi, from 9 SH coefficients (32 x 16)

// src/gpu/environment.cpp equirect_uv: u = atan(x, -z) / 2pi + 0.5, v = acos(y) / pi.
vec2 ibl_equirect_uv(vec3 d) {
  return vec2(atan(d.x, -d.z) * 0.15915494 + 0.5, acos(clamp(d.y, -1.0, 1.0)) * 0.31830989);
}

// The environment's light reflected towards v, as the Sample Viewer's getIBLRadianceGGX +
// getIBLRadianceLambertian: the specular lobe's directional albedo for Fresnel F0 (Karis' split sum with the
// Sample Viewer's roughness-dependent Fresnel) plus the multiple-scattering energy of Fdez-Aguera 2019, and
// the diffuse part weighted by what the lobe leaves, 1 - (FssEss + FmsEms) (Fdez-Aguera's k_D, which
// keeps a white furnace exactly white). c_diff and f0 as mesh.frag makes them (metallic mixed in).
vec3 ibl_radiance(vec3 n, vec3 v, float n_dot_v, vec3 c_diff, vec3 f0, float roughness) {
  vec3 specular = textureLod(u_ibl_specular, ibl_equirect_uv(reflect(-v, n)), roughness * u_ibl_max_lod).rgb;
  vec3 irradiance = texture(u_ibl_irradiance, ibl_equirect_uv(n)).rgb;
  vec2 ab = texture(u_ibl_brdf_lut, vec2(n_dot_v, roughness)).rg;
  float s = 1.0 - n_dot_v, s2 = s * s;
  vec3 k_s = f0 + (max(vec3(1.0 - roughness), f0) - f0) * (s2 * s2 * s);
  vec3 fss_ess = k_s * ab.x + ab.y;
  float ems = 1.0 - (ab.x + ab.y);
  vec3 f_avg = f0 + (1.0 - f0) / 21.0;
  vec3 f_ms_ems = ems * fss_ess * f_avg / (1.0 - f_avg * ems);
  vec3 f = fss_ess + f_ms_ems;
  return f * specular + (1.0 - f) * c_diff * irradiance;
}
