// The skinned renderer: draws one scene of an uploaded asset, in a given pose, into its Framebuffer.
#pragma once

#include "anim/pose.hpp"
#include "gpu/camera.hpp"
#include "gpu/environment_textures.hpp"
#include "gpu/framebuffer.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/gpu_asset.hpp"
#include "gpu/shading_options.hpp"
#include "gpu/skinning.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <map>
#include <string>

namespace glskin::gpu {

struct RenderOptions {
  int width = 640;
  int height = 480;
  uint32_t background = 0x30343c;  // sRGB 0xRRGGBB, written to the image as is
  // Clear to alpha 0 instead of the background: the framebuffer then holds premultiplied colour with
  // coverage in alpha (image::unpremultiply turns a read-back frame into straight alpha).
  bool transparent_background = false;
  bool cull_back_faces = true;  // doubleSided materials are never culled
  Skinning skinning = Skinning::Lbs;
  // KHR_node_visibility: per node, 0 = its mesh is not drawn (anim::AnimatedValues::visible, which already
  // hides a hidden node's subtree); null = every node drawn. Not owned.
  const std::vector<uint8_t>* visible = nullptr;
  // KHR_animation_pointer: this frame's materials and lights (anim::AnimatedValues), drawn instead of the
  // asset's own when non-null and as many as the asset's; null = the asset's. Not owned.
  const std::vector<scene::Material>* materials = nullptr;
  const std::vector<scene::Light>* lights = nullptr;
  ShadingOptions shading;
};

// Per-fragment colour (mesh.frag): the glTF 2.0 metallic-roughness BRDF (Appendix B) with all five
// material textures, lit by options.shading's lights (plus the scene's KHR_lights_punctual lights) and its
// environment (shaders/ibl.glsl, the HAS_IBL variants; uploaded once per environment),
// exposed, tone mapped and sRGB-encoded. Opaque and MASK draws first, then BLEND primitives sorted back
// to front by their centre's view depth, depth test on and depth writes off.
class Renderer {
 public:
  explicit Renderer(const GlApi& gl);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Builds the shaders (first call) and uploads the asset's meshes, textures and palette buffers,
  // replacing any previous asset. Returns "" or the reason.
  std::string upload(const scene::Asset& asset);

  // Draws every node of scene `scene` that has a mesh, with node world matrices and skin palettes
  // from `pose`, into framebuffer() (resized to options.width x height). The asset must be the one
  // uploaded. Leaves the multisampled framebuffer bound so DebugLines can draw on top. Returns "" or
  // the reason nothing was drawn (no upload, bad size). Allocates nothing once the size is stable.
  std::string draw(const scene::Asset& asset, int scene, const anim::Pose& pose, const Camera& camera,
                   const RenderOptions& options);
  // Writes `pose`'s skin palettes into their buffers, which draw() otherwise does first: a frame loop
  // that times the upload apart calls this, then draw() with the same, unchanged pose, which skips it.
  void upload_skins(const anim::Pose& pose);
  // upload_skins unless the palettes already hold `pose` (a pass before draw(), e.g. the ground's shadow).
  void ensure_skins(const anim::Pose& pose) {
    if (skins_uploaded_ != &pose) upload_skins(pose);
  }

  // A crowd (src/app/crowd.hpp): every instance's palettes in one array, instance-major,
  // `joints_per_instance` matrices per instance, skin s of an instance starting at skin_begin[s].
  // upload_crowd writes them into one buffer texture (grown when too small, else no allocation);
  // draw_crowd then draws like draw(), each skinned primitive once for all instances with
  // DrawElementsInstanced / DrawArraysInstanced: instance i reads its palettes at u_palette_base +
  // gl_InstanceID * u_instance_stride (unskinned primitives once, at their node).
  std::string upload_crowd(const std::vector<glm::mat4>& palettes);
  std::string draw_crowd(const scene::Asset& asset, int scene, const anim::Pose& pose, int instances,
                         int joints_per_instance, const std::vector<int>& skin_begin, const Camera& camera,
                         const RenderOptions& options);

  Framebuffer& framebuffer() { return framebuffer_; }
  const GpuAsset& gpu_asset() const { return gpu_asset_; }

 private:
  struct Crowd {
    int instances;
    int joints_per_instance;
    const std::vector<int>* skin_begin;
  };
  std::string build();
  std::string draw_scene(const scene::Asset& asset, int scene, const anim::Pose& pose, const Camera& camera,
                         const RenderOptions& options, const Crowd* crowd);
  void draw_primitive(const scene::Asset& asset, int node, size_t primitive, const anim::Pose& pose,
                      const RenderOptions& options, const Crowd* crowd);
  void set_material(const scene::Material& material);
  struct Program;
  std::string build_variant(uint32_t key, Program& out);
  // Binds the program variant `key` (building it the first time) and gives it this frame's uniforms.
  std::string use_variant(uint32_t key);
  uint32_t variant_key(const scene::Material& material, bool debug) const;
  void upload_frame_uniforms();
  void upload_ibl_uniforms();
  void set_lights(const scene::Asset& asset, const std::vector<scene::Light>& lights,
                  const std::vector<int>& nodes, const anim::Pose& pose, const ShadingOptions& shading);

  const GlApi& gl_;
  Framebuffer framebuffer_;
  GpuAsset gpu_asset_;
  GLuint program_ = 0;
  GLuint white_texture_ = 0;
  GpuPalette crowd_palette_;
  EnvironmentTextures environment_textures_;
  const anim::Pose* skins_uploaded_ = nullptr;  // upload_skins' pose, until the next draw
  // Blended primitives of the frame, (view depth, node, primitive): reused, no allocation once warm.
  struct BlendDraw {
    float depth;
    int node;
    size_t primitive;
  };
  std::vector<BlendDraw> blend_draws_;
  static constexpr int kMaxLights = 8;  // shaders/mesh.frag
  struct SlotLocations {
    GLint texcoord = -1, transform = -1;
  };
  struct Locations {
    GLint view_projection = -1, model = -1, normal_matrix = -1, skinned = -1, eight_influences = -1,
          palette = -1, skinning = -1, palette_base = -1, instance_stride = -1;
    GLint base_color_factor = -1, metallic_factor = -1, roughness_factor = -1, normal_scale = -1,
          occlusion_strength = -1, emissive = -1, unlit = -1, alpha_mode = -1, alpha_cutoff = -1;
    SlotLocations slots[5];
    GLint camera_position = -1, light_count = -1, directional_count = -1, point_end = -1, light_color = -1,
          light_position = -1, light_direction = -1, light_range = -1, light_cone = -1, ambient = -1;
    GLint exposure = -1, debug_view = -1;
    GLint ibl_max_lod = -1;
    GLint morph_targets = -1, morph_vertex_count = -1, morph_weights = -1, morph_index = -1, morph = -1;
  };
  // Fragment shader variants (#defines in shaders/mesh.frag): one per set of texture slots in use, with or
  // without the environment, per tone mapper.
  struct Program {
    GLuint id = 0;
    Locations loc;
    uint64_t frame = 0;  // the last frame whose uniforms it holds
  };
  std::map<uint32_t, Program> programs_;
  Program* current_ = nullptr;
  Locations* loc_ = nullptr;
  uint64_t frame_serial_ = 0;
  // This frame's uniforms, shared by every variant.
  struct FrameUniforms {
    glm::mat4 view_projection{1.0f};
    glm::vec3 eye{0.0f}, ambient{0.0f};
    GLint skinning = 0, tone_mapping = 0, debug_view = 0;
    float exposure = 1.0f;
    bool ibl = false;                  // an environment lights this frame (the HAS_IBL variants)
    PunctualLight lights[kMaxLights];  // gathered in scene order, before sorting by type
    int light_count = 0, directional_count = 0, point_end = 0;
    glm::vec3 light_color[kMaxLights], light_position[kMaxLights], light_direction[kMaxLights];
    float light_range[kMaxLights] = {};
    glm::vec2 light_cone[kMaxLights];
  } frame_;
};

}  // namespace glskin::gpu
