// An IK chain: a path of joints from a root down to a tip, named by the nodes of any glTF skeleton.
#pragma once

#include "anim/ik/limits.hpp"
#include "scene/asset.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace glskin::anim::ik {

struct Chain {
  std::vector<int> nodes;          // node indices, root first, tip last; nodes[i]'s parent is nodes[i - 1]
  int root_parent = -1;            // the root's parent node, -1 when the root is a scene root
  std::vector<JointLimit> limits;  // one per joint; kind None, reference = the node's rest rotation
};

// Finds the chain from the node named `root_name` down to its descendant named `tip_name`. Parents
// are taken from the nodes' children lists, so scene::compute_hierarchy need not have run. Returns ""
// and fills `out`, or a one-line reason (no such node, a name shared by several nodes, a tip that
// does not descend from the root, root == tip) and leaves `out` untouched.
std::string find_chain(const scene::Asset& asset, std::string_view root_name, std::string_view tip_name,
                       Chain& out);

// The same by node index.
std::string make_chain(const scene::Asset& asset, int root, int tip, Chain& out);

}  // namespace glskin::anim::ik
