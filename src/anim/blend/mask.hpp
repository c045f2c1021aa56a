// Per-joint weight masks for partial blending: a joint and everything below it.
#pragma once

#include "scene/asset.hpp"

#include <string>
#include <vector>

namespace glskin::anim {

// The node named `name` (first match), else, when `name` is a decimal index in range, that node;
// -1 when neither.
int find_node(const scene::Asset& asset, const std::string& name);

// weights = one float per node: `weight` on node `root` and its descendants (following children),
// 0 elsewhere. Returns "" or a one-line reason ("no node named 'Spine2' (12 nodes)").
std::string make_subtree_mask(const scene::Asset& asset, const std::string& root, std::vector<float>& weights,
                              float weight = 1.0f);
std::string make_subtree_mask(const scene::Asset& asset, int root, std::vector<float>& weights,
                              float weight = 1.0f);

}  // namespace glskin::anim
