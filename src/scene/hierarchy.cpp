#include "scene/hierarchy.hpp"

#include <string>

namespace glskin::scene {

std::string compute_hierarchy(Asset& asset) {
  const int count = static_cast<int>(asset.nodes.size());
  for (Node& node : asset.nodes) node.parent = -1;

  for (int n = 0; n < count; ++n) {
    const auto& children = asset.nodes[n].children;
    for (size_t c = 0; c < children.size(); ++c) {
      const int child = children[c];
      const std::string where = "/nodes/" + std::to_string(n) + "/children/" + std::to_string(c);
      if (child < 0 || child >= count)
        return where + ": node index " + std::to_string(child) + " out of range (" + std::to_string(count) +
               " nodes)";
      if (child == n) return where + ": node " + std::to_string(n) + " is its own child";
      Node& node = asset.nodes[child];
      if (node.parent != -1)
        return where + ": node " + std::to_string(child) + " has two parents (" +
               std::to_string(node.parent) + " and " + std::to_string(n) + ")";
      node.parent = n;
    }
  }

  // Breadth-first from the roots: with one parent per node, a node left unvisited is on a cycle.
  asset.node_order.clear();
  asset.node_order.reserve(count);
  for (int n = 0; n < count; ++n)
    if (asset.nodes[n].parent == -1) asset.node_order.push_back(n);
  for (size_t i = 0; i < asset.node_order.size(); ++i)
    for (int child : asset.nodes[asset.node_order[i]].children) asset.node_order.push_back(child);

  if (static_cast<int>(asset.node_order.size()) != count) {
    std::vector<char> seen(count, 0);
    for (int n : asset.node_order) seen[n] = 1;
    for (int n = 0; n < count; ++n)
      if (!seen[n]) return "/nodes/" + std::to_string(n) + ": node is part of a cycle in the node hierarchy";
  }
  return {};
}

std::vector<int> scene_nodes(const Asset& asset, int scene) {
  std::vector<int> order;
  if (scene < 0 || scene >= static_cast<int>(asset.scenes.size())) return order;
  std::vector<char> seen(asset.nodes.size(), 0);
  for (int root : asset.scenes[scene].roots) {
    if (root < 0 || root >= static_cast<int>(asset.nodes.size()) || seen[root]) continue;
    seen[root] = 1;
    order.push_back(root);
  }
  for (size_t i = 0; i < order.size(); ++i)
    for (int child : asset.nodes[order[i]].children)
      if (!seen[child]) {
        seen[child] = 1;
        order.push_back(child);
      }
  return order;
}

int camera_node(const Asset& asset, int scene, int camera) {
  for (int n : scene_nodes(asset, scene))
    if (asset.nodes[static_cast<size_t>(n)].camera == camera) return n;
  return -1;
}

}  // namespace glskin::scene
