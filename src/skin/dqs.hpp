// Dual-quaternion skinning on the CPU: the reference for the shader's DQS path and for tests.
#pragma once

#include "math/dual_quat.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace glskin::skin {

// A palette matrix counts as rigid when its upper 3×3 is a rotation within kRigidTolerance:
// |cᵢ·cⱼ − δᵢⱼ| ≤ 2·kRigidTolerance for the columns (so a column length differs from 1 by at most
// ~kRigidTolerance, and shear is as small) and det > 0 (no mirroring). shaders/skin.vert uses the same rule.
constexpr float kRigidTolerance = 1e-4f;
bool is_rigid(const glm::mat4& m);

// The palette as unit dual quaternions (math::dual_quat_from_mat4), and which entries are rigid.
// Non-rigid entries get the identity; they are never blended (see skin_primitive_dqs).
void dual_quat_palette(const std::vector<glm::mat4>& palette, std::vector<math::DualQuat>& out,
                       std::vector<uint8_t>& rigid);

// Dual quaternion linear blending (Kavan, Collins, Žára, O'Sullivan 2008, "Geometric skinning with
// approximate dual quaternion blending"): q̂ = Σ wᵢ sᵢ q̂ᵢ / ‖Σ wᵢ sᵢ q̂ᵢ‖ with sᵢ = −1 when
// q_r,ᵢ · q_r,first < 0 (antipodality: q̂ and −q̂ are one transform), "first" being the first influence
// with a non-zero weight (a zero-weight joint's sign must not decide). Positions and normals are
// transformed by the blended rigid motion (normals by its rotation alone), after morph targets.
//
// Scale: a dual quaternion has none. A vertex any of whose non-zero-weight joints has a non-rigid
// palette matrix (is_rigid false: scale beyond 1e-4, shear, mirroring) is skinned by linear blending
// instead (as skin_primitive), so scaled rigs still deform as their authors saw them; the shader does
// the same per vertex. Joints outside the palette contribute nothing, as in LBS. Same contract as
// skin_primitive otherwise (morphing, unskinned primitives, resizing, `normals` may be null).
void skin_primitive_dqs(const scene::Primitive& prim, const std::vector<glm::mat4>& palette,
                        const std::vector<float>& morph_weights, std::vector<glm::vec3>& positions,
                        std::vector<glm::vec3>* normals);

}  // namespace glskin::skin
