// --camera: "auto" (frame the whole animation) or "EX,EY,EZ,TX,TY,TZ,FOVY" (eye, target, vertical fov).
#pragma once

#include "app/pose_source.hpp"
#include "gpu/camera.hpp"
#include "scene/asset.hpp"

#include <string>

namespace glskin::app {

// Fills `camera` for an image of the given aspect (width / height). "auto" (or "") frames every mesh
// of `scene` over the whole of `animation` (skinned positions at 64 times), so nothing leaves the
// frame while the clip plays; when `poses` blends or solves IK, over its poses at (up to 64 of) the
// frame `times` instead, since no single clip describes them. Returns "" or the reason.
std::string camera_from_option(const std::string& text, const scene::Asset& asset, int scene, int animation,
                               PoseSource& poses, const std::vector<float>& times, float aspect,
                               gpu::Camera& camera);

}  // namespace glskin::app
