// The id pass behind `render --id-mask`: which primitive covers each pixel of the frame just drawn.
//
// Ids are never blended or averaged: the colour frame's 4x MSAA resolve would mix two ids into a third,
// so this pass draws single-sampled into its own RGBA8 + depth24 framebuffer of the same size, and a
// pixel holds the id of the nearest surface covering its centre (the colour frame's pixel grid; an edge
// pixel that the colour frame shows partly covered has an id exactly when its centre is covered). It
// uses skin.vert, the colour pass's own vertex shader, with the palettes Renderer::draw wrote for the
// frame, so the surfaces are where the colour pass put them; culling and KHR_node_visibility follow
// the renderer, and alpha decides coverage as shaders/id.frag says (MASK: the cutoff; BLEND: any alpha
// an 8-bit image can show; blended surfaces write depth here, so the nearest one owns the pixel).
//
// Id = 1 + the primitive's draw index: the mesh primitives of the scene's nodes in scene order (as
// draws() lists them, hidden ones included so ids do not change from frame to frame); 0 = background.
#pragma once

#include "anim/pose.hpp"
#include "gpu/camera.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"
#include "scene/asset.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace glskin::gpu {

struct IdDraw {
  int node = -1, mesh = -1, primitive = -1;
};

// The (node, mesh, primitive) of every id of `scene`: entry i has id i + 1.
std::vector<IdDraw> id_draws(const scene::Asset& asset, int scene);

class IdPass {
 public:
  explicit IdPass(const GlApi& gl) : gl_(gl) {}
  ~IdPass();
  IdPass(const IdPass&) = delete;
  IdPass& operator=(const IdPass&) = delete;

  // Draws `asset` (uploaded to `renderer`, which has just drawn this frame with the same pose, camera
  // and options) and reads the ids into `ids` (rows top to bottom, width x height). Returns "" or the
  // reason. Allocates nothing once the size is stable.
  std::string draw(const Renderer& renderer, const scene::Asset& asset, int scene, const anim::Pose& pose,
                   const Camera& camera, const RenderOptions& options, std::vector<uint32_t>& ids);

 private:
  std::string build();
  std::string resize(int width, int height);

  const GlApi& gl_;
  GLuint program_ = 0, white_texture_ = 0;
  GLuint fbo_ = 0, color_ = 0, depth_ = 0;
  int width_ = 0, height_ = 0;
  std::vector<uint8_t> rgba_;  // GL's rows
  struct Locations {
    GLint view_projection = -1, model = -1, normal_matrix = -1, skinned = -1, eight_influences = -1,
          skinning = -1, palette_base = -1, instance_stride = -1, morph_targets = -1, morph_vertex_count = -1,
          morph_index = -1, morph_weights = -1, base_color_factor = -1, texcoord = -1, transform = -1,
          alpha_mode = -1, alpha_cutoff = -1, id = -1;
  } loc_;
};

}  // namespace glskin::gpu
