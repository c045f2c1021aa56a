// Additive layers: a pose's difference to a reference pose, added onto another pose with a weight.
#pragma once

#include "scene/asset.hpp"

#include <cstdint>
#include <span>

namespace glskin::anim {

// What an additive clip is measured against.
enum class AdditiveReference : uint8_t {
  FirstFrame,  // the clip itself at its first key (a breathing or a nod clip that starts neutral)
  RestPose,    // the nodes' rest TRS
};

// delta = reference⁻¹ ∘ pose per node, per channel (ozz-animation's additive animation builder):
//   Δt = t - t_ref,  Δq = q_ref⁻¹ · q,  Δs = s / s_ref (a zero reference scale component gives 1).
// Sizes: min of the three spans.
void make_additive_delta(std::span<const scene::Transform> pose, std::span<const scene::Transform> reference,
                         std::span<scene::Transform> delta);

// base ∘ delta^w per node, w = weight·mask[j] (empty mask: weight everywhere; past its end: 0):
//   t += w·Δt,  q = q · nlerp(identity, Δq, w) (Δq on identity's side of the sphere first),
//   s *= mix(1, Δs, w).
// With base = reference and w = 1 this reproduces the pose the delta was made from. w = 0 changes
// nothing; w may exceed 1 (exaggerates) or be negative (subtracts).
void add_layer(std::span<scene::Transform> base, std::span<const scene::Transform> delta, float weight,
               std::span<const float> mask = {});

}  // namespace glskin::anim
