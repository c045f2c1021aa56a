// The arm of the ik demo: a planar chain of equal bones built as a small scene::Asset, its target's
// figure-eight path, and one solve from the rest pose. No GL; the tests check the picture's claims on it.
#pragma once

#include "anim/ik/ik.hpp"
#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace glskin::demo {

constexpr float kIkDuration = 4.0f;  // one loop of the target's path, seconds
constexpr float kIkReach = 2.4f;     // the arm's length, whatever its number of bones

// The target at `time`: a figure-eight in front of the arm's root (in the panel's plane z = 0, the
// root at kIkRoot), looping every kIkDuration seconds, always within reach.
glm::vec3 ik_target_path(float time);
inline const glm::vec3 kIkRoot(-1.1f, -0.8f, 0.0f);

struct IkSolve {
  anim::ik::Result result;
  std::vector<glm::vec3> joints;  // world positions, root first, tip last
};

class IkArm {
 public:
  // `bones` (1..8) of length kIkReach / bones along each joint's +X, the root at kIkRoot turned 80°
  // about +Z and the inner joints -75° in all (bent, so no solver starts at the straight singularity).
  explicit IkArm(int bones);

  // Solves from the rest pose toward `target` (the tip joint's origin).
  IkSolve solve(anim::ik::Solver solver, const glm::vec3& target) const;
  std::vector<glm::vec3> rest_joints() const;
  static anim::ik::Options options();

 private:
  scene::Asset asset_;
  anim::ik::Chain chain_;
};

const char* ik_status_name(anim::ik::Status status);

}  // namespace glskin::demo
