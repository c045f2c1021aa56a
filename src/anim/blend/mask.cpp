#include "anim/blend/mask.hpp"

#include <charconv>

namespace glskin::anim {

int find_node(const scene::Asset& asset, const std::string& name) {
  const int count = static_cast<int>(asset.nodes.size());
  for (int n = 0; n < count; ++n)
    if (asset.nodes[n].name == name) return n;
  int index = -1;
  const char* end = name.data() + name.size();
  const auto [ptr, ec] = std::from_chars(name.data(), end, index);
  if (ec == std::errc() && ptr == end && !name.empty() && index >= 0 && index < count) return index;
  return -1;
}

std::string make_subtree_mask(const scene::Asset& asset, int root, std::vector<float>& weights,
                              float weight) {
  const int count = static_cast<int>(asset.nodes.size());
  weights.assign(count, 0.0f);
  if (root < 0 || root >= count)
    return "node " + std::to_string(root) + " out of range (" + std::to_string(count) + " nodes)";
  // Depth-first over children, each node once, so a malformed cycle ends.
  std::vector<char> seen(count, 0);
  std::vector<int> stack = {root};
  seen[root] = 1;
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    weights[n] = weight;
    for (int child : asset.nodes[n].children)
      if (child >= 0 && child < count && !seen[child]) {
        seen[child] = 1;
        stack.push_back(child);
      }
  }
  return {};
}

std::string make_subtree_mask(const scene::Asset& asset, const std::string& root, std::vector<float>& weights,
                              float weight) {
  const int node = find_node(asset, root);
  if (node < 0) {
    weights.assign(asset.nodes.size(), 0.0f);
    return "no node named '" + root + "' (" + std::to_string(asset.nodes.size()) + " nodes)";
  }
  return make_subtree_mask(asset, node, weights, weight);
}

}  // namespace glskin::anim
