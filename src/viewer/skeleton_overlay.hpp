// The skeleton drawn over the mesh: a line from each joint to its nearest joint ancestor, a point per
// joint, and the joint's local axes (x red, y green, z blue); the picked joint is highlighted.
// Also the pick itself: the joint nearest a cursor position on screen.
#pragma once

#include "anim/pose.hpp"
#include "gpu/debug_lines.hpp"
#include "viewer/model_state.hpp"

#include <glm/glm.hpp>

namespace glskin::viewer {

// Appends the skeleton of `model` in `pose` to `lines` (which the caller cleared). `axis_length` is
// in world units; `selected` is an index into model.joint_nodes or -1. Allocates nothing once the
// lines' storage is warm.
void add_skeleton(const Model& model, const anim::Pose& pose, int selected, float axis_length, bool axes,
                  gpu::DebugLines& lines);

// The index into model.joint_nodes of the joint whose projected position is nearest (cursor_x,
// cursor_y) (pixels, origin top left) within `max_pixels`, or -1.
int pick_joint(const Model& model, const anim::Pose& pose, const glm::mat4& view_projection, int width,
               int height, float cursor_x, float cursor_y, float max_pixels);

}  // namespace glskin::viewer
