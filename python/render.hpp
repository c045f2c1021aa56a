// glskin.render(): one frame headless (EGL, else OSMesa) as an H×W×4 uint8 NumPy array, through the same
// renderer, camera choice and pose options as `glskin render --time T`.
#pragma once

#include "scene/asset.hpp"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace glskin::python {

// clip: an animation index or name, or -1 (the rest pose, already resolved by the caller); camera: as
// --camera ("auto", "EX,EY,EZ,TX,TY,TZ,FOVY" or a file camera N); pose_args: the CLI's pose options.
// With `annotations`, returns (image, dict): the frame's annotations as `glskin render --annotations`
// writes one frame of them ("camera", "joints", "bbox"; app/frame_annotation.hpp computes both), the joints
// also carrying their "node" and "name". Throws ValueError for bad options, RuntimeError when no GL context
// can be made.
pybind11::object render(const std::shared_ptr<const scene::Asset>& asset, int clip, float time, int width,
                        int height, const std::string& camera, const std::string& backend, bool annotations,
                        const pybind11::kwargs& pose_args);

}  // namespace glskin::python
