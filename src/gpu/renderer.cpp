#include "gpu/renderer.hpp"

#include "gpu/shader.hpp"
#include "gpu/shader_sources.hpp"
#include "gpu/uv_transform.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::gpu {
namespace {

// Fragment shader variant bits (variant_source).
constexpr uint32_t kVariantMetallicRoughness = 1, kVariantNormal = 2, kVariantOcclusion = 4,
                   kVariantEmissive = 8, kVariantDebug = 16, kVariantIbl = 32, kVariantPbrNeutral = 64,
                   kVariantAces = 128, kVariantUv0Only = 256;
constexpr GLint kBaseColorUnit = 0;
constexpr GLint kPaletteUnit = 1;
constexpr GLint kMorphUnit = 2;
constexpr GLint kMetallicRoughnessUnit = 3;
constexpr GLint kNormalUnit = 4;
constexpr GLint kOcclusionUnit = 5;
constexpr GLint kEmissiveUnit = 6;
constexpr GLint kIblSpecularUnit = 7;
constexpr GLint kIblLutUnit = 8;
constexpr GLint kIblIrradianceUnit = 9;
constexpr const char* kSlotNames[5] = {"u_base_color_slot", "u_metallic_roughness_slot", "u_normal_slot",
                                       "u_occlusion_slot", "u_emissive_slot"};

// The KHR_lights_punctual spot attenuation as (scale, offset): saturate(cos * scale + offset).
glm::vec2 spot_cone(float inner, float outer) {
  const float scale = 1.0f / std::max(0.001f, std::cos(inner) - std::cos(outer));
  return {scale, -std::cos(outer) * scale};
}
// glTF's default material (glTF 2.0, 3.9.6): white, opaque, single-sided.
const scene::Material kDefaultMaterial;

// This frame's materials and lights: the animated ones (KHR_animation_pointer) when the caller gives a
// full set, else the asset's own.
const std::vector<scene::Material>& frame_materials(const scene::Asset& asset, const RenderOptions& options) {
  return options.materials && options.materials->size() == asset.materials.size() ? *options.materials
                                                                                  : asset.materials;
}
const std::vector<scene::Light>& frame_lights(const scene::Asset& asset, const RenderOptions& options) {
  return options.lights && options.lights->size() == asset.lights.size() ? *options.lights : asset.lights;
}

}  // namespace

Renderer::Renderer(const GlApi& gl) : gl_(gl), framebuffer_(gl), gpu_asset_(gl), environment_textures_(gl) {}

Renderer::~Renderer() {
  gpu_asset_.release();
  release_palette(gl_, crowd_palette_);
  for (auto& [key, program] : programs_) gl_.DeleteProgram(program.id);
  if (white_texture_ != 0) gl_.DeleteTextures(1, &white_texture_);
}

namespace {

// The fragment shader with the features of `key` switched on by #defines after its #version line:
// llvmpipe runs every instruction of a shader under execution masks, so code for absent texture slots
// costs even when a uniform branch skips it; a variant without it does not.
std::string variant_source(uint32_t key) {
  std::string source = shaders::kMeshFrag;
  const size_t line_end = source.find('\n') + 1;
  std::string defines;
  if (key & kVariantMetallicRoughness) defines += "#define HAS_METALLIC_ROUGHNESS_TEXTURE\n";
  if (key & kVariantNormal) defines += "#define HAS_NORMAL_TEXTURE\n";
  if (key & kVariantOcclusion) defines += "#define HAS_OCCLUSION_TEXTURE\n";
  if (key & kVariantEmissive) defines += "#define HAS_EMISSIVE_TEXTURE\n";
  if (key & kVariantDebug) defines += "#define DEBUG_VIEW\n";
  if (key & kVariantUv0Only) defines += "#define UV0_ONLY\n";
  if (key & kVariantPbrNeutral) defines += "#define TONE_MAPPING_PBR_NEUTRAL\n";
  if (key & kVariantAces) defines += "#define TONE_MAPPING_ACES\n";
  if (key & kVariantIbl) defines += std::string("#define HAS_IBL\n") + shaders::kIblGlsl;
  return source.insert(line_end, defines);
}

// A slot that reads TEXCOORD_0 untransformed: its uv is the interpolated TEXCOORD_0 as it is (the identity
// matrix would give back the same floats, so skipping it changes no pixel).
bool reads_uv0_as_is(const scene::TextureRef& ref) {
  const scene::TextureTransform& t = ref.transform;
  const int texcoord = t.texcoord >= 0 ? t.texcoord : ref.texcoord;
  return texcoord == 0 && t.offset == glm::vec2(0.0f) && t.rotation == 0.0f && t.scale == glm::vec2(1.0f);
}

}  // namespace

uint32_t Renderer::variant_key(const scene::Material& m, bool debug) const {
  uint32_t key = debug ? kVariantDebug : 0u;
  // Most materials: every slot on TEXCOORD_0 without KHR_texture_transform, so the variant neither
  // interpolates TEXCOORD_1 nor multiplies by a slot's matrix per fragment.
  if (reads_uv0_as_is(m.base_color) && reads_uv0_as_is(m.metallic_roughness) && reads_uv0_as_is(m.normal) &&
      reads_uv0_as_is(m.occlusion) && reads_uv0_as_is(m.emissive))
    key |= kVariantUv0Only;
  if (gpu_asset_.texture(m.metallic_roughness.texture, false) != 0) key |= kVariantMetallicRoughness;
  if (gpu_asset_.texture(m.normal.texture, false) != 0) key |= kVariantNormal;
  if (gpu_asset_.texture(m.occlusion.texture, false) != 0) key |= kVariantOcclusion;
  if (gpu_asset_.texture(m.emissive.texture, true) != 0) key |= kVariantEmissive;
  if (frame_.ibl && !debug) key |= kVariantIbl;
  // The tone mapper is compiled in rather than chosen by a uniform: llvmpipe runs both sides of a branch
  // under masks, so every fragment paid for PBR Neutral and ACES whichever was asked for.
  if (!debug && frame_.tone_mapping == static_cast<GLint>(ToneMapping::PbrNeutral)) key |= kVariantPbrNeutral;
  if (!debug && frame_.tone_mapping == static_cast<GLint>(ToneMapping::Aces)) key |= kVariantAces;
  return key;
}

namespace {}  // namespace

std::string Renderer::build_variant(uint32_t key, Program& out) {
  ProgramSource source;
  source.vertex = shaders::kSkinVert;
  const std::string fragment = variant_source(key);
  source.fragment = fragment.c_str();
  GLuint program_ = 0;
  if (std::string error = build_program(gl_, source, program_); !error.empty())
    return "skin/mesh program: " + error;
  out.id = program_;
  Locations& loc_ = out.loc;
  loc_.view_projection = gl_.GetUniformLocation(program_, "u_view_projection");
  loc_.model = gl_.GetUniformLocation(program_, "u_model");
  loc_.normal_matrix = gl_.GetUniformLocation(program_, "u_normal_matrix");
  loc_.skinned = gl_.GetUniformLocation(program_, "u_skinned");
  loc_.eight_influences = gl_.GetUniformLocation(program_, "u_eight_influences");
  loc_.palette = gl_.GetUniformLocation(program_, "u_palette");
  loc_.skinning = gl_.GetUniformLocation(program_, "u_skinning");
  loc_.palette_base = gl_.GetUniformLocation(program_, "u_palette_base");
  loc_.instance_stride = gl_.GetUniformLocation(program_, "u_instance_stride");
  const auto uniform = [&](const char* name) { return gl_.GetUniformLocation(program_, name); };
  loc_.base_color_factor = uniform("u_base_color_factor");
  loc_.metallic_factor = uniform("u_metallic_factor");
  loc_.roughness_factor = uniform("u_roughness_factor");
  loc_.normal_scale = uniform("u_normal_scale");
  loc_.occlusion_strength = uniform("u_occlusion_strength");
  loc_.emissive = uniform("u_emissive");
  loc_.unlit = uniform("u_unlit");
  for (int i = 0; i < 5; ++i) {
    loc_.slots[i].texcoord = uniform((std::string(kSlotNames[i]) + ".texcoord").c_str());
    loc_.slots[i].transform = uniform((std::string(kSlotNames[i]) + ".transform").c_str());
  }
  loc_.camera_position = uniform("u_camera_position");
  loc_.light_count = uniform("u_light_count");
  loc_.directional_count = uniform("u_directional_count");
  loc_.point_end = uniform("u_point_end");
  loc_.light_color = uniform("u_light_color");
  loc_.light_position = uniform("u_light_position");
  loc_.light_direction = uniform("u_light_direction");
  loc_.light_range = uniform("u_light_range");
  loc_.light_cone = uniform("u_light_cone");
  loc_.ambient = uniform("u_ambient");
  loc_.exposure = uniform("u_exposure");
  loc_.debug_view = uniform("u_debug_view");
  loc_.ibl_max_lod = uniform("u_ibl_max_lod");
  loc_.alpha_mode = gl_.GetUniformLocation(program_, "u_alpha_mode");
  loc_.alpha_cutoff = gl_.GetUniformLocation(program_, "u_alpha_cutoff");
  loc_.morph_targets = gl_.GetUniformLocation(program_, "u_morph_targets");
  loc_.morph_vertex_count = gl_.GetUniformLocation(program_, "u_morph_vertex_count");
  loc_.morph_weights = gl_.GetUniformLocation(program_, "u_morph_weights");
  loc_.morph_index = gl_.GetUniformLocation(program_, "u_morph_index");
  loc_.morph = gl_.GetUniformLocation(program_, "u_morph");
  gl_.UseProgram(program_);
  gl_.Uniform1i(uniform("u_base_color_texture"), kBaseColorUnit);
  gl_.Uniform1i(uniform("u_metallic_roughness_texture"), kMetallicRoughnessUnit);
  gl_.Uniform1i(uniform("u_normal_texture"), kNormalUnit);
  gl_.Uniform1i(uniform("u_occlusion_texture"), kOcclusionUnit);
  gl_.Uniform1i(uniform("u_emissive_texture"), kEmissiveUnit);
  gl_.Uniform1i(uniform("u_ibl_specular"), kIblSpecularUnit);
  gl_.Uniform1i(uniform("u_ibl_brdf_lut"), kIblLutUnit);
  gl_.Uniform1i(uniform("u_ibl_irradiance"), kIblIrradianceUnit);
  gl_.Uniform1i(loc_.palette, kPaletteUnit);
  gl_.Uniform1i(loc_.morph, kMorphUnit);
  gl_.UseProgram(0);
  return "";
}

std::string Renderer::use_variant(uint32_t key) {
  auto it = programs_.find(key);
  if (it == programs_.end()) {
    Program program;
    if (std::string error = build_variant(key, program); !error.empty()) return error;
    it = programs_.emplace(key, program).first;
  }
  Program& program = it->second;
  if (current_ != &program) {
    gl_.UseProgram(program.id);
    current_ = &program;
    loc_ = &program.loc;
  }
  if (program.frame != frame_serial_) {
    program.frame = frame_serial_;
    upload_frame_uniforms();
  }
  return "";
}

std::string Renderer::build() {
  if (program_ != 0) return "";
  Program base;
  if (std::string error = build_variant(0, base); !error.empty()) return error;
  program_ = base.id;
  programs_.emplace(0u, base);

  // Materials without a texture sample this: sRGB 255 decodes to exactly 1.0.
  const uint8_t white[4] = {255, 255, 255, 255};
  gl_.GenTextures(1, &white_texture_);
  gl_.BindTexture(GL_TEXTURE_2D, white_texture_);
  gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 1, 1, 0, GL_RGBA, GL_UNSIGNED_BYTE, white);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  gl_.BindTexture(GL_TEXTURE_2D, 0);
  return "";
}

std::string Renderer::upload(const scene::Asset& asset) {
  if (std::string error = build(); !error.empty()) return error;
  return gpu_asset_.upload(asset);
}

std::string Renderer::draw(const scene::Asset& asset, int scene, const anim::Pose& pose, const Camera& camera,
                           const RenderOptions& options) {
  return draw_scene(asset, scene, pose, camera, options, nullptr);
}

void Renderer::upload_skins(const anim::Pose& pose) {
  const auto& palettes = gpu_asset_.palettes();
  for (size_t s = 0; s < palettes.size() && s < pose.palettes.size(); ++s)
    write_palette(gl_, palettes[s], pose.palettes[s]);
  skins_uploaded_ = &pose;
}

std::string Renderer::upload_crowd(const std::vector<glm::mat4>& palettes) {
  if (program_ == 0) return "upload_crowd before upload";
  if (static_cast<size_t>(crowd_palette_.capacity) < palettes.size()) {
    release_palette(gl_, crowd_palette_);
    if (std::string error = create_palette(gl_, static_cast<int>(palettes.size()), crowd_palette_);
        !error.empty())
      return "crowd palettes: " + error;
  }
  write_palette(gl_, crowd_palette_, palettes);
  return "";
}

std::string Renderer::draw_crowd(const scene::Asset& asset, int scene, const anim::Pose& pose, int instances,
                                 int joints_per_instance, const std::vector<int>& skin_begin,
                                 const Camera& camera, const RenderOptions& options) {
  if (static_cast<long long>(instances) * joints_per_instance > crowd_palette_.capacity)
    return "draw_crowd: upload_crowd holds fewer palettes than instances x joints";
  const Crowd crowd{instances, joints_per_instance, &skin_begin};
  return draw_scene(asset, scene, pose, camera, options, &crowd);
}

std::string Renderer::draw_scene(const scene::Asset& asset, int scene, const anim::Pose& pose,
                                 const Camera& camera, const RenderOptions& options, const Crowd* crowd) {
  if (program_ == 0) return "draw before upload";
  if (std::string error = framebuffer_.resize(options.width, options.height); !error.empty()) return error;
  framebuffer_.bind();
  const auto channel = [&](int shift) {
    return static_cast<float>((options.background >> shift) & 0xffu) / 255.0f;
  };
  if (options.transparent_background)
    gl_.ClearColor(0.0f, 0.0f, 0.0f, 0.0f);
  else
    gl_.ClearColor(channel(16), channel(8), channel(0), 1.0f);
  gl_.ClearDepth(1.0);
  gl_.DepthMask(GL_TRUE);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LESS);
  gl_.CullFace(GL_BACK);

  // Each skin's palette once per frame, before any draw reads it (unless upload_skins just did).
  if (crowd == nullptr && skins_uploaded_ != &pose) upload_skins(pose);
  skins_uploaded_ = nullptr;

  // Per-frame uniforms go to each program variant when the frame first uses it (use_variant).
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  const glm::mat4 view = camera.view();
  frame_.view_projection = camera.projection(aspect) * view;
  frame_.eye = glm::vec3(glm::inverse(view)[3]);
  frame_.skinning = options.skinning == Skinning::Dqs ? 1 : 0;
  const std::vector<int>& nodes = gpu_asset_.scene_nodes(scene);
  set_lights(asset, frame_lights(asset, options), nodes, pose, options.shading);
  frame_.ambient = glm::vec3(options.shading.ambient);
  frame_.exposure = std::exp2(options.shading.exposure_ev);
  frame_.tone_mapping = static_cast<GLint>(options.shading.tone_mapping);
  frame_.debug_view = static_cast<GLint>(options.shading.debug_view);
  frame_.ibl = options.shading.environment != nullptr && options.shading.debug_view == DebugView::None;
  if (frame_.ibl) {
    environment_textures_.use(options.shading.environment);  // uploads only a new environment
    environment_textures_.bind(kIblSpecularUnit, kIblLutUnit, kIblIrradianceUnit);
  }
  ++frame_serial_;
  current_ = nullptr;

  // Opaque and MASK primitives in scene order; BLEND ones collected with their centre's view depth.
  blend_draws_.clear();
  const std::vector<scene::Material>& materials = frame_materials(asset, options);
  const auto& meshes = gpu_asset_.meshes();
  for (int node_index : nodes) {
    if (node_index < 0 || node_index >= static_cast<int>(asset.nodes.size()))
      continue;  // not the uploaded asset
    if (options.visible && static_cast<size_t>(node_index) < options.visible->size() &&
        !(*options.visible)[static_cast<size_t>(node_index)])
      continue;  // hidden (KHR_node_visibility)
    const scene::Node& node = asset.nodes[static_cast<size_t>(node_index)];
    if (node.mesh < 0 || node.mesh >= static_cast<int>(meshes.size())) continue;
    const auto& primitives = meshes[static_cast<size_t>(node.mesh)];
    for (size_t p = 0; p < primitives.size(); ++p) {
      const GpuPrimitive& primitive = primitives[p];
      const bool blended =
          primitive.material >= 0 && primitive.material < static_cast<int>(materials.size()) &&
          materials[static_cast<size_t>(primitive.material)].alpha_mode == scene::AlphaMode::Blend;
      if (!blended) {
        draw_primitive(asset, node_index, p, pose, options, crowd);
        continue;
      }
      // A skinned primitive's centre is in bind space: its first joint's palette carries it along.
      glm::mat4 placed = node_index < static_cast<int>(pose.world.size())
                             ? pose.world[static_cast<size_t>(node_index)]
                             : glm::mat4(1.0f);
      if (primitive.has_joints && node.skin >= 0 && static_cast<size_t>(node.skin) < pose.palettes.size() &&
          !pose.palettes[static_cast<size_t>(node.skin)].empty())
        placed = pose.palettes[static_cast<size_t>(node.skin)][0];
      const float depth = (view * placed * glm::vec4(primitive.center, 1.0f)).z;  // -distance in front
      blend_draws_.push_back({depth, node_index, p});
    }
  }
  // Blended surfaces after the opaque ones, farthest first, testing depth without writing it.
  std::stable_sort(blend_draws_.begin(), blend_draws_.end(),
                   [](const BlendDraw& a, const BlendDraw& b) { return a.depth < b.depth; });
  gl_.Enable(GL_BLEND);
  // "over" for colour; alpha accumulates coverage (towards 1 over an opaque background; over a
  // transparent one the result is premultiplied colour with its coverage).
  gl_.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  gl_.DepthMask(GL_FALSE);
  for (const BlendDraw& d : blend_draws_) draw_primitive(asset, d.node, d.primitive, pose, options, crowd);
  gl_.DepthMask(GL_TRUE);
  gl_.Disable(GL_BLEND);

  gl_.FrontFace(GL_CCW);
  gl_.Disable(GL_CULL_FACE);
  gl_.BindVertexArray(0);
  gl_.UseProgram(0);
  return "";
}

void Renderer::set_lights(const scene::Asset& asset, const std::vector<scene::Light>& file_lights_now,
                          const std::vector<int>& nodes, const anim::Pose& pose,
                          const ShadingOptions& shading) {
  PunctualLight* lights = frame_.lights;
  int count = 0;
  const auto add = [&](const PunctualLight& light) {
    if (count < kMaxLights) lights[count++] = light;  // the first kMaxLights lights only
  };
  // The file's lights shine from their nodes along the node's -Z (KHR_lights_punctual), in scene order.
  bool file_lights = false;
  if (shading.file_lights) {
    for (int n : nodes) {
      if (n < 0 || static_cast<size_t>(n) >= asset.nodes.size()) continue;
      const int l = asset.nodes[static_cast<size_t>(n)].light;
      if (l < 0 || static_cast<size_t>(l) >= file_lights_now.size()) continue;
      const scene::Light& src = file_lights_now[static_cast<size_t>(l)];
      const glm::mat4 world =
          static_cast<size_t>(n) < pose.world.size() ? pose.world[static_cast<size_t>(n)] : glm::mat4(1.0f);
      PunctualLight light;
      light.type = src.type;
      light.color = src.color;
      light.intensity = src.intensity;
      light.position = glm::vec3(world[3]);
      light.direction = -glm::vec3(world[2]);
      light.range = src.range;
      light.inner_cone_angle = src.inner_cone_angle;
      light.outer_cone_angle = src.outer_cone_angle;
      add(light);
      file_lights = true;
    }
  }
  // The default key light steps aside for the file's own lights; lights the user gave never do.
  if (!(file_lights && shading.default_key_light))
    for (const PunctualLight& light : shading.lights) add(light);
  // Uniform order: directional, point, spot (mesh.frag runs the distance and cone code only past the
  // directional ones).
  int out = 0;
  for (scene::LightType type :
       {scene::LightType::Directional, scene::LightType::Point, scene::LightType::Spot}) {
    for (int i = 0; i < count; ++i) {
      const PunctualLight& light = lights[i];
      if (light.type != type) continue;
      frame_.light_color[out] = light.color * light.intensity;
      frame_.light_position[out] = light.position;
      const float length = glm::length(light.direction);
      frame_.light_direction[out] = length > 0.0f ? light.direction / length : glm::vec3(0, 0, -1);
      frame_.light_range[out] = light.range;
      frame_.light_cone[out] = spot_cone(light.inner_cone_angle, light.outer_cone_angle);
      ++out;
    }
    if (type == scene::LightType::Directional) frame_.directional_count = out;
    if (type == scene::LightType::Point) frame_.point_end = out;
  }
  frame_.light_count = out;
}

void Renderer::upload_frame_uniforms() {
  gl_.UniformMatrix4fv(loc_->view_projection, 1, GL_FALSE, glm::value_ptr(frame_.view_projection));
  gl_.Uniform3fv(loc_->camera_position, 1, glm::value_ptr(frame_.eye));
  gl_.Uniform1i(loc_->skinning, frame_.skinning);
  gl_.Uniform1i(loc_->palette_base, 0);
  gl_.Uniform1i(loc_->instance_stride, 0);
  gl_.Uniform3fv(loc_->ambient, 1, glm::value_ptr(frame_.ambient));
  gl_.Uniform1f(loc_->exposure, frame_.exposure);
  gl_.Uniform1i(loc_->debug_view, frame_.debug_view);
  if (frame_.ibl) upload_ibl_uniforms();
  const int count = frame_.light_count;
  gl_.Uniform1i(loc_->light_count, count);
  gl_.Uniform1i(loc_->directional_count, frame_.directional_count);
  gl_.Uniform1i(loc_->point_end, frame_.point_end);
  if (count == 0) return;
  gl_.Uniform3fv(loc_->light_color, count, glm::value_ptr(frame_.light_color[0]));
  gl_.Uniform3fv(loc_->light_position, count, glm::value_ptr(frame_.light_position[0]));
  gl_.Uniform3fv(loc_->light_direction, count, glm::value_ptr(frame_.light_direction[0]));
  gl_.Uniform1fv(loc_->light_range, count, frame_.light_range);
  gl_.Uniform2fv(loc_->light_cone, count, glm::value_ptr(frame_.light_cone[0]));
}

void Renderer::upload_ibl_uniforms() {
  const PrefilteredEnvironment& env = *environment_textures_.environment();
  gl_.Uniform1f(loc_->ibl_max_lod, static_cast<float>(env.specular.size() - 1));
}

void Renderer::set_material(const scene::Material& material) {
  gl_.Uniform4fv(loc_->base_color_factor, 1, glm::value_ptr(material.base_color_factor));
  gl_.Uniform1f(loc_->metallic_factor, material.metallic_factor);
  gl_.Uniform1f(loc_->roughness_factor, material.roughness_factor);
  gl_.Uniform1f(loc_->normal_scale, material.normal.scale);
  gl_.Uniform1f(loc_->occlusion_strength, material.occlusion.texture >= 0 ? material.occlusion.scale : 0.0f);
  const glm::vec3 emissive = material.emissive_factor * material.emissive_strength;
  gl_.Uniform3fv(loc_->emissive, 1, glm::value_ptr(emissive));
  gl_.Uniform1i(loc_->unlit, material.unlit ? 1 : 0);
  gl_.Uniform1i(loc_->alpha_mode, static_cast<GLint>(material.alpha_mode));
  gl_.Uniform1f(loc_->alpha_cutoff, material.alpha_cutoff);

  const scene::TextureRef* refs[5] = {&material.base_color, &material.metallic_roughness, &material.normal,
                                      &material.occlusion, &material.emissive};
  const GLint units[5] = {kBaseColorUnit, kMetallicRoughnessUnit, kNormalUnit, kOcclusionUnit, kEmissiveUnit};
  const bool srgb[5] = {true, false, false, false, true};
  for (int i = 0; i < 5; ++i) {
    const scene::TextureRef& ref = *refs[i];
    const GLuint texture = gpu_asset_.texture(ref.texture, srgb[i]);
    gl_.ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(units[i]));
    // A missing texture samples white: sRGB 255 decodes to exactly 1.0, a neutral factor in every slot.
    gl_.BindTexture(GL_TEXTURE_2D, texture != 0 ? texture : white_texture_);
    const int texcoord = ref.transform.texcoord >= 0 ? ref.transform.texcoord : ref.texcoord;
    gl_.Uniform1i(loc_->slots[i].texcoord, texcoord);
    const glm::mat3 transform = uv_transform(ref.transform);
    gl_.UniformMatrix3fv(loc_->slots[i].transform, 1, GL_FALSE, glm::value_ptr(transform));
  }
  gl_.ActiveTexture(GL_TEXTURE0);
}

void Renderer::draw_primitive(const scene::Asset& asset, int node_index, size_t primitive_index,
                              const anim::Pose& pose, const RenderOptions& options, const Crowd* crowd) {
  const scene::Node& node = asset.nodes[static_cast<size_t>(node_index)];
  const auto& meshes = gpu_asset_.meshes();
  const glm::mat4 world = node_index < static_cast<int>(pose.world.size())
                              ? pose.world[static_cast<size_t>(node_index)]
                              : glm::mat4(1.0f);
  const auto& palettes = gpu_asset_.palettes();
  const bool skin_ready = node.skin >= 0 && node.skin < static_cast<int>(palettes.size());
  const std::vector<scene::Material>& materials = frame_materials(asset, options);

  {
    const GpuPrimitive& primitive = meshes[static_cast<size_t>(node.mesh)][primitive_index];
    if (primitive.count == 0) return;
    const bool has_material =
        primitive.material >= 0 && primitive.material < static_cast<int>(materials.size());
    const scene::Material& material =
        has_material ? materials[static_cast<size_t>(primitive.material)] : kDefaultMaterial;
    const bool skinned = skin_ready && primitive.has_joints;
    if (!use_variant(variant_key(material, options.shading.debug_view != DebugView::None)).empty()) return;

    // A mirroring transform (negative determinant) reverses the winding on screen: flip the front
    // face so back-face culling still removes the back (glTF 2.0, 3.7.4). Skinned draws take the sign
    // of the first joint's palette matrix, a whole-skin property for any sane rig.
    float det = glm::determinant(glm::mat3(world));
    if (skinned && static_cast<size_t>(node.skin) < pose.palettes.size() &&
        !pose.palettes[static_cast<size_t>(node.skin)].empty()) {
      det = glm::determinant(glm::mat3(pose.palettes[static_cast<size_t>(node.skin)][0]));
    }
    gl_.FrontFace(det < 0.0f ? GL_CW : GL_CCW);
    if (options.cull_back_faces && !material.double_sided) {
      gl_.Enable(GL_CULL_FACE);
    } else {
      gl_.Disable(GL_CULL_FACE);
    }

    gl_.UniformMatrix4fv(loc_->model, 1, GL_FALSE, glm::value_ptr(world));
    const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(world)));
    gl_.UniformMatrix3fv(loc_->normal_matrix, 1, GL_FALSE, glm::value_ptr(normal_matrix));
    gl_.Uniform1i(loc_->skinned, skinned ? 1 : 0);
    gl_.Uniform1i(loc_->eight_influences, skinned && primitive.has_joints1 ? 1 : 0);
    set_material(material);
    gl_.ActiveTexture(GL_TEXTURE0 + kPaletteUnit);
    const bool in_crowd = crowd != nullptr && skinned;
    gl_.BindTexture(GL_TEXTURE_BUFFER, in_crowd  ? crowd_palette_.texture
                                       : skinned ? palettes[static_cast<size_t>(node.skin)].texture
                                                 : 0);
    // The pose's weights for this node (node.weights or mesh.weights, animated); none = no morphing.
    const std::vector<float>* weights = node_index < static_cast<int>(pose.morph_weights.size())
                                            ? &pose.morph_weights[static_cast<size_t>(node_index)]
                                            : nullptr;
    const int available =
        weights != nullptr ? std::min(static_cast<int>(weights->size()), primitive.morph_targets) : 0;
    MorphSelection morph;
    select_morph_targets(available > 0 ? weights->data() : nullptr, available, morph);
    const int targets = morph.count;
    gl_.Uniform1i(loc_->morph_targets, targets);
    if (targets > 0) {
      gl_.Uniform1i(loc_->morph_vertex_count, primitive.morph_vertex_count);
      gl_.Uniform1iv(loc_->morph_index, targets, morph.index);
      gl_.Uniform1fv(loc_->morph_weights, targets, morph.weight);
    }
    gl_.ActiveTexture(GL_TEXTURE0 + kMorphUnit);
    gl_.BindTexture(GL_TEXTURE_BUFFER, targets > 0 ? primitive.morph_texture : 0);
    gl_.ActiveTexture(GL_TEXTURE0);

    gl_.BindVertexArray(primitive.vao);
    if (in_crowd) {
      // One instanced draw per primitive: instance i reads its palette at
      // skin_begin[skin] + i * joints_per_instance (skin.vert, gl_InstanceID * u_instance_stride).
      const int skin_offset =
          static_cast<size_t>(node.skin) < crowd->skin_begin->size() ? (*crowd->skin_begin)[node.skin] : 0;
      gl_.Uniform1i(loc_->palette_base, skin_offset);
      gl_.Uniform1i(loc_->instance_stride, crowd->joints_per_instance);
      if (primitive.indexed)
        gl_.DrawElementsInstanced(primitive.mode, primitive.count, GL_UNSIGNED_INT, nullptr,
                                  crowd->instances);
      else
        gl_.DrawArraysInstanced(primitive.mode, 0, primitive.count, crowd->instances);
      gl_.Uniform1i(loc_->palette_base, 0);
      gl_.Uniform1i(loc_->instance_stride, 0);
    } else if (primitive.indexed) {
      gl_.DrawElements(primitive.mode, primitive.count, GL_UNSIGNED_INT, nullptr);
    } else {
      gl_.DrawArrays(primitive.mode, 0, primitive.count);
    }
  }
}

}  // namespace glskin::gpu
