#include "anim/ik/solvers.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace glskin::anim::ik::detail {

namespace {

float wrap_pi(float angle) {
  return std::remainder(angle, 2.0f * std::numbers::pi_v<float>);
}

}  // namespace

void two_bone_solve(ChainPose& pose, const Target& target) {
  const glm::vec3 a = pose.position(0), b = pose.position(1), c = pose.position(2);
  const float l1 = glm::length(b - a), l2 = glm::length(c - b);
  const float d = glm::length(target.position - a);

  if (l1 > 1e-9f && l2 > 1e-9f) {
    // The middle joint turns about an axis k, the hinge axis or else the current bend normal
    // (a - b) × (c - b), until the tip is at the target's distance d from the root (clamped to what the
    // chain spans, |l1 - l2| folded to l1 + l2 straight). With u = a - b and p = c - b split along k and
    // across it, turning p by θ about k gives the law of cosines in the plane across k:
    //   |a - c|² = |u∥ - p∥|² + |u⊥|² + |p⊥|² - 2 |u⊥| |p⊥| cos θ,   θ = angle from u⊥ to p⊥.
    // For a ball joint (k ⟂ both bones) it is the triangle's d² = l1² + l2² - 2 l1 l2 cos β; for a
    // hinge it is exact whatever the hinge's tilt against the bones.
    const bool hinge = pose.limit(1).kind == LimitKind::Hinge;
    const glm::vec3 u = a - b, p = c - b;
    glm::vec3 k = hinge ? pose.hinge_axis_world(1) : unit_or(glm::cross(u, p), glm::vec3(0.0f));
    if (k == glm::vec3(0.0f) && target.has_pole) k = unit_or(glm::cross(u, target.pole - b), k);
    if (k == glm::vec3(0.0f)) {  // straight, no pole: any bend axis; the swivel below picks the plane
      const glm::vec3 bone = unit_or(u, glm::vec3(0, 1, 0));
      k = glm::normalize(glm::cross(bone, std::abs(bone.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0)));
    }
    const glm::vec3 u_across = perpendicular(u, k), p_across = perpendicular(p, k);
    const float along = glm::dot(u - p, k);
    const float ru = glm::length(u_across), rp = glm::length(p_across);
    if (ru > 1e-9f * l1 && rp > 1e-9f * l2) {
      const float dc = std::clamp(d, std::abs(l1 - l2), l1 + l2);
      const float cos_theta =
          std::clamp((along * along + ru * ru + rp * rp - dc * dc) / (2.0f * ru * rp), -1.0f, 1.0f);
      const float theta = std::acos(cos_theta);
      const float theta0 =
          std::atan2(glm::dot(k, glm::cross(u_across, p_across)), glm::dot(u_across, p_across));
      // Both ±θ give the distance; keep the one the limit lets through, else the smaller turn (which
      // keeps the current bend side).
      const glm::quat start = pose.rotation(1);
      glm::quat best = start;
      float best_miss = 1e30f, best_turn = 1e30f;
      for (float sense : {1.0f, -1.0f}) {
        const float turn = wrap_pi(sense * theta - theta0);
        pose.rotation(1) = start;
        pose.rotate(1, axis_angle(k, turn));
        pose.forward(1);
        const float miss = std::abs(glm::length(pose.tip() - a) - dc);
        const bool better = miss < best_miss - 1e-6f * (l1 + l2) ||
                            (miss <= best_miss + 1e-6f * (l1 + l2) && std::abs(turn) < best_turn);
        if (better) best = pose.rotation(1), best_miss = miss, best_turn = std::abs(turn);
      }
      pose.rotation(1) = best;
      pose.forward(1);
    }
  }

  // Aim: the shortest rotation of the root taking its tip onto the line to the target.
  if (d > 1e-9f) {
    pose.rotate(0, rotation_between(pose.tip() - a, target.position - a));
    pose.forward(0);
  }
  swivel_to_pole(pose, target, 1e-6f * pose.scale());
}

}  // namespace glskin::anim::ik::detail
