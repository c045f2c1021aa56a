// Linear blend skinning on the CPU: the reference for tests and the `pose` command.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace glskin::skin {

// World-space positions Σ w_i · palette[j_i] · v over JOINTS_0/WEIGHTS_0 (and JOINTS_1/WEIGHTS_1
// when present); normals through the inverse-transpose of the blended matrix, renormalized. Morph
// targets (displacements Σ weight_t · target_t) are applied first when the primitive has targets.
// An influence whose joint is outside the palette contributes nothing (as the spec's sum over
// valid joints). A primitive without JOINTS_0/WEIGHTS_0 comes back morphed but untransformed (the
// caller applies its node's world matrix). `normals` may be null; it is resized to 0 when the
// primitive has no normals. Outputs are resized, which allocates nothing once capacity suffices.
void skin_primitive(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                    const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                    std::vector<glm::vec3>* normals);

}  // namespace glskin::skin
