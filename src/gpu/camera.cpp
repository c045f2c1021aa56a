#include "gpu/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::gpu {

glm::mat4 Camera::view() const {
  return has_view_matrix ? view_matrix : glm::lookAt(eye, target, up);
}

glm::mat4 Camera::projection(float aspect) const {
  const float a = aspect > 0.0f ? aspect : 1.0f;
  if (orthographic)
    return glm::ortho(-half_height * a, half_height * a, -half_height, half_height, z_near, z_far);
  if (z_far == 0.0f) return glm::infinitePerspective(glm::radians(fov_y_degrees), a, z_near);
  return glm::perspective(glm::radians(fov_y_degrees), a, z_near, z_far);
}

Camera camera_from_gltf(const scene::Camera& lens, const glm::mat4& world) {
  Camera camera;
  const glm::vec3 position(world[3]);
  glm::vec3 x(world[0]), y(world[1]);
  const float x_length = glm::length(x);
  y -= glm::dot(y, x) / (x_length * x_length) * x;  // Gram–Schmidt: Y loses its X part
  const float y_length = glm::length(y);
  glm::mat3 axes(1.0f);
  if (std::isfinite(x_length) && std::isfinite(y_length) && x_length > 1e-12f &&
      y_length > 1e-6f * x_length) {
    x /= x_length;
    y /= y_length;
    axes = glm::mat3(x, y, glm::cross(x, y));  // right-handed even if the node mirrors
  }
  glm::mat4 rigid(axes);
  rigid[3] = glm::vec4(position, 1.0f);
  camera.has_view_matrix = true;
  camera.view_matrix = glm::inverse(rigid);
  camera.eye = position;
  camera.target = position - axes[2];
  camera.up = axes[1];
  camera.z_near = lens.znear;
  camera.z_far = lens.zfar;
  if (lens.perspective) {
    camera.fov_y_degrees = glm::degrees(lens.yfov);
  } else {
    camera.orthographic = true;
    camera.half_height = lens.ymag;
  }
  return camera;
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
