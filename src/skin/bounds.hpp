// Bounds of a scene over an animation, for the automatic camera.
#pragma once

#include "anim/pose.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

namespace glskin::skin {

// Axis-aligned bounds of every mesh in scene `scene` over animation `animation`, sampled at
// `samples` times spread evenly over [start, duration] (both ends included; one sample = start).
// Skinned primitives are skinned (world space through the joints); others are morphed and moved by
// their node's world matrix. Animation -1 (or out of range) = the rest pose. Returns false when there
// is nothing to bound (no such scene, no mesh, no finite vertex). Needs scene::compute_hierarchy.
bool animated_bounds(const scene::Asset& asset, int scene, int animation, int samples, glm::vec3& min_out,
                     glm::vec3& max_out);

// Grows [lo, hi] by every finite mesh vertex of scene `scene` in one evaluated `pose` (skinned as
// above). Returns true when it added any vertex. For poses that no single clip gives (blends, IK).
bool extend_bounds(const scene::Asset& asset, int scene, const anim::Pose& pose, glm::vec3& lo,
                   glm::vec3& hi);

}  // namespace glskin::skin
