#include "gpu/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::gpu {

glm::mat4 Camera::view() const {
  return glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fov_y_degrees), aspect > 0.0f ? aspect : 1.0f, z_near, z_far);
}

Camera frame_bounds(const glm::vec3& min, const glm::vec3& max, float aspect) {
  constexpr float kYawDegrees = 25.0f;
  constexpr float kPitchDegrees = 15.0f;
  Camera camera;
  glm::vec3 center(0.0f);
  float radius = 1.0f;
  const bool ordered = min.x <= max.x && min.y <= max.y && min.z <= max.z;  // false for NaN too
  if (ordered && std::isfinite(glm::length(max - min))) {
    center = 0.5f * (min + max);
    radius = 0.5f * glm::length(max - min);
    if (!(radius > 1e-6f)) radius = 1.0f;
  }
  const float yaw = glm::radians(kYawDegrees);
  const float pitch = glm::radians(kPitchDegrees);
  const glm::vec3 to_eye(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));

  // A sphere of radius r seen from distance d fills a half-angle asin(r / d): fit the smaller of the
  // vertical and horizontal half-fovs, tan(h) = tan(v) * aspect.
  const float half_v = 0.5f * glm::radians(camera.fov_y_degrees);
  const float half_h = std::atan(std::tan(half_v) * (aspect > 0.0f ? aspect : 1.0f));
  const float distance = radius / std::sin(std::min(half_v, half_h));

  camera.target = center;
  camera.eye = center + distance * to_eye;
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  camera.z_near = std::max(distance - 1.5f * radius, 0.01f * radius);
  camera.z_far = distance + 1.5f * radius;
  return camera;
}

}  // namespace glskin::gpu
