#include "anim/ik/solvers.hpp"

#include <algorithm>
#include <cmath>

namespace glskin::anim::ik::detail {

namespace {

// The interior angle at b of the triangle a, b, c.
float interior_angle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 u = unit_or(a - b, glm::vec3(0.0f)), v = unit_or(c - b, glm::vec3(0.0f));
  return std::acos(std::clamp(glm::dot(u, v), -1.0f, 1.0f));
}

}  // namespace

void two_bone_solve(ChainPose& pose, const Target& target) {
  const glm::vec3 a = pose.position(0), b = pose.position(1), c = pose.position(2);
  const float l1 = glm::length(b - a), l2 = glm::length(c - b);
  const float d = glm::length(target.position - a);

  if (l1 > 1e-9f && l2 > 1e-9f) {
    // Law of cosines: d² = l1² + l2² - 2 l1 l2 cos β, β the interior angle at the middle joint, with d
    // clamped to what the chain can span (|l1 - l2| folded, l1 + l2 straight).
    const float dc = std::clamp(d, std::abs(l1 - l2), l1 + l2);
    const float beta = std::acos(std::clamp((l1 * l1 + l2 * l2 - dc * dc) / (2.0f * l1 * l2), -1.0f, 1.0f));
    const float beta0 = interior_angle(a, b, c);
    // Turning c - b by +φ about k = (a - b) × (c - b) opens the angle at b.
    const glm::vec3 normal = glm::cross(a - b, c - b);
    if (pose.limit(1).kind == LimitKind::Hinge) {
      const glm::vec3 k = pose.hinge_axis_world(1);
      const float side = glm::dot(k, normal);
      const glm::quat start = pose.rotation(1);
      if (std::abs(side) > 1e-6f * l1 * l2) {
        pose.rotate(1, axis_angle(k, side > 0.0f ? beta - beta0 : beta0 - beta));
      } else {
        // Straight (or bent off the hinge plane): either sense gives the angle; take the one the
        // limit lets through.
        float best_miss = 1e30f;
        glm::quat best = start;
        for (float sense : {1.0f, -1.0f}) {
          pose.rotation(1) = start;
          pose.rotate(1, axis_angle(k, sense * (beta - beta0)));
          pose.forward(1);
          const float miss = std::abs(interior_angle(a, pose.position(1), pose.position(2)) - beta);
          if (miss < best_miss) best_miss = miss, best = pose.rotation(1);
        }
        pose.rotation(1) = best;
      }
    } else {
      glm::vec3 k = unit_or(normal, glm::vec3(0.0f));
      if (k == glm::vec3(0.0f) && target.has_pole) k = unit_or(glm::cross(a - b, target.pole - b), k);
      if (k == glm::vec3(0.0f)) {
        const glm::vec3 bone = unit_or(a - b, glm::vec3(0, 1, 0));
        k = glm::normalize(
            glm::cross(bone, std::abs(bone.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
      }
      pose.rotate(1, axis_angle(k, beta - beta0));
    }
    pose.forward(1);
  }

  // Aim: the shortest rotation of the root taking its tip onto the line to the target.
  if (d > 1e-9f) {
    pose.rotate(0, rotation_between(pose.tip() - a, target.position - a));
    pose.forward(0);
  }
  swivel_to_pole(pose, target, 1e-6f * pose.scale());
}

}  // namespace glskin::anim::ik::detail
