// Bounds of a scene over an animation, for the automatic camera.
#pragma once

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

}  // namespace glskin::skin
