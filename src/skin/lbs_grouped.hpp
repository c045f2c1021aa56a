// Linear blend skinning with the vertices grouped by influence count once, at prepare time (as
// ozz-animation's mesh importer groups them for its SkinningJob): a vertex with k non-zero weights blends
// k palette matrices instead of four. The vertices keep their order in the outputs.
#pragma once

#include "scene/asset.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace glskin::skin {

struct LbsGroups {
  // Group k − 1 holds the vertices with k non-zero weights among JOINTS_0/WEIGHTS_0 (k = 1..4), ascending,
  // and the kernel's stream: per vertex, one entry naming it (`offset` = its byte offset v × 12 in the vertex
  // arrays), then its k influences in the file's influence order (`offset` = the joint's palette matrix's
  // byte offset, joint × 64, beside its weight). Byte offsets, so the loads add them to the arrays' addresses
  // without an index computation, one pointer walks the whole group. A vertex with no weight at all is in
  // none: it skins to the origin, as in skin_primitive.
  struct Entry {
    uint32_t offset;
    float weight;  // 0 in a vertex's entry
  };
  struct Group {
    std::vector<uint32_t> vertices;
    std::vector<Entry> stream;  // (k + 1) entries per vertex
  };
  Group groups[4];
  std::vector<uint32_t> weightless;  // vertices with four zero weights
  size_t vertex_count = 0;
  size_t joint_count = 0;  // the palette size it was prepared for
  bool usable = false;     // skinned with JOINTS_0/WEIGHTS_0 only, every influence's joint below joint_count
};

// Groups prim's vertices for a palette of `joint_count` matrices. Allocates; call it once per primitive.
LbsGroups group_influences(const scene::Primitive& prim, size_t joint_count);

// skin_primitive's positions and normals (the same values, up to the sign of zeros: the zero-weight terms it
// adds are left out) from groups prepared for this primitive and palette size. Falls back to skin_primitive
// when the groups do not fit (not usable, or prepared for another vertex count or palette size). Morph
// targets are applied first, as there. Allocates nothing once the outputs' capacity suffices.
void skin_primitive_grouped(const scene::Primitive& prim, const LbsGroups& groups,
                            const std::vector<glm::mat4>& palette, const std::vector<float>& morph_weights,
                            std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals);

// The same with the baseline x86-64 kernel whatever the CPU (skin_primitive_grouped picks the AVX one where
// the CPU has AVX): for tests that the two give the same values.
void skin_primitive_grouped_baseline(const scene::Primitive& prim, const LbsGroups& groups,
                                     const std::vector<glm::mat4>& palette,
                                     const std::vector<float>& morph_weights,
                                     std::vector<glm::vec3>& positions, std::vector<glm::vec3>* normals);

}  // namespace glskin::skin
