// The node graph of an asset: parents, and an order in which parents come before children.
#pragma once

#include "scene/asset.hpp"

#include <string>
#include <vector>

namespace glskin::scene {

// Fills Node::parent from the children lists and Asset::node_order (every node, parents before
// children, iterative so a 100 000-deep chain is fine). Returns "" on success, else the reason
// with a JSON pointer, e.g. "/nodes/3/children/0: node 7 has two parents (2 and 3)". Checks that
// child indices are in range, that no node has two parents and that there is no cycle.
std::string compute_hierarchy(Asset& asset);

// The nodes reachable from scene `scene`'s roots, parents before children. Empty for scene < 0.
std::vector<int> scene_nodes(const Asset& asset, int scene);

// The first node of scene_nodes(asset, scene) whose `camera` is `camera` (the one that places that
// glTF camera when several nodes use it), or -1 when no node of the scene does.
int camera_node(const Asset& asset, int scene, int camera);

}  // namespace glskin::scene
