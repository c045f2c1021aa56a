#include "demo/ik_arm.hpp"

#include "scene/hierarchy.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace glskin::demo {

glm::vec3 ik_target_path(float time) {
  const float a = glm::two_pi<float>() * time / kIkDuration;
  const glm::vec3 centre = kIkRoot + glm::vec3(1.2f, 0.8f, 0.0f);
  return centre + glm::vec3(0.75f * std::sin(a), 0.48f * std::sin(2.0f * a), 0.0f);
}

IkArm::IkArm(int bones) {
  bones = std::clamp(bones, 1, 8);
  const float length = kIkReach / static_cast<float>(bones);
  for (int i = 0; i <= bones; ++i) {
    scene::Node node;
    node.name = "joint" + std::to_string(i);
    if (i == 0) {
      node.rest.translation = kIkRoot;
      node.rest.rotation = glm::angleAxis(glm::radians(80.0f), glm::vec3(0, 0, 1));
    } else {
      node.rest.translation = glm::vec3(length, 0.0f, 0.0f);
      if (i < bones)
        node.rest.rotation =
            glm::angleAxis(glm::radians(-75.0f / static_cast<float>(bones - 1)), glm::vec3(0, 0, 1));
    }
    if (i < bones) node.children.push_back(i + 1);
    asset_.nodes.push_back(node);
  }
  asset_.scenes.push_back({"arm", {0}});
  scene::compute_hierarchy(asset_);
  anim::ik::make_chain(asset_, 0, bones, chain_);
}

anim::ik::Options IkArm::options() {
  anim::ik::Options options;
  options.max_iterations = 100;
  options.tolerance = 1e-4f;
  return options;
}

IkSolve IkArm::solve(anim::ik::Solver solver, const glm::vec3& target) const {
  std::vector<scene::Transform> local;
  for (const scene::Node& node : asset_.nodes) local.push_back(node.rest);
  anim::ik::Target goal;
  goal.position = target;
  IkSolve out;
  out.result = anim::ik::solve_chain(chain_, local, glm::mat4(1.0f), goal, solver, options());
  std::vector<glm::mat4> world;
  anim::ik::chain_world(chain_, local, glm::mat4(1.0f), world);
  for (const glm::mat4& m : world) out.joints.push_back(glm::vec3(m[3]));
  return out;
}

std::vector<glm::vec3> IkArm::rest_joints() const {
  std::vector<scene::Transform> local;
  for (const scene::Node& node : asset_.nodes) local.push_back(node.rest);
  std::vector<glm::mat4> world;
  anim::ik::chain_world(chain_, local, glm::mat4(1.0f), world);
  std::vector<glm::vec3> joints;
  for (const glm::mat4& m : world) joints.push_back(glm::vec3(m[3]));
  return joints;
}

const char* ik_status_name(anim::ik::Status status) {
  switch (status) {
    case anim::ik::Status::Reached:
      return "reached";
    case anim::ik::Status::MaxIterations:
      return "out of iterations";
    case anim::ik::Status::Stalled:
      return "stalled";
    case anim::ik::Status::InvalidInput:
      return "invalid input";
  }
  return "?";
}

}  // namespace glskin::demo
