// Joint limits for IK: a hinge (one axis, an angle range) and a cone with a twist range, both via the
// swing-twist decomposition. Every solver clamps each joint to its limit after each step.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <numbers>

namespace glskin::anim::ik {

enum class LimitKind : uint8_t { None, Hinge, ConeTwist };

// A limit constrains the joint's rotation relative to a reference orientation (usually its rest
// rotation): local rotation = reference · r, and r is what is limited. `axis` is in r's frame, the
// joint's own local frame: the hinge axis, or for a cone the twist axis (the bone's direction, i.e.
// the child's translation direction, +Y in most glTF rigs). Angles in radians.
struct JointLimit {
  LimitKind kind = LimitKind::None;
  glm::quat reference{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  float min_angle = -std::numbers::pi_v<float>;  // hinge: r = rotation(axis, θ), θ in [min, max]
  float max_angle = std::numbers::pi_v<float>;
  float cone_angle = std::numbers::pi_v<float>;  // cone: the swing's angle is at most this, in [0, π]
  float min_twist = -std::numbers::pi_v<float>;  // cone: the twist about axis, in [min, max]
  float max_twist = std::numbers::pi_v<float>;
};

JointLimit hinge_limit(const glm::quat& reference, const glm::vec3& axis, float min_angle, float max_angle);
JointLimit cone_twist_limit(const glm::quat& reference, const glm::vec3& twist_axis, float cone_angle,
                            float min_twist, float max_twist);

// Swing-twist decomposition q = swing · twist: twist is the rotation about the unit `axis` (the
// projection of q's vector part onto the axis, renormalized), swing rotates about an axis
// perpendicular to it. When q is a half turn about a perpendicular axis the twist is undefined and
// taken as the identity.
struct SwingTwist {
  glm::quat swing{1.0f, 0.0f, 0.0f, 0.0f};
  glm::quat twist{1.0f, 0.0f, 0.0f, 0.0f};
};
SwingTwist swing_twist(const glm::quat& q, const glm::vec3& axis);

// The signed angle, in (-π, π], of a rotation about `axis` (the twist part of swing_twist).
float twist_angle(const glm::quat& twist, const glm::vec3& axis);

// The nearest rotation the limit allows (the identity of kind None returns `local_rotation` unchanged,
// normalized). Angles outside a range go to the bound that is nearer around the circle.
glm::quat clamp_to_limit(const JointLimit& limit, const glm::quat& local_rotation);

// Whether `local_rotation` obeys the limit within `epsilon` radians.
bool satisfies_limit(const JointLimit& limit, const glm::quat& local_rotation, float epsilon = 1e-4f);

}  // namespace glskin::anim::ik
