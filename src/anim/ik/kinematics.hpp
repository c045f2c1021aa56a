// Internal: forward kinematics of one chain and joint rotations applied in world space, shared by
// every solver.
#pragma once

#include "anim/ik/ik.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace glskin::anim::ik::detail {

// A view of a chain inside a pose: local rotations in, world matrices out (in the workspace).
class ChainPose {
 public:
  ChainPose(const Chain& chain, std::vector<scene::Transform>& local, const glm::mat4& root_parent_world,
            Workspace& workspace);

  int size() const { return size_; }
  float length() const { return length_; }                           // sum of the world-space bone lengths
  float scale() const { return length_ > 1e-12f ? length_ : 1.0f; }  // for relative tolerances

  // world[i] = world[i - 1] · T R S of joint i, for i >= from.
  void forward(int from = 0);
  const glm::mat4& world(int i) const { return ws_.world[i]; }
  const glm::mat4& parent_world(int i) const { return i == 0 ? root_parent_ : ws_.world[i - 1]; }
  glm::vec3 position(int i) const { return glm::vec3(ws_.world[i][3]); }
  glm::vec3 tip() const { return position(size_ - 1); }
  glm::quat world_rotation(int i) const;  // the rotation part (orthonormalized 3×3) of world(i)

  glm::quat& rotation(int i) { return local_[chain_.nodes[i]].rotation; }
  const JointLimit& limit(int i) const;
  // The hinge axis of joint i in world space (for a hinge limit), from the current parent world.
  glm::vec3 hinge_axis_world(int i) const;

  // Turns joint i (and with it everything below) by the world-space rotation `delta` about the joint's
  // origin, then clamps joint i to its limit. world(j >= i) is stale until forward(i).
  void rotate(int i, const glm::quat& delta);
  void clamp(int i);

 private:
  const Chain& chain_;
  std::vector<scene::Transform>& local_;
  glm::mat4 root_parent_;
  Workspace& ws_;
  int size_;
  float length_ = 0.0f;
};

// Distance tip → target, and the angle between the tip's and the target's orientation.
struct Errors {
  float position = 0.0f;
  float angle = 0.0f;
};
Errors measure(const ChainPose& pose, const Target& target);
// |e| for e = (ΔP, k Δα): the norm the Jacobian methods reduce (the transpose step descends on it, so
// the step control and the stall rule must compare this, not |ΔP| + k |Δα|).
inline float task_error(const Errors& e, float orientation_scale) {
  return std::sqrt(e.position * e.position + orientation_scale * orientation_scale * e.angle * e.angle);
}

// The shortest rotation taking direction a to direction b (both non-zero); a half turn about an axis
// perpendicular to a (or about `preferred_axis` when it is) when they are opposite.
glm::quat rotation_between(const glm::vec3& a, const glm::vec3& b,
                           const glm::vec3& preferred_axis = glm::vec3(0.0f));
// (cos(θ/2), sin(θ/2) n) for a unit axis n.
glm::quat axis_angle(const glm::vec3& unit_axis, float angle);
// The rotation vector θ n of a unit quaternion (shortest: the sign with w >= 0).
glm::vec3 rotation_vector(const glm::quat& q);
// v / |v|, or `fallback` when v is (nearly) zero or not finite.
glm::vec3 unit_or(const glm::vec3& v, const glm::vec3& fallback);
// v without its component along the unit vector n.
inline glm::vec3 perpendicular(const glm::vec3& v, const glm::vec3& n) {
  return v - glm::dot(v, n) * n;
}

// Turns the chain about the root→tip line so its inner joints lean toward the pole (the swivel angle):
// the tip stays put. Joint 0 is clamped to its limit; when that makes the tip error worse the swivel is
// undone. Needs three joints or more.
void swivel_to_pole(ChainPose& pose, const Target& target, float tolerance);

// Turns the joints root first so every bone points along the unit direction `dir` (hinges turn as far as
// their plane allows): the straight chain, the answer for a target out of reach.
void straighten_toward(ChainPose& pose, const glm::vec3& dir);

// Sets the tip joint's world rotation to the target orientation (clamped to its limit).
void orient_tip(ChainPose& pose, const Target& target);

}  // namespace glskin::anim::ik::detail
