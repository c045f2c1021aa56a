// The depth-only pass behind the ground's shadow (gpu/ground.hpp): the model as the main light sees it,
// into a square depth texture of its own, single-sampled, with no colour attachment.
//
// It draws with skin.vert, the colour pass's vertex shader, and the palettes and morph weights of the
// frame, so the caster is where the colour pass puts it; KHR_node_visibility hides a node here too.
// The fragment shader (shaders/shadow.frag) does nothing but MASK's cutoff: opaque and MASK primitives
// cast, BLEND ones do not (the colour pass draws them without depth writes, and so did the shadow pass
// before this one). Faces are not culled, so open and thin meshes cast from either side. Only the ground
// receives the shadow and the ground is not drawn here, so acne cannot arise; the ground's depth bias
// (ground.cpp) keeps its own surface out of its shadow.
#pragma once

#include "anim/pose.hpp"
#include "gpu/camera.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <string>

namespace glskin::gpu {

class ShadowPass {
 public:
  // Texels a side: a shadow on the ground a quarter of the model's size still spans ~100 of them, and a
  // depth-only 1024^2 costs llvmpipe less than the colour frame it replaced (4x MSAA, full shading).
  static constexpr int kSize = 1024;

  explicit ShadowPass(const GlApi& gl) : gl_(gl) {}
  ~ShadowPass();
  ShadowPass(const ShadowPass&) = delete;
  ShadowPass& operator=(const ShadowPass&) = delete;

  // Draws `asset` (uploaded to `renderer`) in `pose` with `view_projection` into the depth texture,
  // writing the pose's palettes first unless the renderer already holds them. Leaves framebuffer 0
  // bound. Returns "" or the reason. Allocates nothing after the first call.
  std::string draw(Renderer& renderer, const scene::Asset& asset, int scene, const anim::Pose& pose,
                   const glm::mat4& view_projection, const RenderOptions& options);

  // GL_DEPTH_COMPONENT24, kSize x kSize, compared as a sampler2DShadow (GL_LEQUAL, bilinear PCF).
  GLuint depth_texture() const { return depth_; }

 private:
  std::string build();

  const GlApi& gl_;
  GLuint program_ = 0, white_texture_ = 0, fbo_ = 0, depth_ = 0;
  struct Locations {
    GLint view_projection = -1, model = -1, normal_matrix = -1, skinned = -1, eight_influences = -1,
          skinning = -1, palette_base = -1, instance_stride = -1, morph_targets = -1, morph_vertex_count = -1,
          morph_index = -1, morph_weights = -1, base_color_factor = -1, texcoord = -1, transform = -1,
          alpha_mask = -1, alpha_cutoff = -1;
  } loc_;
};

}  // namespace glskin::gpu
