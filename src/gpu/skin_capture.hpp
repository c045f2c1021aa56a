// Runs skin.vert on one primitive with a given palette and reads the skinned world positions back
// through transform feedback: the GPU half of the GPU-vs-CPU skinning comparison.
#pragma once

#include "gpu/gl_api.hpp"
#include "gpu/skinning.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace glskin::gpu {

// One output per vertex of `primitive` (indices ignored), in vertex order: palette-blended
// (sum of w_i * palette[j_i] over JOINTS_0, and JOINTS_1 when present) * morphed position
// (position + sum_t morph_weights[t] * target_t over the targets select_morph_targets picks), or `model` *
// position when the primitive has no joints. `normals`, when given, receives the transformed (unnormalized)
// normals; a primitive without normals gets zero normals here (flat normals need unshared vertices). Needs a
// current context; returns "" or the reason. `method` Dqs runs skin.vert's dual quaternion path (normals then
// come out rotated, unit length when the input normal is). `tangents`, when given, receives v_world_tangent:
// xyz transformed like a surface direction (unnormalized), w the handedness after skinning (flipped by a
// mirroring blend); a primitive without TANGENT gets the shader's default (0, 0, 0, 1). Builds and frees its
// own GL objects: a test tool, not a per-frame path.
std::string capture_skinned_positions(const GlApi& gl, const scene::Primitive& primitive,
                                      const std::vector<glm::mat4>& palette, std::vector<glm::vec3>& out,
                                      std::vector<glm::vec3>* normals = nullptr,
                                      const glm::mat4& model = glm::mat4(1.0f),
                                      const std::vector<float>& morph_weights = {},
                                      Skinning method = Skinning::Lbs,
                                      std::vector<glm::vec4>* tangents = nullptr);

}  // namespace glskin::gpu
