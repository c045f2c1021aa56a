#include "anim/ik/solvers.hpp"

namespace glskin::anim::ik::detail {

void ccd_sweep(ChainPose& pose, const Target& target) {
  const float tiny = 1e-9f * pose.scale();
  for (int i = pose.size() - 2; i >= 0; --i) {
    const glm::vec3 p = pose.position(i);
    glm::vec3 to_tip = pose.tip() - p, to_target = target.position - p;
    glm::vec3 axis(0.0f);
    if (pose.limit(i).kind == LimitKind::Hinge) {
      // A hinge can only turn in its plane: solve the projected problem.
      axis = pose.hinge_axis_world(i);
      to_tip = perpendicular(to_tip, axis);
      to_target = perpendicular(to_target, axis);
    }
    if (glm::length(to_tip) < tiny || glm::length(to_target) < tiny) continue;
    pose.rotate(i, rotation_between(to_tip, to_target, axis));
    pose.forward(i);
  }
}

}  // namespace glskin::anim::ik::detail
