// Morph targets on the CPU: the displacements Σ weight_t · target_t, before any skinning.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace glskin::skin {

// positions = base + Σ w_t · target_t.positions (for each target with positions), normals likewise
// and renormalized (a zero normal stays zero), in the primitive's own space: the caller applies the
// node's world matrix. Targets beyond `morph_weights` and zero weights add nothing. `normals` may be
// null; it is resized to 0 when the primitive has no normals. Allocates nothing once the outputs'
// capacity suffices. (skin_primitive and skin_primitive_dqs call this for unskinned primitives.)
void morph_primitive(const scene::Primitive& prim, const std::vector<float>& morph_weights,
                     std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals);

// The vertices skinning starts from: the primitive's own arrays, or, when a target has a non-zero
// weight, morph_primitive's result in buffers owned by the calling thread (reused: no allocation once
// grown), valid until the thread's next call. `normals` is meaningful only when `with_normals`.
struct SkinSource {
  const glm::vec3* positions;
  const glm::vec3* normals;
};
SkinSource skin_source(const scene::Primitive& prim, const std::vector<float>& morph_weights,
                       bool with_normals);

}  // namespace glskin::skin
