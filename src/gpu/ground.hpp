// A ground under the model, for the viewer and headless renders: grid lines in the plane of the model's
// lowest point and the shadow of the main directional light on it, so foot sliding and jumps read at a
// glance. The shadow is a shadow map: the model's depth drawn from the light (gpu/shadow_pass.hpp: the
// Renderer's skinned vertex shader, morphs and visibility, no shading) with an orthographic camera around
// the model's bounds, which only the ground samples (the model does not shadow itself).
#pragma once

#include "anim/pose.hpp"
#include "gpu/camera.hpp"
#include "gpu/gl_api.hpp"
#include "gpu/renderer.hpp"
#include "gpu/shadow_pass.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <string>

namespace glskin::gpu {

struct GroundOptions {
  bool grid = true;
  bool shadow = true;
  // Where: the plane y = height (the lowest point of the model's bounds), centred under `center`, and
  // sized by `radius` (the bounds' half diagonal).
  float height = 0.0f;
  glm::vec3 center{0.0f};
  float radius = 1.0f;
};

// The placement for bounds [lo, hi] (as `render --camera auto` computes them): the plane at lo.y.
GroundOptions ground_for_bounds(const glm::vec3& lo, const glm::vec3& hi);

// World units between grid lines for a model of bounding radius `radius`: the 1-2-5 step nearest
// below radius / 4 (so a 1.8 m character gets 0.2 m lines, a major line every metre).
float grid_spacing(float radius);

// Half the ground quad's side: 4 radii, whole grid steps.
float ground_extent(float radius);

// The direction the main directional light travels (unit): the brightest directional light among those
// the Renderer lights the frame with (the file's, placed by their nodes, and the user's, as
// ShadingOptions says); straight down when there is none.
glm::vec3 main_light_direction(const scene::Asset& asset, const std::vector<int>& scene_nodes,
                               const anim::Pose& pose, const RenderOptions& options);

// The orthographic camera of the shadow map: looking along `light_direction` at the ground's centre,
// covering the model's bounding sphere and the ground around it at the image's `aspect`.
Camera shadow_camera(const glm::vec3& light_direction, const GroundOptions& ground, float aspect);

class Ground {
 public:
  explicit Ground(const GlApi& gl);
  ~Ground();
  Ground(const Ground&) = delete;
  Ground& operator=(const Ground&) = delete;

  // The shadow pass: draws the model's depth from the main light into a square map of its own
  // (gpu/shadow_pass.hpp), with the renderer's uploaded meshes and palettes. Call before the frame's
  // own draw (it leaves framebuffer 0 bound). Does nothing unless ground.shadow. Returns "" or the reason.
  std::string render_shadow_map(Renderer& renderer, const scene::Asset& asset, int scene,
                                const anim::Pose& pose, const RenderOptions& options,
                                const GroundOptions& ground);

  // Draws the grid and the shadow (from the last render_shadow_map) into the framebuffer that is bound
  // (after Renderer::draw: its multisampled one), depth-tested against the model, no depth writes.
  std::string draw(const glm::mat4& view_projection, const GroundOptions& ground);

  // The whole frame: shadow pass, the model, the ground; as Renderer::draw, it leaves the multisampled
  // framebuffer bound.
  std::string draw_frame(Renderer& renderer, const scene::Asset& asset, int scene, const anim::Pose& pose,
                         const Camera& camera, const RenderOptions& options, const GroundOptions& ground);

 private:
  std::string build();

  const GlApi& gl_;
  GLuint program_ = 0, vao_ = 0, quad_ = 0;
  ShadowPass shadow_pass_;
  bool shadow_valid_ = false;
  glm::mat4 light_view_projection_{1.0f};
  struct Locations {
    GLint view_projection = -1, center = -1, height = -1, extent = -1, spacing = -1, grid = -1, shadow = -1,
          light_view_projection = -1, shadow_map = -1, shadow_texel = -1, shadow_bias = -1;
  } loc_;
};

}  // namespace glskin::gpu
