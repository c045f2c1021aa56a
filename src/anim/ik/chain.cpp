#include "anim/ik/chain.hpp"

#include <algorithm>

namespace glskin::anim::ik {

namespace {

std::string quoted(std::string_view s) {
  std::string out(1, '\'');
  out.append(s);
  out.push_back('\'');
  return out;
}

std::string node_label(const scene::Asset& asset, int node) {
  const std::string& name = asset.nodes[node].name;
  return (name.empty() ? std::string("<unnamed>") : quoted(name)) + " (node " + std::to_string(node) + ")";
}

std::string find_node(const scene::Asset& asset, std::string_view name, int& out) {
  out = -1;
  for (int i = 0; i < static_cast<int>(asset.nodes.size()); ++i) {
    if (asset.nodes[i].name != name) continue;
    if (out >= 0) {
      return "ik chain: " + quoted(name) + " names nodes " + std::to_string(out) + " and " +
             std::to_string(i) + "; the joint names must be unique";
    }
    out = i;
  }
  if (out < 0) return "ik chain: no node named " + quoted(name);
  return "";
}

}  // namespace

std::string make_chain(const scene::Asset& asset, int root, int tip, Chain& out) {
  const int count = static_cast<int>(asset.nodes.size());
  if (root < 0 || root >= count || tip < 0 || tip >= count) {
    return "ik chain: node index out of range (root " + std::to_string(root) + ", tip " +
           std::to_string(tip) + ", " + std::to_string(count) + " nodes)";
  }
  if (root == tip) {
    return "ik chain: root and tip are the same node " + node_label(asset, root) +
           "; a chain needs at least two joints";
  }
  // Parents from the children lists (the first parent wins; the loader rejects nodes with two).
  std::vector<int> parent(count, -1);
  for (int i = 0; i < count; ++i) {
    for (int c : asset.nodes[i].children) {
      if (c >= 0 && c < count && parent[c] < 0 && c != i) parent[c] = i;
    }
  }
  std::vector<int> path{tip};
  // At most `count` steps up, so a (malformed) cycle cannot loop forever.
  for (int node = parent[tip], steps = 0; node >= 0 && steps < count; node = parent[node], ++steps) {
    path.push_back(node);
    if (node == root) {
      std::reverse(path.begin(), path.end());
      out.nodes = std::move(path);
      out.root_parent = parent[root];
      out.limits.assign(out.nodes.size(), JointLimit{});
      for (size_t j = 0; j < out.nodes.size(); ++j) {
        out.limits[j].reference = asset.nodes[out.nodes[j]].rest.rotation;
      }
      return "";
    }
  }
  return "ik chain: tip " + node_label(asset, tip) + " does not descend from root " + node_label(asset, root);
}

std::string find_chain(const scene::Asset& asset, std::string_view root_name, std::string_view tip_name,
                       Chain& out) {
  int root = -1, tip = -1;
  if (std::string e = find_node(asset, root_name, root); !e.empty()) return e;
  if (std::string e = find_node(asset, tip_name, tip); !e.empty()) return e;
  return make_chain(asset, root, tip, out);
}

}  // namespace glskin::anim::ik
