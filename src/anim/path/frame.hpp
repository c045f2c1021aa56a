#pragma once
// A moving frame along a path: where the object is and how it is turned.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace glskin::anim::path {

// tangent, normal, binormal are orthonormal and right-handed (tangent × normal = binormal). For Frenet
// and rotation-minimizing frames they are T, N, B of the curve; for the other orientation modes they
// are the object's axes. orientation maps the object's local axes onto them: local +X → normal,
// +Y → binormal, +Z → tangent (so a glTF model, which faces +Z, looks along the tangent).
struct Frame {
  glm::vec3 position{0.0f};
  glm::vec3 tangent{0.0f, 0.0f, 1.0f};
  glm::vec3 normal{1.0f, 0.0f, 0.0f};
  glm::vec3 binormal{0.0f, 1.0f, 0.0f};
  glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
};

// Fills orientation from tangent, normal, binormal.
void update_orientation(Frame& frame);

// A frame from an orientation: the axes are its images of +Z, +X, +Y.
Frame frame_from_orientation(const glm::vec3& position, const glm::quat& orientation);

}  // namespace glskin::anim::path
