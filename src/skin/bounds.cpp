#include "skin/bounds.hpp"

#include "anim/evaluator.hpp"
#include "scene/hierarchy.hpp"
#include "skin/lbs.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace glskin::skin {

namespace {

std::vector<int> mesh_nodes_of(const scene::Asset& asset, int scene) {
  std::vector<int> mesh_nodes;
  for (int n : scene::scene_nodes(asset, scene)) {
    const int mesh = asset.nodes[n].mesh;
    if (mesh >= 0 && mesh < static_cast<int>(asset.meshes.size())) mesh_nodes.push_back(n);
  }
  return mesh_nodes;
}

bool extend(const scene::Asset& asset, const std::vector<int>& mesh_nodes, const anim::Pose& pose,
            std::vector<glm::vec3>& positions, glm::vec3& lo, glm::vec3& hi) {
  static const std::vector<glm::mat4> kNoPalette;
  bool any = false;
  for (int n : mesh_nodes) {
    const scene::Node& node = asset.nodes[n];
    const int skin = node.skin;
    const bool has_skin = skin >= 0 && skin < static_cast<int>(pose.palettes.size());
    for (const scene::Primitive& prim : asset.meshes[node.mesh].primitives) {
      // The spec ignores a skinned mesh node's own transform: joints alone place its vertices.
      const bool skinned = has_skin && !prim.joints0.empty() && prim.joints0.size() == prim.positions.size();
      skin_primitive(prim, skinned ? pose.palettes[skin] : kNoPalette, pose.morph_weights[n], positions,
                     nullptr);
      const glm::mat4& world = pose.world[n];
      for (glm::vec3 p : positions) {
        if (!skinned) p = glm::vec3(world * glm::vec4(p, 1.0f));
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) continue;
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
        any = true;
      }
    }
  }
  return any;
}

}  // namespace

bool animated_bounds(const scene::Asset& asset, int scene, int animation, int samples, glm::vec3& min_out,
                     glm::vec3& max_out) {
  const std::vector<int> mesh_nodes = mesh_nodes_of(asset, scene);
  if (mesh_nodes.empty()) return false;

  const bool animated = animation >= 0 && animation < static_cast<int>(asset.animations.size());
  if (!animated) animation = -1;
  const float start = animated ? asset.animations[animation].start : 0.0f;
  const float end = animated ? asset.animations[animation].duration : 0.0f;
  if (!animated || samples < 1) samples = 1;

  anim::Evaluator evaluator(asset);
  std::vector<glm::vec3> positions;
  glm::vec3 lo(std::numeric_limits<float>::infinity());
  glm::vec3 hi(-std::numeric_limits<float>::infinity());
  bool any = false;
  for (int i = 0; i < samples; ++i) {
    const float t = samples == 1 ? start : start + (end - start) * (static_cast<float>(i) / (samples - 1));
    any |= extend(asset, mesh_nodes, evaluator.evaluate(animation, t), positions, lo, hi);
  }
  if (!any) return false;
  min_out = lo;
  max_out = hi;
  return true;
}

bool extend_bounds(const scene::Asset& asset, int scene, const anim::Pose& pose, glm::vec3& lo,
                   glm::vec3& hi) {
  std::vector<glm::vec3> positions;
  return extend(asset, mesh_nodes_of(asset, scene), pose, positions, lo, hi);
}

}  // namespace glskin::skin
