// Click-to-pick a primitive: the CPU skins each visible primitive of the scene (as the GPU does: LBS or
// DQS, morph weights), projects its triangles to the view and keeps the nearest one under the cursor.
// Runs on a click only, so its allocations are outside the per-frame path.
#pragma once

#include "anim/pose.hpp"
#include "gpu/skinning.hpp"
#include "scene/asset.hpp"
#include "viewer/material_info.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace glskin::viewer {

// `pixel_x/y`: in the view's pixels, y down, (0, 0) the top-left corner of a width x height view.
// `visible`: per node (KHR_node_visibility), null = all. Returns node -1 when no triangle is under it.
PickedPrimitive pick_primitive(const scene::Asset& asset, int scene, const anim::Pose& pose,
                               gpu::Skinning skinning, const glm::mat4& view_projection, int width,
                               int height, float pixel_x, float pixel_y, const std::vector<uint8_t>* visible);

}  // namespace glskin::viewer
