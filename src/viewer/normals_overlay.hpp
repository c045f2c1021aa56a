// Vertex normals as short lines, from CPU skinning (skin::skin_primitive or skin_primitive_dqs, as
// the view draws) of the current pose: the GPU keeps its skinned normals in the vertex shader, and
// the CPU reference gives the same formula.
#pragma once

#include "anim/pose.hpp"
#include "gpu/debug_lines.hpp"
#include "gpu/skinning.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace glskin::viewer {

class NormalsOverlay {
 public:
  // Appends a line of `length` world units along each vertex normal of every mesh node in scene
  // `scene`, at most `max_lines` in all (big meshes are thinned evenly). Reuses its buffers.
  void add(const scene::Asset& asset, int scene, const anim::Pose& pose, gpu::Skinning skinning, float length,
           size_t max_lines, gpu::DebugLines& lines);

 private:
  void add_node(const scene::Asset& asset, int node, const anim::Pose& pose, gpu::Skinning skinning,
                float length, size_t stride, gpu::DebugLines& lines, int depth);

  std::vector<glm::vec3> positions_;
  std::vector<glm::vec3> normals_;
  std::vector<glm::mat4> identity_palette_;
  std::vector<float> no_weights_;
};

}  // namespace glskin::viewer
