// The demos' 2D layout: everything sits near the plane z = 0 in panels, seen straight on by an almost
// orthographic camera (a narrow field of view from far away), so side-by-side panels look alike.
// 3D content is turned inside its panel (tilt) rather than by moving the camera.
#pragma once

#include "gpu/camera.hpp"

#include <glm/glm.hpp>

namespace glskin::demo {

// A camera on +Z looking at the centre of [min, max] (in the XY plane) that shows the whole rectangle
// in an image of the given aspect (width / height), with `margin` (a fraction) around it.
gpu::Camera camera_for_rect(const glm::vec2& min, const glm::vec2& max, float aspect, float margin = 0.04f);

// The cell (column, row) of a grid of columns x rows cells of size cell, with row 0 at the top and
// the grid's top-left corner at the origin: returns the cell's centre.
glm::vec2 grid_cell_centre(int column, int row, const glm::vec2& cell);

// A rotation that shows content from above and from the side: `down` degrees about +X (tilting its
// top towards the viewer), after `turn` degrees about +Y.
glm::mat4 tilt(float down_degrees, float turn_degrees);

}  // namespace glskin::demo
