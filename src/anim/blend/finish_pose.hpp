// The world/palette half of the Evaluator, run on a local pose that came from somewhere else (a blend).
#pragma once

#include "anim/blend/morph_blend.hpp"
#include "anim/pose.hpp"
#include "scene/asset.hpp"

#include <cstdint>
#include <vector>

namespace glskin::anim {

// Fills `out` from `local` (one TRS per node; missing entries read as the node's rest TRS):
//   out.local = local; out.world in asset.node_order (parent world × local; a node missing from
//   node_order is a root); out.palettes[s][j] = world(joint) × inverseBind(j); out.morph_weights =
//   the rest weights (node.weights, else mesh.weights, padded with 0 to the target count), then
//   overwritten from `morph` where given (a blend's weights; it may be out.morph_weights itself).
// A node with has_matrix whose local TRS is still exactly its rest TRS (no layer animated it) uses
// its matrix, as the Evaluator does for a matrix node no channel drives.
// Needs scene::compute_hierarchy. Allocates nothing once `out` has the asset's sizes (after one call).
//
// With `subset` (from world_subset), out.world is computed only for its nodes (once `out` has the asset's
// sizes: the first call computes every node); the other nodes' world matrices, and the palette entries of
// joints among them, keep whatever they last held, as Evaluator::restrict_world. The values computed are
// the same bits as without it.
struct WorldSubset;
void finish_pose(const scene::Asset& asset, const std::vector<scene::Transform>& local, Pose& out,
                 const MorphWeights* morph = nullptr, const WorldSubset* subset = nullptr);

// The nodes finish_pose computes world matrices for when restricted to `nodes`: them and their ancestors.
// For a renderer, which reads only anim::render_nodes. Out-of-range indices are ignored.
struct WorldSubset {
  std::vector<int> unlisted;    // the needed nodes missing from asset.node_order (roots there)
  std::vector<int> order;       // asset.node_order less the nodes not needed
  std::vector<uint8_t> needed;  // per node
};
WorldSubset world_subset(const scene::Asset& asset, const std::vector<int>& nodes);

}  // namespace glskin::anim
