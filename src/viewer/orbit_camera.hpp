// The viewer's camera: orbit about a target, pan, zoom; frame-all as `glskin render --camera auto`.
//
// It keeps a gpu::Camera as its state (not yaw/pitch/distance), so a frame-all camera is bit for bit
// the one the headless renderer uses and a `view --no-ui` screenshot can match `render` exactly.
#pragma once

#include "gpu/camera.hpp"

#include <glm/glm.hpp>

namespace glskin::viewer {

class OrbitCamera {
 public:
  // Frames the box [lo, hi] exactly as gpu::frame_bounds does, and remembers the box's bounding
  // sphere so near/far follow the model whatever its size.
  void frame(const glm::vec3& lo, const glm::vec3& hi, float aspect);

  // Turns the eye about the target: yaw about +Y, pitch about the camera's right axis (kept short of
  // the poles so +Y stays a valid up). Radians.
  void orbit(float yaw, float pitch);
  // Moves eye and target in the view plane by a fraction of the view height at the target (dx
  // right, dy up), so a drag across the window moves the model across the window at any zoom.
  void pan(float dx, float dy);
  // Multiplies the eye–target distance by `factor` (< 1 moves closer), clamped to a range relative
  // to the model's size.
  void zoom(float factor);

  const gpu::Camera& camera() const { return camera_; }
  float distance() const;

 private:
  void update_clip_planes();

  gpu::Camera camera_;
  glm::vec3 centre_{0.0f};
  float radius_ = 1.0f;
};

// Where the ray through `ndc` (normalized device coordinates, x right, y up, in [-1, 1]) meets the
// plane through `point` that faces the camera: a point dragged with the cursor keeps its depth. The
// point itself when the ray runs along the plane.
glm::vec3 drag_in_view_plane(const gpu::Camera& camera, float aspect, const glm::vec2& ndc,
                             const glm::vec3& point);

}  // namespace glskin::viewer
