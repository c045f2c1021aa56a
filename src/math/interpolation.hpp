#pragma once
// Piecewise-linear interpolation through keys (the simplest keyframe interpolation of the lecture).
#include <span>

#include <glm/vec3.hpp>

namespace glskin::math {

// Value at time t of the polyline through (times[i], values[i]); times ascending, same sizes, not empty.
// Before the first key and after the last the end values hold (clamping).
glm::vec3 lerp_keys(std::span<const float> times, std::span<const glm::vec3> values, float t);

}  // namespace glskin::math
