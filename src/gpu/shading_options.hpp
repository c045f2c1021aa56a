// How surfaces are lit and turned into display values: lights, ambient, exposure, tone mapping and
// debug views. Plain values, parsed by the commands (`render --light ...`) and handed to the Renderer
// inside RenderOptions; the renderer adds the file's KHR_lights_punctual lights when asked.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace glskin::gpu {

struct PrefilteredEnvironment;  // gpu/environment.hpp

enum class ToneMapping : uint8_t { None, PbrNeutral, Aces };

// The order is the shader's u_debug_view (shaders/mesh.frag).
enum class DebugView : uint8_t {
  None,
  BaseColor,
  GeometryNormal,
  MappedNormal,
  Tangent,
  Metallic,
  Roughness,
  Occlusion,
  Emissive,
  Uv0,
  Alpha
};

// A punctual light in world space, in KHR_lights_punctual's units: directional lights in lux
// (lm/m^2), point and spot lights in candela. Same units as three.js r155+ (BRDF_Lambert = c / pi,
// radiance = colour * intensity * n.l), so the same numbers light a model the same in both.
struct PunctualLight {
  scene::LightType type = scene::LightType::Directional;
  glm::vec3 color{1.0f};  // linear
  float intensity = 1.0f;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // the way the light travels (normalized by the renderer)
  float range = 0.0f;                      // 0 = infinite
  float inner_cone_angle = 0.0f;
  float outer_cone_angle = 0.7853982f;
};

struct ShadingOptions {
  // Lights given by the user. The default is one white directional key light from the upper front
  // right; `default_key_light` says it is the default, which the file's own lights replace.
  std::vector<PunctualLight> lights{PunctualLight{scene::LightType::Directional, glm::vec3(1.0f), 2.5f,
                                                  glm::vec3(0.0f), glm::vec3(-0.35f, -0.6f, -0.72f)}};
  bool default_key_light = true;
  bool file_lights = true;   // add the scene's KHR_lights_punctual lights, placed by their nodes
  float ambient = 0.6f;      // constant irradiance, white (three.js AmbientLight intensity)
  float exposure_ev = 0.0f;  // linear colour x 2^EV before tone mapping
  ToneMapping tone_mapping = ToneMapping::None;
  DebugView debug_view = DebugView::None;
  // Image-based lighting (gpu/environment.hpp), shared between jobs and frames; null = none. The commands
  // default to the studio (app/environment_option.hpp); a RenderOptions made in code has none.
  std::shared_ptr<const PrefilteredEnvironment> environment;
};

// Option parsers for the commands; each returns "" or what is wrong with `text`.
// "DX,DY,DZ[,I]": a directional light shining from direction (DX, DY, DZ) towards the origin (the
// direction towards the light, as three.js's DirectionalLight position), intensity I (default 2.5).
std::string parse_light(const std::string& text, PunctualLight& out);
std::string parse_tone_mapping(const std::string& text, ToneMapping& out);
std::string parse_debug_view(const std::string& text, DebugView& out);
// The debug view names, "|" separated, for help texts.
std::string debug_view_names();

}  // namespace glskin::gpu
