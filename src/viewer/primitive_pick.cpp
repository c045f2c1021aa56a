#include "viewer/primitive_pick.hpp"

#include "skin/dqs.hpp"
#include "skin/lbs.hpp"

#include <cmath>

namespace glskin::viewer {
namespace {

constexpr int kMaxDepth = 256;  // hierarchy depth guard

struct Picker {
  const scene::Asset& asset;
  const anim::Pose& pose;
  gpu::Skinning skinning;
  glm::mat4 view_projection;
  glm::vec2 cursor;  // NDC
  const std::vector<uint8_t>* visible;
  PickedPrimitive best;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec4> clip;
  const std::vector<float> no_weights;
  const std::vector<glm::mat4> identity{glm::mat4(1.0f)};

  // The cursor inside the projected triangle (a, b, c), in front of the eye: the hit's NDC depth.
  bool hit(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, float& depth) const {
    if (a.w <= 0.0f || b.w <= 0.0f || c.w <= 0.0f) return false;  // behind the eye (no clipping here)
    const glm::vec3 pa = glm::vec3(a) / a.w, pb = glm::vec3(b) / b.w, pc = glm::vec3(c) / c.w;
    const auto edge = [](glm::vec2 p, glm::vec2 q, glm::vec2 r) {
      return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
    };
    const float area = edge(pa, pb, pc);
    if (area == 0.0f) return false;
    // Barycentrics, either winding (the pick ignores culling: a back face under the cursor is there).
    const float u = edge(pb, pc, cursor) / area, v = edge(pc, pa, cursor) / area, w = 1.0f - u - v;
    if (u < 0.0f || v < 0.0f || w < 0.0f) return false;
    depth = u * pa.z + v * pb.z + w * pc.z;
    return depth >= -1.0f && depth <= 1.0f;
  }

  void primitive(int node, int mesh, int index, const scene::Primitive& p, const glm::mat4& to_world,
                 const std::vector<glm::mat4>& palette, const std::vector<float>& weights) {
    if (skinning == gpu::Skinning::Dqs)
      skin::skin_primitive_dqs(p, palette, weights, positions, nullptr);
    else
      skin::skin_primitive(p, palette, weights, positions, nullptr);
    clip.resize(positions.size());
    const glm::mat4 m = view_projection * to_world;
    for (size_t i = 0; i < positions.size(); ++i) clip[i] = m * glm::vec4(positions[i], 1.0f);
    const size_t n = p.indices.empty() ? positions.size() : p.indices.size();
    const auto vertex = [&](size_t k) -> size_t { return p.indices.empty() ? k : p.indices[k]; };
    const auto test = [&](size_t i0, size_t i1, size_t i2) {
      const size_t a = vertex(i0), b = vertex(i1), c = vertex(i2);
      if (a >= clip.size() || b >= clip.size() || c >= clip.size()) return;
      float depth = 0.0f;
      if (hit(clip[a], clip[b], clip[c], depth) && (best.node < 0 || depth < best.depth))
        best = PickedPrimitive{node, mesh, index, depth};
    };
    switch (p.mode) {
      case scene::PrimitiveMode::Triangles:
        for (size_t k = 0; k + 2 < n; k += 3) test(k, k + 1, k + 2);
        break;
      case scene::PrimitiveMode::TriangleStrip:
        for (size_t k = 0; k + 2 < n; ++k) test(k, k + 1, k + 2);
        break;
      case scene::PrimitiveMode::TriangleFan:
        for (size_t k = 1; k + 1 < n; ++k) test(0, k, k + 1);
        break;
      default:
        break;  // points and lines have no area to click
    }
  }

  void walk(int node, int depth) {
    if (node < 0 || node >= static_cast<int>(asset.nodes.size()) || depth > kMaxDepth) return;
    const scene::Node& n = asset.nodes[static_cast<size_t>(node)];
    const bool shown = !visible || static_cast<size_t>(node) >= visible->size() || (*visible)[node] != 0;
    if (n.mesh >= 0 && static_cast<size_t>(n.mesh) < asset.meshes.size() && shown &&
        node < static_cast<int>(pose.world.size())) {
      const bool skinned = n.skin >= 0 && n.skin < static_cast<int>(pose.palettes.size());
      const std::vector<float>& weights =
          node < static_cast<int>(pose.morph_weights.size()) ? pose.morph_weights[node] : no_weights;
      // As skin_primitive's contract: skinned vertices come out in world space, the others need the node's.
      const glm::mat4 to_world = skinned ? glm::mat4(1.0f) : pose.world[node];
      const auto& primitives = asset.meshes[static_cast<size_t>(n.mesh)].primitives;
      for (size_t i = 0; i < primitives.size(); ++i) {
        const scene::Primitive& p = primitives[i];
        if (!skinned && !p.joints0.empty()) continue;  // would skin to nothing (as the normals overlay)
        primitive(node, n.mesh, static_cast<int>(i), p, to_world, skinned ? pose.palettes[n.skin] : identity,
                  weights);
      }
    }
    for (int child : n.children) walk(child, depth + 1);
  }
};

}  // namespace

PickedPrimitive pick_primitive(const scene::Asset& asset, int scene, const anim::Pose& pose,
                               gpu::Skinning skinning, const glm::mat4& view_projection, int width,
                               int height, float pixel_x, float pixel_y,
                               const std::vector<uint8_t>* visible) {
  if (scene < 0 || scene >= static_cast<int>(asset.scenes.size()) || width <= 0 || height <= 0) return {};
  // Pixel centres: pixel (x, y) covers NDC [2x/w - 1, 2(x+1)/w - 1], y flipped.
  const glm::vec2 ndc(2.0f * pixel_x / width - 1.0f, 1.0f - 2.0f * pixel_y / height);
  Picker picker{asset, pose, skinning, view_projection, ndc, visible, {}, {}, {}};
  for (int root : asset.scenes[static_cast<size_t>(scene)].roots) picker.walk(root, 0);
  return picker.best;
}

}  // namespace glskin::viewer
