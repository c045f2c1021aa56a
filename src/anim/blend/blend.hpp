// Weighted blending of local poses (TRS per node, never matrices: a lerp of matrices shears).
#pragma once

#include "scene/asset.hpp"

#include <span>

namespace glskin::anim {

// A layer whose effective weight at a joint is at most this is skipped there (ozz-animation's
// BlendingJob threshold): it saves the work and keeps a (1, 0) blend exactly the first pose.
inline constexpr float kBlendThreshold = 1e-4f;

struct BlendLayer {
  std::span<const scene::Transform> pose;  // one TRS per node; shorter = absent at the nodes past its end
  float weight = 0.0f;                     // >= 0; negative or NaN counts as 0
  std::span<const float> joint_weights;    // empty: every node at `weight`; else per node (a mask),
                                           // multiplied in; nodes past its end count as 0
};

// N-way blend, weights normalized per joint: translation and scale are Σwᵢxᵢ / Σwᵢ; rotation is the
// normalized weighted sum of the quaternions, each flipped into the hemisphere of the running sum
// first (q and -q are one rotation; without the flip they would cancel). A joint where exactly one
// layer counts gets that layer's TRS bit for bit; a joint where none does keeps what `out` held
// (so fill `out` with the rest pose, or a base pose, first). out.size() decides the joint count.
void blend_poses(std::span<const BlendLayer> layers, std::span<scene::Transform> out,
                 float threshold = kBlendThreshold);

// Partial blending as an override: base[j] moves towards layer[j] by weight·mask[j] (clamped to
// [0, 1]): lerp for translation and scale, normalized lerp on the short arc for rotation. A joint at
// 0 is left exactly as it was, a joint at 1 becomes the layer's exactly. Empty mask: every joint.
void blend_over(std::span<scene::Transform> base, std::span<const scene::Transform> layer, float weight,
                std::span<const float> mask = {});

}  // namespace glskin::anim
