// Linear blend skinning against vertices and normals computed by hand.
#include "skin/lbs.hpp"
#include "skin/lbs_grouped.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <vector>

namespace {

using namespace glskin;
using skin::group_influences;
using skin::LbsGroups;
using skin::skin_primitive;
using skin::skin_primitive_grouped;

constexpr float kEps = 1e-5f;

void expect_vec(const glm::vec3& got, const glm::vec3& want, float eps = kEps) {
  EXPECT_NEAR(got.x, want.x, eps);
  EXPECT_NEAR(got.y, want.y, eps);
  EXPECT_NEAR(got.z, want.z, eps);
}

glm::mat4 translate(float x, float y, float z) {
  return glm::translate(glm::mat4(1.0f), {x, y, z});
}
glm::mat4 scale(float x, float y, float z) {
  return glm::scale(glm::mat4(1.0f), {x, y, z});
}
const glm::mat4 kRz90 = glm::mat4(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0),
                                  glm::vec4(0, 0, 0, 1));  // (x, y) → (−y, x)

scene::Primitive one_vertex(glm::vec3 p, glm::vec3 n, glm::u16vec4 joints, glm::vec4 weights) {
  scene::Primitive prim;
  prim.positions = {p};
  prim.normals = {n};
  prim.joints0 = {joints};
  prim.weights0 = {weights};
  return prim;
}

TEST(Lbs, TwoInfluencesBlendTheMatrices) {
  // M = 0.25 T(0,0,2) + 0.75 Rz90; M (1,0,0) = 0.25 (1,0,2) + 0.75 (0,1,0) = (0.25, 0.75, 0.5).
  const scene::Primitive prim = one_vertex({1, 0, 0}, {0, 0, 1}, {0, 1, 0, 0}, {0.25f, 0.75f, 0, 0});
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {translate(0, 0, 2), kRz90}, {}, positions, &normals);
  ASSERT_EQ(positions.size(), 1u);
  expect_vec(positions[0], {0.25f, 0.75f, 0.5f});
  ASSERT_EQ(normals.size(), 1u);
  expect_vec(normals[0], {0, 0, 1});
}

TEST(Lbs, NormalsUseTheInverseTranspose) {
  // M = 0.5 S(2,1,1) + 0.5 I = diag(1.5, 1, 1). Position (1,1,0) → (1.5, 1, 0). Normal (1,1,0)/√2:
  // M⁻ᵀ n ∝ (1/1.5, 1, 0) = (2, 3, 0)/√13 (M n would give (1.5, 1, 0), the wrong direction).
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  const scene::Primitive prim = one_vertex({1, 1, 0}, n, {0, 1, 0, 0}, {0.5f, 0.5f, 0, 0});
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {scale(2, 1, 1), glm::mat4(1.0f)}, {}, positions, &normals);
  expect_vec(positions[0], {1.5f, 1, 0});
  expect_vec(normals[0], glm::vec3(2, 3, 0) / std::sqrt(13.0f));
}

TEST(Lbs, MirroredJointKeepsNormalsOutward) {
  // S(-1,1,1): the vertex (1,0,0) with outward normal +X lands at (-1,0,0) with outward normal -X.
  const scene::Primitive prim = one_vertex({1, 0, 0}, {1, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0});
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {scale(-1, 1, 1)}, {}, positions, &normals);
  expect_vec(positions[0], {-1, 0, 0});
  expect_vec(normals[0], {-1, 0, 0});
}

TEST(Lbs, EightInfluences) {
  // palette[k] = T(0, k, 0); joints 7..0 with weights summing to 1:
  // Σ w·k = 0.1·7 + 0.2·6 + 0.05·5 + 0.15·4 + 0.1·3 + 0.1·2 + 0.2·1 + 0.1·0 = 3.45.
  scene::Primitive prim = one_vertex({1, 2, 3}, {0, 1, 0}, {7, 6, 5, 4}, {0.1f, 0.2f, 0.05f, 0.15f});
  prim.joints1 = {{3, 2, 1, 0}};
  prim.weights1 = {{0.1f, 0.1f, 0.2f, 0.1f}};
  std::vector<glm::mat4> palette;
  for (int k = 0; k < 8; ++k) palette.push_back(translate(0, static_cast<float>(k), 0));
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, palette, {}, positions, &normals);
  expect_vec(positions[0], {1, 5.45f, 3});
  expect_vec(normals[0], {0, 1, 0});
}

TEST(Lbs, MorphTargetsBeforeSkinning) {
  // Base (1,0,0) + 0.5·(0,1,0) + 0.25·(0,0,2) = (1, 0.5, 0.5); Rz90 → (-0.5, 1, 0.5).
  // Normal (0,0,1) + 0.5·(1,0,0) = (0.5, 0, 1); Rz90 → (0, 0.5, 1) / √1.25.
  scene::Primitive prim = one_vertex({1, 0, 0}, {0, 0, 1}, {0, 0, 0, 0}, {1, 0, 0, 0});
  prim.targets.resize(2);
  prim.targets[0].positions = {{0, 1, 0}};
  prim.targets[0].normals = {{1, 0, 0}};
  prim.targets[1].positions = {{0, 0, 2}};
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, {kRz90}, {0.5f, 0.25f}, positions, &normals);
  expect_vec(positions[0], {-0.5f, 1, 0.5f});
  expect_vec(normals[0], glm::vec3(0, 0.5f, 1) / std::sqrt(1.25f));
}

TEST(Lbs, UnskinnedPrimitiveIsMorphedButNotMoved) {
  scene::Primitive prim;
  prim.positions = {{1, 2, 3}, {4, 5, 6}};
  prim.targets.resize(1);
  prim.targets[0].positions = {{1, 0, 0}, {0, 0, -2}};
  std::vector<glm::vec3> positions, normals(5);
  skin_primitive(prim, {translate(9, 9, 9)}, {0.5f}, positions, &normals);
  ASSERT_EQ(positions.size(), 2u);
  expect_vec(positions[0], {1.5f, 2, 3});
  expect_vec(positions[1], {4, 5, 5});
  EXPECT_TRUE(normals.empty());  // the primitive has no normals
}

TEST(Lbs, JointOutsideThePaletteContributesNothing) {
  const scene::Primitive prim = one_vertex({1, 0, 0}, {0, 1, 0}, {0, 40, 0, 0}, {0.5f, 0.5f, 0, 0});
  std::vector<glm::vec3> positions;
  skin_primitive(prim, {translate(0, 2, 0)}, {}, positions, nullptr);
  expect_vec(positions[0], {0.5f, 1, 0});  // 0.5 · (1, 2, 0)
}

TEST(Lbs, ReusesCapacity) {
  scene::Primitive prim = one_vertex({1, 0, 0}, {0, 1, 0}, {0, 0, 0, 0}, {1, 0, 0, 0});
  std::vector<glm::vec3> positions, normals;
  positions.reserve(4);
  normals.reserve(4);
  const glm::vec3* p = positions.data();
  const glm::vec3* n = normals.data();
  for (int i = 0; i < 3; ++i) skin_primitive(prim, {glm::mat4(1.0f)}, {}, positions, &normals);
  EXPECT_EQ(positions.data(), p);
  EXPECT_EQ(normals.data(), n);
}

// A double-precision reference written from the definition (not from lbs.cpp): M = Σ w_i P_{j_i}
// over valid joints, p' = M p, n' = normalize(M⁻ᵀ n) with the sign of det M folded in as lbs.hpp
// documents (mirrored blends keep normals outward).
void reference_vertex(const scene::Primitive& prim, const std::vector<glm::mat4>& palette, size_t v,
                      glm::dvec3& position, glm::dvec3& normal) {
  glm::dmat4 m(0.0);
  auto add = [&](const glm::u16vec4& j, const glm::vec4& w) {
    for (int i = 0; i < 4; ++i)
      if (j[i] < palette.size()) m += static_cast<double>(w[i]) * glm::dmat4(palette[j[i]]);
  };
  add(prim.joints0[v], prim.weights0[v]);
  if (!prim.joints1.empty()) add(prim.joints1[v], prim.weights1[v]);
  position = glm::dvec3(m * glm::dvec4(glm::dvec3(prim.positions[v]), 1.0));
  const glm::dmat3 upper(m);
  glm::dvec3 r = glm::transpose(glm::inverse(upper)) * glm::dvec3(prim.normals[v]);
  if (glm::determinant(upper) < 0.0) r = -r;
  normal = glm::normalize(r);
}

// Many vertices with random rigid-and-scaled joints: exercises the unchecked kernel (all joints in
// range, no morphs), its 16-byte stores that spill into the next vertex, and the last vertex's
// exact store; and, with one joint index out of range, the checked per-vertex path.
scene::Primitive random_primitive(size_t count, bool eight, uint32_t seed, size_t joints) {
  uint32_t state = seed;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  scene::Primitive prim;
  for (size_t v = 0; v < count; ++v) {
    prim.positions.push_back({next() * 4 - 2, next() * 4 - 2, next() * 4 - 2});
    prim.normals.push_back(glm::normalize(glm::vec3(next() - 0.5f, next() - 0.5f, next() - 0.5f) + 0.01f));
    auto influences = [&](std::vector<glm::u16vec4>& j, std::vector<glm::vec4>& w, float share) {
      const glm::vec4 raw(next() + 0.1f, next(), next(), next() * 0.5f);
      w.push_back(share * raw / (raw.x + raw.y + raw.z + raw.w));
      j.push_back(glm::u16vec4(static_cast<uint16_t>(next() * joints), static_cast<uint16_t>(next() * joints),
                               static_cast<uint16_t>(next() * joints),
                               static_cast<uint16_t>(next() * joints)));
    };
    influences(prim.joints0, prim.weights0, eight ? 0.7f : 1.0f);
    if (eight) influences(prim.joints1, prim.weights1, 0.3f);
  }
  return prim;
}

std::vector<glm::mat4> random_palette(size_t joints) {
  std::vector<glm::mat4> palette;
  for (size_t k = 0; k < joints; ++k) {
    // Rotations at most 1.3 rad apart, so every blend has det M well above 0 (a blend of rotations
    // half a turn apart can be singular, where the sign of det is a rounding accident).
    const float a = 0.12f * static_cast<float>(k);
    glm::mat4 m = glm::rotate(glm::mat4(1.0f), a, glm::normalize(glm::vec3(1, 2 + a, 3 - a)));
    m = glm::translate(glm::mat4(1.0f), {a, -a, 0.5f * a}) * m *
        scale(1, 1 + 0.1f * static_cast<float>(k), 1);
    palette.push_back(m);
  }
  return palette;
}

void expect_matches_reference(const scene::Primitive& prim, const std::vector<glm::mat4>& palette) {
  std::vector<glm::vec3> positions, normals;
  skin_primitive(prim, palette, {}, positions, &normals);
  ASSERT_EQ(positions.size(), prim.positions.size());
  ASSERT_EQ(normals.size(), prim.positions.size());
  std::vector<glm::vec3> positions_only;
  skin_primitive(prim, palette, {}, positions_only, nullptr);
  for (size_t v = 0; v < prim.positions.size(); ++v) {
    glm::dvec3 want_p, want_n;
    reference_vertex(prim, palette, v, want_p, want_n);
    expect_vec(positions[v], glm::vec3(want_p), 2e-5f * std::max(1.0f, glm::length(glm::vec3(want_p))));
    expect_vec(normals[v], glm::vec3(want_n), 2e-5f);
    EXPECT_EQ(positions_only[v], positions[v]) << v;  // the same kernel with and without normals
  }
}

TEST(Lbs, ManyVerticesFourInfluencesMatchTheDoubleReference) {
  expect_matches_reference(random_primitive(301, false, 5u, 12), random_palette(12));
}

TEST(Lbs, ManyVerticesEightInfluencesMatchTheDoubleReference) {
  expect_matches_reference(random_primitive(97, true, 9u, 12), random_palette(12));
}

TEST(Lbs, OneJointOutOfRangeUsesTheCheckedPathForTheSameResults) {
  scene::Primitive prim = random_primitive(64, false, 3u, 12);
  std::vector<glm::vec3> fast, checked;
  const std::vector<glm::mat4> palette = random_palette(12);
  skin_primitive(prim, palette, {}, fast, nullptr);
  prim.joints0[40].w = 500;  // that influence now contributes nothing
  prim.weights0[40].w = 0.0f;
  skin_primitive(prim, palette, {}, checked, nullptr);
  ASSERT_EQ(fast.size(), checked.size());
  for (size_t v = 0; v < fast.size(); ++v)
    if (v != 40) {
      EXPECT_EQ(fast[v], checked[v]) << v;
    }
  expect_matches_reference(prim, palette);
}

}  // namespace

namespace {

// Vertices with 0..4 non-zero weights in any slots (random_primitive's, some zeroed and renormalized), one
// joint out of range under a zero weight: the grouped kernel gives skin_primitive's values (compared with
// ==, so up to the sign of zeros) and matches the double reference through it.
TEST(LbsGrouped, EveryInfluenceCountMatchesSkinPrimitiveAndTheDoubleReference) {
  scene::Primitive prim = random_primitive(401, false, 11u, 12);
  uint32_t state = 3u;
  for (size_t v = 0; v < prim.positions.size(); ++v) {
    state = state * 1664525u + 1013904223u;
    const unsigned zero_mask = (state >> 12) % 16;  // which of the four slots get weight 0
    glm::vec4& w = prim.weights0[v];
    for (int i = 0; i < 4; ++i)
      if (zero_mask & (1u << i)) w[i] = 0.0f;
    const float sum = w.x + w.y + w.z + w.w;
    if (sum > 0.0f) w /= sum;
  }
  prim.weights0[7] = glm::vec4(0.0f);  // weightless: skins to the origin
  prim.joints0[9].y = 700;             // out of range, but weight 0: nothing
  prim.weights0[9].y = 0.0f;
  const std::vector<glm::mat4> palette = random_palette(12);
  const LbsGroups groups = group_influences(prim, palette.size());
  ASSERT_TRUE(groups.usable);
  size_t grouped = groups.weightless.size();
  for (int k = 0; k < 4; ++k) {
    EXPECT_GT(groups.groups[k].vertices.size(), 20u) << "influence count " << k + 1;
    grouped += groups.groups[k].vertices.size();
  }
  EXPECT_EQ(grouped, prim.positions.size());
  std::vector<glm::vec3> want_p, want_n, got_p, got_n, got_only;
  skin_primitive(prim, palette, {}, want_p, &want_n);
  skin_primitive_grouped(prim, groups, palette, {}, got_p, &got_n);
  skin_primitive_grouped(prim, groups, palette, {}, got_only, nullptr);
  // The baseline kernel (the AVX one runs above where the CPU has AVX) gives the same bits.
  std::vector<glm::vec3> base_p, base_n;
  skin::skin_primitive_grouped_baseline(prim, groups, palette, {}, base_p, &base_n);
  ASSERT_EQ(0, std::memcmp(base_p.data(), got_p.data(), got_p.size() * sizeof(glm::vec3)));
  ASSERT_EQ(0, std::memcmp(base_n.data(), got_n.data(), got_n.size() * sizeof(glm::vec3)));
  ASSERT_EQ(got_p.size(), want_p.size());
  ASSERT_EQ(got_n.size(), want_n.size());
  for (size_t v = 0; v < want_p.size(); ++v) {
    EXPECT_EQ(got_p[v], want_p[v]) << v;
    EXPECT_EQ(got_n[v], want_n[v]) << v;
    EXPECT_EQ(got_only[v], got_p[v]) << v;
    if (prim.weights0[v] == glm::vec4(0.0f)) {  // no weight: the origin (the zero matrix has no inverse)
      EXPECT_EQ(got_p[v], glm::vec3(0.0f)) << v;
      continue;
    }
    glm::dvec3 ref_p, ref_n;
    reference_vertex(prim, palette, v, ref_p, ref_n);
    expect_vec(got_p[v], glm::vec3(ref_p), 2e-5f * std::max(1.0f, glm::length(glm::vec3(ref_p))));
    expect_vec(got_n[v], glm::vec3(ref_n), 2e-5f);
  }
}

// Groups that do not fit fall back to skin_primitive: another palette size, eight influences.
TEST(LbsGrouped, GroupsThatDoNotFitFallBack) {
  const scene::Primitive prim = random_primitive(50, false, 4u, 12);
  const std::vector<glm::mat4> palette = random_palette(12);
  std::vector<glm::vec3> want, got;
  skin_primitive(prim, palette, {}, want, nullptr);
  skin_primitive_grouped(prim, group_influences(prim, 13), palette, {}, got, nullptr);
  EXPECT_EQ(got, want);
  const scene::Primitive eight = random_primitive(50, true, 4u, 12);
  EXPECT_FALSE(group_influences(eight, 12).usable);
  skin_primitive(eight, palette, {}, want, nullptr);
  skin_primitive_grouped(eight, group_influences(eight, 12), palette, {}, got, nullptr);
  EXPECT_EQ(got, want);
}

}  // namespace
