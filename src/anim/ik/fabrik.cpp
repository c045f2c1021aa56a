#include "anim/ik/solvers.hpp"

namespace glskin::anim::ik::detail {

void fabrik_pass(ChainPose& pose, const Target& target, Workspace& ws) {
  const int n = pose.size();
  std::vector<glm::vec3>& p = ws.points;
  std::vector<float>& len = ws.lengths;
  float total = 0.0f;
  for (int i = 0; i < n; ++i) p[i] = pose.position(i);
  for (int i = 0; i + 1 < n; ++i) total += len[i] = glm::length(p[i + 1] - p[i]);
  const glm::vec3 root = p[0];
  // A zero-length direction (two joints on one point) keeps the bone's current direction.
  auto bone = [&](int i) { return unit_or(pose.position(i + 1) - pose.position(i), glm::vec3(0, 1, 0)); };

  if (glm::length(target.position - root) >= total) {
    // Out of reach: the straight chain pointing at the target.
    const glm::vec3 dir = unit_or(target.position - root, bone(0));
    for (int i = 0; i + 1 < n; ++i) p[i + 1] = p[i] + len[i] * dir;
  } else {
    p[n - 1] = target.position;  // forward reaching: from the tip at the target back to the root
    for (int i = n - 2; i >= 0; --i) p[i] = p[i + 1] + len[i] * unit_or(p[i] - p[i + 1], -bone(i));
    p[0] = root;  // backward reaching: from the root at its place out to the tip
    for (int i = 0; i + 1 < n; ++i) p[i + 1] = p[i] + len[i] * unit_or(p[i + 1] - p[i], bone(i));
  }

  // The rotations that put each joint's child where the pass placed it, root first.
  for (int i = 0; i + 1 < n; ++i) {
    const glm::vec3 at = pose.position(i);
    glm::vec3 now = pose.position(i + 1) - at, want = p[i + 1] - at;
    glm::vec3 axis(0.0f);
    if (pose.limit(i).kind == LimitKind::Hinge) {
      axis = pose.hinge_axis_world(i);
      now = perpendicular(now, axis);
      want = perpendicular(want, axis);
    }
    pose.rotate(i, rotation_between(now, want, axis));
    pose.forward(i);
  }
}

}  // namespace glskin::anim::ik::detail
