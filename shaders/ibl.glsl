// Image-based lighting for shaders/mesh.frag (inserted into its HAS_IBL variant by the renderer, after
// the #version line): the Khronos glTF Sample Viewer's split-sum IBL (ibl.glsl there, "getIBLRadianceGGX"
// and "getIBLGGXFresnel" with its multiple-scattering term), with the diffuse light from 9 spherical
// harmonics instead of a filtered cube map. Cheap on purpose: two texture reads per fragment.

uniform sampler2D u_ibl_specular;  // equirectangular, level i prefiltered for roughness i / u_ibl_max_lod
uniform sampler2D u_ibl_brdf_lut;  // (n.v, roughness) -> (A, B): DFG = F0 A + B
uniform float u_ibl_max_lod;
uniform vec3 u_ibl_sh[9];  // E(n) / pi = sum c_i p_i(n) (src/gpu/environment_sh.cpp)

// src/gpu/environment.cpp equirect_uv: u = atan(x, -z) / 2pi + 0.5, v = acos(y) / pi.
vec2 ibl_equirect_uv(vec3 d) {
  return vec2(atan(d.x, -d.z) * 0.15915494 + 0.5, acos(clamp(d.y, -1.0, 1.0)) * 0.31830989);
}

vec3 ibl_diffuse_light(vec3 n) {
  return u_ibl_sh[0] + u_ibl_sh[1] * n.y + u_ibl_sh[2] * n.z + u_ibl_sh[3] * n.x + u_ibl_sh[4] * (n.x * n.y) +
         u_ibl_sh[5] * (n.y * n.z) + u_ibl_sh[6] * (3.0 * n.z * n.z - 1.0) + u_ibl_sh[7] * (n.x * n.z) +
         u_ibl_sh[8] * (n.x * n.x - n.y * n.y);
}

// The directional albedo of the specular lobe with Fresnel F0, single scattering (Karis' split sum with
// the Sample Viewer's roughness-dependent Fresnel) plus Fdez-Aguera's multiple-scattering energy.
vec3 ibl_ggx_fresnel(vec2 ab, float fc, float roughness, vec3 f0) {
  vec3 k_s = f0 + (max(vec3(1.0 - roughness), f0) - f0) * fc;
  vec3 fss_ess = k_s * ab.x + ab.y;
  float ems = 1.0 - (ab.x + ab.y);
  vec3 f_avg = f0 + (1.0 - f0) / 21.0;
  return fss_ess + ems * fss_ess * f_avg / (1.0 - f_avg * ems);
}

// The environment's light reflected towards v: mix(dielectric, metal, metallic) as the Sample Viewer's
// metallic-roughness path (the dielectric's diffuse and specular mixed by its Fresnel, F0 = 0.04).
vec3 ibl_radiance(vec3 n, vec3 v, float n_dot_v, vec3 base, float metallic, float roughness) {
  vec3 specular = textureLod(u_ibl_specular, ibl_equirect_uv(reflect(-v, n)), roughness * u_ibl_max_lod).rgb;
  vec2 ab = texture(u_ibl_brdf_lut, vec2(n_dot_v, roughness)).rg;
  float s = 1.0 - n_dot_v, s2 = s * s, fc = s2 * s2 * s;
  vec3 dielectric = mix(ibl_diffuse_light(n) * base, specular, ibl_ggx_fresnel(ab, fc, roughness, vec3(0.04)));
  vec3 metal = ibl_ggx_fresnel(ab, fc, roughness, base) * specular;
  return mix(dielectric, metal, metallic);
}
