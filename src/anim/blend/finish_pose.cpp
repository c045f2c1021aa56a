#include "anim/blend/finish_pose.hpp"

#include "anim/compose.hpp"

#include <algorithm>

namespace glskin::anim {

namespace {

bool same(const scene::Transform& a, const scene::Transform& b) {
  return a.translation == b.translation && a.rotation == b.rotation && a.scale == b.scale;
}

size_t morph_target_count(const scene::Mesh& mesh) {
  size_t count = mesh.weights.size();
  for (const scene::Primitive& prim : mesh.primitives) count = std::max(count, prim.targets.size());
  return count;
}

}  // namespace

WorldSubset world_subset(const scene::Asset& asset, const std::vector<int>& nodes) {
  const int count = static_cast<int>(asset.nodes.size());
  WorldSubset subset;
  subset.needed.assign(asset.nodes.size(), 0);
  for (int n : nodes)
    for (int at = n; at >= 0 && at < count && !subset.needed[at]; at = asset.nodes[at].parent)
      subset.needed[at] = 1;
  std::vector<uint8_t> listed(asset.nodes.size(), 0);
  for (int n : asset.node_order) {
    if (n < 0 || n >= count) continue;
    listed[n] = 1;
    if (subset.needed[n]) subset.order.push_back(n);
  }
  for (int n = 0; n < count; ++n)
    if (subset.needed[n] && !listed[n]) subset.unlisted.push_back(n);
  return subset;
}

void finish_pose(const scene::Asset& asset, const std::vector<scene::Transform>& local, Pose& out,
                 const MorphWeights* morph, const WorldSubset* subset) {
  const size_t node_count = asset.nodes.size();
  // A subset needs every world matrix filled once, and one made for this asset.
  if (subset && (out.world.size() != node_count || subset->needed.size() != node_count)) subset = nullptr;
  out.local.resize(node_count);
  const size_t given = std::min(node_count, local.size());
  std::copy(local.begin(), local.begin() + given, out.local.begin());
  for (size_t n = given; n < node_count; ++n) out.local[n] = asset.nodes[n].rest;

  out.morph_weights.resize(node_count);
  for (size_t n = 0; n < node_count; ++n) {
    const scene::Node& node = asset.nodes[n];
    std::vector<float>& w = out.morph_weights[n];
    if (node.mesh < 0 || node.mesh >= static_cast<int>(asset.meshes.size())) {
      w.clear();
      continue;
    }
    const scene::Mesh& mesh = asset.meshes[node.mesh];
    const std::vector<float>& source = node.weights.empty() ? mesh.weights : node.weights;
    w.resize(std::max(source.size(), morph_target_count(mesh)));
    if (morph == &out.morph_weights) continue;  // already the caller's weights: only sized
    std::fill(std::copy(source.begin(), source.end(), w.begin()), w.end(), 0.0f);
  }
  if (morph && morph != &out.morph_weights) copy_morph_weights(*morph, out.morph_weights);

  out.world.resize(node_count);
  auto local_matrix = [&](size_t n) {
    const scene::Node& node = asset.nodes[n];
    return node.has_matrix && same(out.local[n], node.rest) ? node.matrix : compose_trs(out.local[n]);
  };
  const auto world_of = [&](int n) {
    const int p = asset.nodes[n].parent;
    const glm::mat4 m = local_matrix(n);
    out.world[n] = (p >= 0 && p < static_cast<int>(node_count)) ? affine_mul(out.world[p], m) : m;
  };
  if (subset) {  // as below, for the needed nodes only: the same values
    for (int n : subset->unlisted) out.world[n] = local_matrix(n);
    for (int n : subset->order) world_of(n);
  } else {
    // compute_hierarchy lists every node; a hand-made, shorter order leaves the rest as roots.
    if (asset.node_order.size() < node_count)
      for (size_t n = 0; n < node_count; ++n) out.world[n] = local_matrix(n);
    for (int n : asset.node_order)
      if (n >= 0 && n < static_cast<int>(node_count)) world_of(n);
  }

  out.palettes.resize(asset.skins.size());
  for (size_t s = 0; s < asset.skins.size(); ++s) {
    const scene::Skin& skin = asset.skins[s];
    std::vector<glm::mat4>& palette = out.palettes[s];
    palette.resize(skin.joints.size());
    for (size_t j = 0; j < skin.joints.size(); ++j) {
      const int joint = skin.joints[j];
      if (subset && joint >= 0 && joint < static_cast<int>(node_count) && !subset->needed[joint]) continue;
      const glm::mat4 world =
          (joint >= 0 && joint < static_cast<int>(node_count)) ? out.world[joint] : glm::mat4(1.0f);
      palette[j] =
          j < skin.inverse_bind_matrices.size() ? affine_mul(world, skin.inverse_bind_matrices[j]) : world;
    }
  }
}

}  // namespace glskin::anim
