#include "viewer/orbit_camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace glskin::viewer {
namespace {
constexpr float kMaxPitch = 1.55f;  // radians from the horizon, just short of straight up or down
}

void OrbitCamera::frame(const glm::vec3& lo, const glm::vec3& hi, float aspect) {
  camera_ = gpu::frame_bounds(lo, hi, aspect);
  centre_ = camera_.target;
  const bool ordered = lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z;
  radius_ = ordered ? 0.5f * glm::length(hi - lo) : 1.0f;
  if (!(radius_ > 1e-6f) || !std::isfinite(radius_)) radius_ = 1.0f;
}

float OrbitCamera::distance() const {
  return glm::length(camera_.eye - camera_.target);
}

void OrbitCamera::orbit(float yaw, float pitch) {
  const glm::vec3 offset = camera_.eye - camera_.target;
  const float d = glm::length(offset);
  if (!(d > 0.0f)) return;
  const float current_pitch = std::asin(std::clamp(offset.y / d, -1.0f, 1.0f));
  const float current_yaw = std::atan2(offset.x, offset.z);
  const float new_pitch = std::clamp(current_pitch + pitch, -kMaxPitch, kMaxPitch);
  const float new_yaw = current_yaw + yaw;
  const glm::vec3 to_eye(std::cos(new_pitch) * std::sin(new_yaw), std::sin(new_pitch),
                         std::cos(new_pitch) * std::cos(new_yaw));
  camera_.eye = camera_.target + d * to_eye;
  update_clip_planes();
}

void OrbitCamera::pan(float dx, float dy) {
  const glm::vec3 forward = glm::normalize(camera_.target - camera_.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, camera_.up));
  const glm::vec3 up = glm::cross(right, forward);
  const float view_height = 2.0f * distance() * std::tan(0.5f * glm::radians(camera_.fov_y_degrees));
  const glm::vec3 move = view_height * (dx * right + dy * up);
  camera_.eye += move;
  camera_.target += move;
  update_clip_planes();
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0.0f)) return;
  const glm::vec3 offset = camera_.eye - camera_.target;
  const float d = glm::length(offset);
  const float new_d = std::clamp(d * factor, 1e-3f * radius_, 1e3f * radius_);
  camera_.eye = camera_.target + offset * (new_d / d);
  update_clip_planes();
}

void OrbitCamera::update_clip_planes() {
  // The model's bounding sphere (with frame_bounds' 1.5 margin) as seen from the eye; from inside the
  // sphere near shrinks to far / 1e4, which keeps 24-bit depth usable for any model scale.
  const float to_centre = glm::length(centre_ - camera_.eye);
  const float margin = 1.5f * radius_;
  camera_.z_far = to_centre + margin;
  camera_.z_near = std::max(to_centre - margin, camera_.z_far * 1e-4f);
}

glm::vec3 drag_in_view_plane(const gpu::Camera& camera, float aspect, const glm::vec2& ndc,
                             const glm::vec3& point) {
  const glm::mat4 inverse = glm::inverse(camera.projection(aspect) * camera.view());
  const glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 from = glm::vec3(a) / a.w, dir = glm::vec3(b) / b.w - from;
  const glm::vec3 normal = glm::normalize(camera.target - camera.eye);
  const float along = glm::dot(dir, normal);
  if (!(std::fabs(along) > 1e-12f)) return point;
  const float t = glm::dot(point - from, normal) / along;
  return std::isfinite(t) ? from + t * dir : point;
}

}  // namespace glskin::viewer
