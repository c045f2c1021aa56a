#include "demo/layout.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::demo {
namespace {
// Narrow enough that a 3D panel's depth barely changes its size, wide enough to keep depth precision.
constexpr float kFovDegrees = 12.0f;
}  // namespace

gpu::Camera camera_for_rect(const glm::vec2& min, const glm::vec2& max, float aspect, float margin) {
  const glm::vec2 centre = 0.5f * (min + max);
  const glm::vec2 half = 0.5f * (max - min) * (1.0f + 2.0f * margin);
  const float half_height = std::max(half.y, half.x / std::max(aspect, 1e-3f));
  const float distance = half_height / std::tan(glm::radians(kFovDegrees) * 0.5f);
  gpu::Camera camera;
  camera.eye = glm::vec3(centre, distance);
  camera.target = glm::vec3(centre, 0.0f);
  camera.up = glm::vec3(0, 1, 0);
  camera.fov_y_degrees = kFovDegrees;
  // Content stays within a few units of z = 0.
  const float depth = std::max(half.x, half.y) + 2.0f;
  camera.z_near = std::max(0.1f, distance - depth);
  camera.z_far = distance + depth;
  return camera;
}

glm::vec2 grid_cell_centre(int column, int row, const glm::vec2& cell) {
  return {(static_cast<float>(column) + 0.5f) * cell.x, -(static_cast<float>(row) + 0.5f) * cell.y};
}

glm::mat4 tilt(float down_degrees, float turn_degrees) {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), glm::radians(turn_degrees), glm::vec3(0, 1, 0));
  const glm::mat4 down = glm::rotate(glm::mat4(1.0f), glm::radians(down_degrees), glm::vec3(1, 0, 0));
  return down * turn;
}

}  // namespace glskin::demo
