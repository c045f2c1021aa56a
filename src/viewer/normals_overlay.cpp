#include "viewer/normals_overlay.hpp"

#include "skin/dqs.hpp"
#include "skin/lbs.hpp"

#include <algorithm>

namespace glskin::viewer {
namespace {
const glm::vec3 kNormalColor(0.3f, 0.8f, 1.0f);
constexpr int kMaxDepth = 256;  // hierarchy depth guard
}  // namespace

void NormalsOverlay::add(const scene::Asset& asset, int scene, const anim::Pose& pose, gpu::Skinning skinning,
                         float length, size_t max_lines, gpu::DebugLines& lines) {
  if (scene < 0 || scene >= static_cast<int>(asset.scenes.size())) return;
  size_t total = 0;
  for (const scene::Node& n : asset.nodes)
    if (n.mesh >= 0)
      for (const scene::Primitive& p : asset.meshes[n.mesh].primitives) total += p.normals.size();
  const size_t stride = std::max<size_t>(1, (total + max_lines - 1) / std::max<size_t>(1, max_lines));
  for (int root : asset.scenes[scene].roots) add_node(asset, root, pose, skinning, length, stride, lines, 0);
}

void NormalsOverlay::add_node(const scene::Asset& asset, int node, const anim::Pose& pose,
                              gpu::Skinning skinning, float length, size_t stride, gpu::DebugLines& lines,
                              int depth) {
  if (node < 0 || node >= static_cast<int>(asset.nodes.size()) || depth > kMaxDepth) return;
  const scene::Node& n = asset.nodes[node];
  if (n.mesh >= 0 && node < static_cast<int>(pose.world.size())) {
    const bool skinned = n.skin >= 0 && n.skin < static_cast<int>(pose.palettes.size());
    const std::vector<float>& weights =
        node < static_cast<int>(pose.morph_weights.size()) ? pose.morph_weights[node] : no_weights_;
    // Skinned vertices come out in world space; the others are morphed only and still need the
    // node's world matrix (skin_primitive's contract).
    const glm::mat4 to_world = skinned ? glm::mat4(1.0f) : pose.world[node];
    const glm::mat3 normal_to_world = glm::transpose(glm::inverse(glm::mat3(to_world)));
    for (const scene::Primitive& p : asset.meshes[n.mesh].primitives) {
      // A primitive with joints on a node without a skin would skin to nothing with an empty palette.
      if (p.normals.empty() || (!skinned && !p.joints0.empty())) continue;
      const std::vector<glm::mat4>& palette = skinned ? pose.palettes[n.skin] : identity_palette_;
      if (skinning == gpu::Skinning::Dqs)
        skin::skin_primitive_dqs(p, palette, weights, positions_, &normals_);
      else
        skin::skin_primitive(p, palette, weights, positions_, &normals_);
      for (size_t i = 0; i < normals_.size() && i < positions_.size(); i += stride) {
        const glm::vec3 pos(to_world * glm::vec4(positions_[i], 1.0f));
        glm::vec3 nrm = normal_to_world * normals_[i];
        const float l = glm::length(nrm);
        if (!(l > 0.0f)) continue;
        lines.add_line(pos, pos + nrm * (length / l), kNormalColor);
      }
    }
  }
  for (int child : n.children) add_node(asset, child, pose, skinning, length, stride, lines, depth + 1);
}

}  // namespace glskin::viewer
